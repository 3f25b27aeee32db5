# Held-out seeds 201-210 (session 26; rule O's second part): the mine file's loop weight. Chosen on the
# training seeds (configs/bench/mine_train_loop_weight_observed.yaml): loop_information scaled_odometry_observed
# (TBV's odometry information x 2e-6 on the directions the loop's registration observed, none along its
# unobservable ones) against the file's measured information x 1e-2: the same loops, SLAM ATE 0.705 ->
# 0.475 m (lower on 10 of 10), SLAM t_rel 0.663 -> 0.487 %.
# Rows: file (tbv_mine.yaml as shipped), tbv_observed, and TBV's isotropic weight (tbv_loop_information:
# a measurement, not in the rule).
# Rule O (written and committed before configs/bench/mine_loop_weight_fresh_seeds.yaml was run):
# tbv_observed goes into tbv_mine.yaml if, against row file,
# (1) no more false loops under either truth rule (either direction), no more dangerous failures under
#     either rule, and pooled true loops at least 99 % of file's; and
# (2) paired median SLAM ATE difference <= 0 and paired median SLAM t_rel difference <= 0;
# and then (1) and (2) hold on seeds 201-210 (this suite: its tbv_observed row was never run there; its
# file and tbv_loop_information rows are configs/bench/mine_ablation_current_seeds.yaml's full and
# tbv_loop_information), run before the file changes.
# Result (session 26): rule O held here too. tbv_observed against file: 0 false loops under either rule,
# 0 / 0 dangerous (both rows), 6 677 against 6 672 true loops; SLAM ATE 0.752 +- 0.192 -> 0.481 +- 0.089 m,
# paired median -0.200 m (p 0.002, lower on 10 of 10), SLAM t_rel 0.703 -> 0.481 % (-0.191, p 0.002),
# SLAM / odometry ATE 28.5 -> 17.1 %. tbv_loop_information: 0.696 +- 0.371 m (seed 204 0.641 -> 1.549 m),
# t_rel 0.543 %. The file row's seed 204, rerun, equals the ablation's to the last digit.
#   rslam bench configs/bench/mine_loop_weight_default_seeds.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_loop_weight_default_seeds
seeds: 201-210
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
