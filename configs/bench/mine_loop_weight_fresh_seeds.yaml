# Fresh seeds 401-410 (session 26, never run before): the mine file's loop weight. Chosen on the training
# seeds (configs/bench/mine_train_loop_weight_observed.yaml): loop_information scaled_odometry_observed
# (TBV's odometry information x 2e-6 on the directions the loop's registration observed, none along its
# unobservable ones) against the file's measured information x 1e-2: the same loops, SLAM ATE 0.705 ->
# 0.475 m (lower on 10 of 10), SLAM t_rel 0.663 -> 0.487 %.
# Rows: file (tbv_mine.yaml as shipped), tbv_observed, and TBV's isotropic weight (tbv_loop_information:
# a measurement, not in the rule).
# Rule O (written and committed before this suite was run): tbv_observed goes into tbv_mine.yaml if,
# against row file,
# (1) no more false loops under either truth rule (either direction), no more dangerous failures under
#     either rule, and pooled true loops at least 99 % of file's; and
# (2) paired median SLAM ATE difference <= 0 and paired median SLAM t_rel difference <= 0;
# and then (1) and (2) hold on seeds 201-210 (configs/bench/mine_loop_weight_default_seeds.yaml, whose
# tbv_observed row was never run there), run before the file changes.
# Result (session 26): rule O held. (1) tbv_observed against file: 0 false loops under either rule, 0 / 0
# dangerous (both rows), 6 565 against 6 566 true loops; (2) SLAM ATE 0.680 +- 0.221 -> 0.437 +- 0.135 m,
# paired median -0.173 m (p 0.004, lower on 9 of 10), SLAM t_rel 0.644 -> 0.445 % (-0.154, p 0.002),
# SLAM / odometry ATE 21.6 -> 14.3 %. tbv_loop_information (not in the rule): 0.646 +- 0.225 m (-0.011,
# higher on 5 of 10), t_rel 0.508 %, and 5 same-direction loops false under the overlap rule, all 5
# dangerous (the loops are judged under the graph's fed-back estimate, so the weight changes them).
#   rslam bench configs/bench/mine_loop_weight_fresh_seeds.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_loop_weight_fresh_seeds
seeds: 401-410
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv_mine.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: tbv_observed
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry_observed, nodes.graph.params.loop_information_scale=2e-6]
  - name: tbv_loop_information
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry, nodes.graph.params.loop_information_scale=2e-6]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
