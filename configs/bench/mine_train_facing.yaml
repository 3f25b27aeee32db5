# Training seeds 101-110, both mine files as shipped after session 17 (session 18): where the
# accepted opposite-direction loops that the overlap rule calls false come from. On seeds 251-260
# the reach file's three were placed right (0.2 m, 0.4 deg from the truth) but joined keyframes only
# 3.4-3.9 m apart at a junction turn (150 deg), whose views share 17-26 % — outside the 6-15 m
# window in which facing radars share a view (scripts/facing_profile.py). This suite measures,
# on training seeds only, how the accepted opposite loops' truth depends on their separation.
#   rslam bench configs/bench/mine_train_facing.yaml -j 2
rslam_suite: 1
name: mine_train_facing
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  # The lower end of that window as a gate on the facing search (loop.tbv facing_min_separation_m):
  # over every judged opposite candidate of the reach rows above, pairs under 5 m apart in truth
  # share >= 30 % of their view in at most 26 % of cases (3-4 m: 5 %), from 5 m on in about half or
  # more (scripts/facing_profile.py on the reach rows' run folders).
  - { name: tbv_mine_reach_min5, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.facing_min_separation_m=5.0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_min5, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=5.0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
