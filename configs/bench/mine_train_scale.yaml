# Session 13's choice of configs/radar4d/tbv_mine_reach.yaml on the TRAINING seeds 101-110: the
# anchored prior's reach without the odometry's online Doppler-scale calibration (docs/results.md,
# "Session 13"). Rows: tbv_mine.yaml (session 12's file: scale calibrated, reach 250 m), then
# without calibration at 250 / 500 / 800 (tbv_mine_reach.yaml) / 1 500 m (its first version), and
# the scale frozen after 300 m with a 500 m reach.
#   rslam bench configs/bench/mine_train_scale.yaml -j 2
# Since session 14 tbv_mine_reach.yaml sets anchor_deferred: true; the rows below pin it off, as
# they were run.
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_train_scale
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: no_scale_250
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.anchor_max_path_m=250, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: no_scale_500
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.anchor_max_path_m=500, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: no_scale_1500
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.anchor_max_path_m=1500, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: scale_frozen_after_300m_500
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.odom.params.calibration_freeze_after_m=300, nodes.loops_opposite.params.anchor_max_path_m=500, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
  # The short routes (30 %), the check the session-12 choice also used.
  - { name: short_mine, set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.3] }
