# Training seeds 101-110 (session 25): the mine file's loop weight. Why: issue #12's ablation on the
# current file over 201-210 (configs/bench/mine_ablation_current_seeds.yaml) had TBV's loop weight
# (odometry information x 2e-6) better in drift than the measured information (SLAM t_rel 0.543 against
# 0.703 %, median ATE -0.205 m), the opposite of session 11's finding on that session's file. Those are
# evaluation seeds; the choice belongs here, then to a rule on fresh seeds >= 401.
# Row file is tbv_mine.yaml as shipped since session 25 (its runs: row fallback of
# configs/bench/mine_train_anchor_fallback.yaml, the same configuration).
# Result (session 25): TBV's weight: SLAM ATE 0.705 +- 0.127 -> 0.650 +- 0.135 m (paired median -0.091 m,
# p 0.38), SLAM t_rel 0.663 -> 0.537 % (-0.116, p 0.002), the same loops (4 065 -> 4 064 edges, 0 false,
# 0 / 0 dangerous either rule). Not adopted yet: next is a rule written before fresh seeds >= 401 are run,
# then the 201-210 check.
#   rslam bench configs/bench/mine_train_loop_weight.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_loop_weight
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv_mine.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: tbv_loop_information
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry, nodes.graph.params.loop_information_scale=2e-6]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
