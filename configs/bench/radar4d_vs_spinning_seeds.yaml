# 4D radar (Doppler+IMU odometry, the paper) against spinning radar (CFEAR odometry, TBV SLAM) in the
# same simulated worlds over the ten held-out seeds 201-210 (issue #17: the single-seed table of
# configs/bench/radar4d_vs_spinning.yaml, forest seed 202, with its spread and the mine beside it).
# Half routes (forest 2 x 450 m, mine 0.9 km); every pipeline as shipped, with its shipped models
# (4D: scripts/train-models.sh, spinning: scripts/train-spinning-models.sh, all on training seeds).
# Nothing is chosen on these seeds: this is a table.
#   rslam bench configs/bench/radar4d_vs_spinning_seeds.yaml -j 2 --no-cache
# Data and models: 4D rows hugin_a3 / independent (the simulator's defaults); spinning rows the
# simulator's spinning (Navtech-like) radar.
rslam_suite: 1
name: radar4d_vs_spinning_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: radar4d_tbv_forest, config: ../radar4d/tbv.yaml, set: [nodes.data.params.world=forest] }
  - { name: spinning_tbv_forest, config: ../spinning/tbv.yaml, set: [nodes.data.params.world=forest] }
  - { name: radar4d_tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: spinning_tbv_mine, config: ../spinning/tbv_mine.yaml }
sequences:
  - name: half_route
    set: [nodes.data.params.route_length_scale=0.5]
