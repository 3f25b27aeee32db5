# Seeds 281-290, never used before (session 18): the facing search's lower separation limit
# (loop.tbv facing_min_separation_m 5.0) on both mine files. Why: the reach file's three false
# opposite loops of seeds 251-260 (diagnosed after the fact, nothing tuned on them) were placed
# right — 0.2 m and 0.4 deg from the truth — but joined keyframes only 3.4-3.9 m apart at a junction
# turn, facing each other so closely that each looks past the other (ground-truth overlap 17-26 %).
# On training seeds 101-110 (configs/bench/mine_train_facing.yaml) facing pairs under 5 m apart
# share >= 30 % of their view in at most 26 % of cases, from 5 m on in about half or more; the
# accepted opposite loops the edge put under 5 m were 6 of 5 960 on the reach file (1 false) and 9
# of 2 646 on the default (4 false).
# The rules, written down before this suite was first run (sums over the ten seeds; false =
# loops.by_direction.opposite.accepted_false, the overlap rule; dangerous under both rules):
#  A. For each file, facing_min_separation_m: 5.0 is adopted if its row accepts no more false
#     opposite-direction loops than the file as shipped, has no more dangerous failures under
#     either rule, an opposite recall at most 0.01 lower, and a paired median SLAM ATE difference
#     of at most +0.02 m.
#  B. Then (session 14's rule) the reach file's loop and odometry settings replace the default's in
#     tbv_mine.yaml if the reach file's row chosen by A accepts no false opposite-direction loop, has
#     no more dangerous failures under either rule than the default's row chosen by A, and closes a
#     larger share of the opposite opportunities.
# Nothing is tuned on these seeds.
#   rslam bench configs/bench/mine_facing_fresh_seeds.yaml -j 2
rslam_suite: 1
name: mine_facing_fresh_seeds
seeds: 281-290
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach_min5, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.facing_min_separation_m=5.0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_min5, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops_opposite.params.facing_min_separation_m=5.0, nodes.odom.params.calibration_pair_gate=estimate, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
