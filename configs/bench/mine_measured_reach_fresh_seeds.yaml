# Seeds 241-250, never used before: loop.tbv's run-measured reach (anchor_max_prior_error_m 3 m) on
# tbv_mine_reach.yaml, set a priori and checked on training seeds 101-110
# (configs/bench/mine_train_measured_reach.yaml: opposite recall 0.722 -> 0.668, no false opposite
# loop either way; no training seed drifts like held-out seed 237, whose 261 false loops it is
# meant to prevent). The rule, written down before this suite was first run: tbv_mine_reach.yaml
# gets anchor_max_prior_error_m: 3 if, summed over these ten seeds, it accepts no more false
# opposite-direction loops, has no more dangerous failures under either truth rule, and closes a
# share of the opposite opportunities at most 0.06 below the file without it (the training cost).
# Nothing is tuned on these seeds.
#   rslam bench configs/bench/mine_measured_reach_fresh_seeds.yaml -j 2
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_measured_reach_fresh_seeds
seeds: 241-250
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: measured_reach
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_max_prior_error_m=3.0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
