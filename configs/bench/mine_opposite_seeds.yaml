# Issue #12's opposite-direction loops over the ten held-out seeds 201-210 (session 12): the shipped
# configs/radar4d/tbv_mine.yaml against its opposite-direction node with one part of session 12 off
# at a time. Every choice was made on training seeds 101-110 (docs/results.md, "Anchored").
#   rslam bench configs/bench/mine_opposite_seeds.yaml -j 2      (50 runs)
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_opposite_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: full, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  # Session 11's opposite-direction node: TBV labels (the verifier remade on today's simulator, its
  # no-false threshold 0.960 rounded up), the odometry along the axis and edges moved with the
  # graph's estimate, the largest-overlap facing keyframe, every opposite angle.
  - name: session11_opposite
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_max_path_m=250.0
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.verifier.params.model=models/radar4d/mine/opposite_loop_verifier_distance.yaml
      - nodes.loops_opposite.params.threshold=0.961
      - nodes.loops_opposite.params.along_axis_prior=odometry
      - "nodes.loops_opposite.feedback=[graph.estimate]"
      - nodes.loops_opposite.params.reanchor_on_estimate=true
      - nodes.loops_opposite.params.facing_target_separation_m=0
      - nodes.loops_opposite.params.facing_max_separation_m=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  # The along-axis prior as in session 11 (odometry, edges moved with the estimate), all else shipped.
  - name: no_anchored_prior
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_max_path_m=250.0
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=odometry
      - "nodes.loops_opposite.feedback=[graph.estimate]"
      - nodes.loops_opposite.params.reanchor_on_estimate=true
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: distance_labels
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_max_path_m=250.0
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.verifier.params.model=models/radar4d/mine/opposite_loop_verifier_distance.yaml
      - nodes.loops_opposite.params.threshold=0.961
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: all_opposite_angles
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.opposite_min_yaw_deg=90, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
