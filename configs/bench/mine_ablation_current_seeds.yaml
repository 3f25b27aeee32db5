# Issue #12's ablation over the ten held-out seeds 201-210 with configs/radar4d/tbv_mine.yaml as
# shipped since session 25 as the base (configs/bench/mine_ablation_seeds.yaml keeps the ablation of
# the file of session 11, its rows pinned to it): the parts the issue names switched off one at a time —
# degeneracy handling (no solution remapping in either loop node's registration), the prior along the
# tunnel axis (the registration's own position there: no odometry, estimate, anchors or reanchoring),
# measured loop information (TBV's odometry information x 2e-6 instead), conditioning features in the
# same-direction verifier (on: its conditioning model), opposite-direction submaps (the opposite node
# accepts nothing). Every model and threshold was chosen on training seeds 101-110; nothing here is
# chosen, it is a measurement. Row full is the file (its runs are those of row fallback of
# configs/bench/mine_anchor_fallback_default_seeds.yaml, the same resolved configuration).
# Result (session 25, docs/results.md "Session 25"): no_opposite_submaps +0.921 m paired median SLAM ATE
# (10 of 10 higher); no_prior_along_axis -0.168 m but 2 781 false / 1 130 dangerous loops; tbv_loop_information
# -0.205 m, SLAM t_rel 0.703 -> 0.543 %; no_degeneracy_handling and conditioning_features within 0.012 m.
#   rslam bench configs/bench/mine_ablation_current_seeds.yaml -j 2 --no-cache      (60 runs)
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_ablation_current_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: full, config: ../radar4d/tbv_mine.yaml, set: [nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: no_degeneracy_handling
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops.params.registration.params.remap_degenerate_directions=false
      - nodes.loops_opposite.params.registration.params.remap_degenerate_directions=false
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: no_prior_along_axis
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops.params.along_axis_from_odometry=false
      - nodes.loops.params.reanchor_distance_m=0
      - nodes.loops.params.reanchor_on_estimate=false
      - nodes.loops_opposite.params.along_axis_from_odometry=false
      - nodes.loops_opposite.params.reanchor_distance_m=0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: tbv_loop_information
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.graph.params.loop_information=scaled_odometry, nodes.graph.params.loop_information_scale=2e-6]
  - name: conditioning_features
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops.params.verifier.params.model=models/radar4d/mine/same_loop_verifier_conditioning.yaml
      - "nodes.loops.params.verifier.params.features=[d_odom, d_sc, d_align, reg_log_min_fraction, reg_constrained_dof]"
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: no_opposite_submaps
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.threshold=1.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
