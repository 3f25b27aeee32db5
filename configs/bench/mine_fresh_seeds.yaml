# Seeds 211-220, never used before session 13: the mine's default file, its recall-first variant
# (tbv_mine_reach.yaml, anchored prior over 800 m) and that variant's first version at 1 500 m.
# 800 m is the largest reach whose accepted
# opposite edges stayed within 3.2 m along the axis on the training seeds (configs/bench/
# mine_train_scale.yaml; at 1 500 m: 5.9 m), chosen after 201-210 had shown the 1 500 m variant's
# failures at ~900 m of anchor path, so 201-210 no longer judge that choice; these seeds do
# (docs/results.md, "Session 13").
#   rslam bench configs/bench/mine_fresh_seeds.yaml -j 2
# Since session 14 tbv_mine_reach.yaml sets anchor_deferred: true; the rows below pin it off, as
# they were run.
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_fresh_seeds
seeds: 211-220
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: reach_1500
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.anchor_max_path_m=1500, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
