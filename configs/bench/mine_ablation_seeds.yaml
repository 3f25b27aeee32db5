# Issue #12's ablation over the ten held-out seeds 201-210: the parts of
# configs/radar4d/tbv_mine.yaml the issue names (degeneracy handling, the odometry / pose graph
# along the tunnel axis, measured loop information, conditioning features, opposite-direction
# submaps) switched off one at a time; rows as in configs/bench/mine_ablation.yaml (seed 202,
# every row). Every model and threshold was chosen on training seeds 101-110.
#   rslam bench configs/bench/mine_ablation_seeds.yaml -j 2      (60 runs)
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_ablation_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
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
  - name: no_opposite_submaps
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.threshold=1.0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
