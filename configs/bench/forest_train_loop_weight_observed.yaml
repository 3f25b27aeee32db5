# Training seeds 101-110 (session 26): the forest file's loop weight (tbv.yaml: TBV's odometry information
# x 2e-6, the default) against TBV's weight on the observed directions only (loop_information:
# scaled_odometry_observed, chosen for the mine on its training seeds,
# configs/bench/mine_train_loop_weight_observed.yaml) and the measured information x 1e-2 (issue #12 item 2:
# both weights compared on forest and mine). Few forest loops are degenerate, so the first two should
# differ little; that is what this measures.
# Result (session 26, run with --cache-dir: each sequence simulated once): the same 5 751 loops in every row,
# all true. tbv_observed = file within 1.2 mm on every seed (SLAM ATE 0.315 +- 0.057 m both, t_rel 0.487 /
# 0.488 %), though all 572 of seed 101's loop edges leave one or two rotations unobservable (no forest loop
# leaves a translation unobservable). measured_1e-2: t_rel 0.441 % (paired -0.052, p 0.002), SLAM ATE
# 0.327 +- 0.081 m (paired median -0.001 m, p 0.62) - as session 11 found on 201-210. tbv.yaml unchanged.
#   rslam bench configs/bench/forest_train_loop_weight_observed.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: forest_train_loop_weight_observed
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv.yaml }
  - name: tbv_observed
    config: ../radar4d/tbv.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry_observed, nodes.graph.params.loop_information_scale=2e-6]
  - name: measured_1e-2
    config: ../radar4d/tbv.yaml
    set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: forest, set: [nodes.data.params.world=forest] }
