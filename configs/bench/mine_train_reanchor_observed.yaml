# Training seeds 101-110 (session 26): is the same-direction node's reanchor_on_estimate still doing
# anything under the loop weight of session 26 (loop_information: scaled_odometry_observed)? On held-out
# seed 202 the estimate moved 2 edges, against 53 under the measured information. Row file is tbv_mine.yaml as
# shipped (its runs: row tbv_observed of configs/bench/mine_train_loop_weight_observed.yaml, the same
# configuration); no_reanchor turns the moved edges off. A measurement for a later rule: nothing changes
# in the file on it.
# Result (session 26): the estimate still moves edges on these seeds (337 in all, 570 under the measured
# information: seed 202's 2 are not typical). Without them SLAM ATE is the same within 1 mm (0.474 +- 0.078
# against 0.475 +- 0.078 m) but one same-direction loop stays where it was accepted, false under the overlap
# rule and dangerous; with reanchoring none. reanchor_on_estimate stays on.
#   rslam bench configs/bench/mine_train_reanchor_observed.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_reanchor_observed
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv_mine.yaml }
  - { name: no_reanchor, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_on_estimate=false] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
