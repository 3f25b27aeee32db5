# Seeds 231-240, never used before: loop.tbv's anchor_deferred on the recall-first mine file,
# chosen on training seeds 101-110 (configs/bench/mine_train_deferred.yaml: opposite recall
# 0.494 -> 0.722, no false opposite loop, dangerous 1 / 1 either way). The rule, written down before
# this suite was first run: tbv_mine_reach.yaml gets anchor_deferred: true if, summed over these ten
# seeds, the deferred variant accepts no more false opposite-direction loops and has no more
# dangerous failures under either truth rule than tbv_mine_reach.yaml without it, and closes a larger
# share of the opposite-direction opportunities. Nothing is tuned on these seeds.
#   rslam bench configs/bench/mine_deferred_fresh_seeds.yaml -j 2
# Since session 14 tbv_mine_reach.yaml sets anchor_deferred: true; the rows below pin it off, as
# they were run.
# Data and models: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (defaults).
rslam_suite: 1
name: mine_deferred_fresh_seeds
seeds: 231-240
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: reach_deferred
    config: ../radar4d/tbv_mine_reach.yaml
    set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.odom.params.nonholonomic_max_off_axis_mps=0, nodes.loops_opposite.params.anchor_deferred=true, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
