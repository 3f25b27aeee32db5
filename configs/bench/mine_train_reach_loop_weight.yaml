# Training seeds 101-110 (session 26): configs/radar4d/tbv_mine_reach.yaml (tbv_mine.yaml without the
# Doppler scale calibration) inherits tbv_mine.yaml's loop weight of session 26 (loop_information:
# scaled_odometry_observed, chosen under rule O on the calibrated file). A measurement of what that does
# to this file: row measured pins the weight it had before.
# Result (session 26): SLAM ATE 1.023 +- 0.147 (measured) -> 0.830 +- 0.021 m (file), paired median -0.222 m
# (p 0.006, lower on 9 of 10), SLAM t_rel 0.767 -> 0.591 %; 4 134 / 4 135 loops, 0 false under either rule,
# 0 / 0 dangerous. The spread left is small: without calibration the Doppler scale error sets the ATE.
#   rslam bench configs/bench/mine_train_reach_loop_weight.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_reach_loop_weight
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: measured, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: file, config: ../radar4d/tbv_mine_reach.yaml }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
