# Training seeds 101-110 (session 26): TBV's loop weight without the directions the registration did not
# observe. Why (configs/bench/mine_train_loop_loss.yaml): TBV's isotropic weight drifts less than the
# measured information (SLAM t_rel 0.663 -> 0.537 %) but believes a degenerate loop's position along
# the tunnel's axis, where the edge rests on a prior; and the measured information only works under a
# tight Cauchy loss (loss 1.0 or none: SLAM ATE 0.705 -> 2.30 / 2.42 m): it is too sure of itself.
# Row tbv_observed: optimizer.ceres_pose_graph 1.3.0 loop_information: scaled_odometry_observed (TBV's
# odometry information x 2e-6 projected onto the observed directions). file and tbv_loop_information
# are mine_train_loop_weight.yaml's rows (the same configurations and runs).
# Result (session 26): the same loops in all three rows (4 064-4 065 edges, 0 false, 0 / 0 dangerous either
# rule). SLAM ATE file 0.705 +- 0.127, tbv_loop_information 0.650 +- 0.135, tbv_observed 0.475 +- 0.078 m
# (paired median against file -0.242 m, p 0.002, lower on 10 of 10); SLAM t_rel 0.663 / 0.537 / 0.487 %
# (-0.149, p 0.002). Next: rule O on fresh seeds 401-410 (configs/bench/mine_loop_weight_fresh_seeds.yaml).
#   rslam bench configs/bench/mine_train_loop_weight_observed.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_loop_weight_observed
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv_mine.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: tbv_loop_information
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry, nodes.graph.params.loop_information_scale=2e-6]
  - name: tbv_observed
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry_observed, nodes.graph.params.loop_information_scale=2e-6]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
