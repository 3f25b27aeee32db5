# Session 14, TRAINING seeds 101-110: loop.tbv's run-measured reach (anchor_max_prior_error_m) on
# tbv_mine_reach.yaml. Each new anchor is compared with the prior the earlier anchors gave for it;
# the largest error per metre of path so far bounds the reach to 3 m of expected error (the facing
# window's margin, the criterion session 13 chose the 800 m reach by). 3 m and the 100 m shortest
# measuring path were set before this suite was run, from that criterion and from a registration's
# decimetre error, not fitted here (docs/results.md, "Session 14").
#   rslam bench configs/bench/mine_train_measured_reach.yaml -j 2
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_train_measured_reach
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: measured_reach
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_max_prior_error_m=3.0, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
