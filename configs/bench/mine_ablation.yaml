# Loop closure in degenerate tunnels and opposite-direction revisits (issue #12): the parts of
# configs/radar4d/tbv_mine.yaml switched off one at a time, on held-out seed 202 (every model
# and threshold was chosen on training seeds 101-110). Run: rslam bench configs/bench/mine_ablation.yaml -j 2
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_ablation
pipelines:
  - { name: full, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: no_degeneracy_handling
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_max_path_m=250.0
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops.params.registration.params.remap_degenerate_directions=false
      - nodes.loops_opposite.params.registration.params.remap_degenerate_directions=false
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: no_odometry_along_axis
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_max_path_m=250.0
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops.params.along_axis_from_odometry=false
      - nodes.loops.params.reanchor_distance_m=0
      - nodes.loops_opposite.params.along_axis_from_odometry=false
      - nodes.loops_opposite.params.reanchor_distance_m=0
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
      # without reanchoring there is no prior to move (a config error otherwise, since session 9)
      - nodes.loops.params.reanchor_on_estimate=false
      - nodes.loops_opposite.params.reanchor_on_estimate=false
  - name: no_estimate_feedback  # along the axis the odometry's position (session 7's full)
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops.params.along_axis_prior=odometry, nodes.graph.params.mode=batch, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: no_moved_edges  # accepted edges stay where they were first put (session 8's way)
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops.params.reanchor_on_estimate=false, nodes.loops_opposite.params.reanchor_on_estimate=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: loop_registration_threshold_002  # the same-direction registration's conditioning threshold of session 8
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops.params.registration.params.degeneracy_threshold=0.02, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: opposite_registration_threshold_002  # the opposite-direction registration's threshold before session 10
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.registration.params.degeneracy_threshold=0.02, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: no_online_calibration  # the odometry does not estimate its Doppler scale and mount yaw (session 10)
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.odom.params.calibrate_scale=false, nodes.odom.params.calibrate_mount_yaw=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: no_facing_margin
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_axis_margin_m=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: tbv_loop_information
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.graph.params.loop_information=scaled_odometry, nodes.graph.params.loop_information_scale=2e-6, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0]
  - name: conditioning_features
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_max_path_m=250.0
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops.params.verifier.params.model=models/radar4d/mine/same_loop_verifier_conditioning.yaml
      - "nodes.loops.params.verifier.params.features=[d_odom, d_sc, d_align, reg_log_min_fraction, reg_constrained_dof]"
      - nodes.loops.params.threshold=0.9  # the paper's; no false training candidate above 0.470
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: no_yaw_gate
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops.params.max_yaw_disagreement_deg=0, nodes.loops_opposite.params.max_yaw_disagreement_deg=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: opposite_verifier_seed101  # the opposite-direction verifier of one training seed, its threshold
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_max_path_m=250.0
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.verifier.params.model=models/radar4d/mine/opposite_loop_verifier_seed101.yaml
      - nodes.loops_opposite.params.threshold=0.92
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: no_opposite_submaps
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.threshold=1.0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: paper_single_node
    config: ../radar4d/tbv.yaml
    set:
      - nodes.loops.params.alignment_classifier.params.model=models/radar4d/mine/alignment_cfear.yaml
      - nodes.loops.params.verifier.params.model=models/radar4d/mine/loop_verifier.yaml
sequences:
  - name: mine_seed202
    set: [nodes.data.params.world=mine, nodes.data.params.seed=202]
