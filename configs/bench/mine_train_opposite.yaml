# How session 12 chose the opposite-direction node of configs/radar4d/tbv_mine.yaml, on the
# training seeds 101-110 only (docs/results.md, "Anchored opposite-direction loops"): from the
# verifier trained on labels across the axis (under session 11's along-axis prior) through the
# anchored prior and its gates, one step per row; the last row is the shipped file
# (configs/bench/mine_train_seeds.yaml runs it on the short route too).
#   rslam bench configs/bench/mine_train_opposite.yaml -j 2      (130 runs, ~45 min warm)
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_train_opposite
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - name: axis_labels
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
      - nodes.loops_opposite.params.facing_target_separation_m=0
      - nodes.loops_opposite.params.facing_max_separation_m=0
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_100
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=100
      - nodes.loops_opposite.params.facing_target_separation_m=0
      - nodes.loops_opposite.params.facing_max_separation_m=0
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_200
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=200
      - nodes.loops_opposite.params.facing_target_separation_m=0
      - nodes.loops_opposite.params.facing_max_separation_m=0
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_100_target11
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=100
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=0
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_200_target11
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=200
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=0
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_300_target11
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=300
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=0
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_200_t11_max14
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=200
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=14
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_300_t11_max14
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=300
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=14
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: anchored_500_t11_max14
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=500
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=14
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: a300_t11_max14_tf02
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=300
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=14
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0.2
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: a500_t11_max14_tf02
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=500
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=14
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0.2
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=0
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: a300_t11_max14_tf02_yaw25
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_prior_rescaled=false
      - nodes.graph.params.rescale_odometry=false
      - nodes.loops_opposite.params.anchor_deferred=false
      - nodes.odom.params.nonholonomic_max_off_axis_mps=0
      - nodes.loops_opposite.params.along_axis_prior=anchored
      - nodes.loops_opposite.params.anchor_max_path_m=300
      - nodes.loops_opposite.params.facing_target_separation_m=11
      - nodes.loops_opposite.params.facing_max_separation_m=14
      - nodes.loops_opposite.params.anchor_min_translation_fraction=0.2
      - nodes.loops_opposite.params.anchor_max_yaw_disagreement_deg=2.5
      - nodes.loops_opposite.params.opposite_min_yaw_deg=90
      - nodes.loops_opposite.params.facing_min_separation_m=0
      - nodes.odom.params.calibration_pair_gate=estimate
      - nodes.loops.params.reanchor_steps=1
      - nodes.loops.params.consistency_window_m=0.0
      - "nodes.loops_opposite.feedback=[]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=0.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - { name: shipped, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
