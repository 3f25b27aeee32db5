# Session 14, TRAINING seeds 101-110: loop.tbv's anchor_deferred on the recall-first mine file
# (tbv_mine_reach.yaml). An opposite-direction candidate that the verifier and the gates accept but
# that has no anchor within reach yet is kept and judged again when a later anchor brings it within
# reach (docs/results.md, "Session 14").
#   rslam bench configs/bench/mine_train_deferred.yaml -j 2
# Since session 14 tbv_mine_reach.yaml sets anchor_deferred: true; the rows below pin it off, as
# they were run.
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_train_deferred
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: reach_deferred
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=true, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
