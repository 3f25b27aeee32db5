# Seeds 381-390, seen before (session 24: the file then closed SLAM ATE 34.2 % of odometry there, issue
# #12's 30 % aim missed; seed 389 had no anchor): the mine file as shipped since session 26 (loop weight
# scaled_odometry_observed) against the same file with session 25's measured information. A
# measurement after the choice (rule O, configs/bench/mine_loop_weight_fresh_seeds.yaml): nothing is
# chosen on these seeds.
# Result (session 26): SLAM ATE 0.727 +- 0.162 (measured) -> 0.542 +- 0.112 m (file), paired median -0.164 m
# (p 0.006, lower on 9 of 10; seed 389 0.688 -> 0.733), SLAM t_rel 0.682 -> 0.489 %, SLAM / odometry ATE
# 32.2 -> 23.8 %; 3 930 / 3 926 loops, 0 false under either rule, 0 / 0 dangerous, opposite recall 0.684 /
# 0.683.
#   rslam bench configs/bench/mine_loop_weight_seen_seeds.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_loop_weight_seen_seeds
seeds: 381-390
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: measured, config: ../radar4d/tbv_mine.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: file, config: ../radar4d/tbv_mine.yaml }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
