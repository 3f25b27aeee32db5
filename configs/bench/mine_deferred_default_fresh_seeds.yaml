# Seeds 301-310, never used before (session 20): loops that wait for an anchor (loop.tbv
# anchor_deferred, session 14's option of the reach file) in the default mine file, tbv_mine.yaml,
# which keeps its online scale calibration and its 250 m reach; the reach file as shipped for rule B.
# Training seeds 101-110 (configs/bench/mine_train_reach_calibration.yaml; SLAM ATE, opposite
# true / false under the overlap rule, opposite recall, dangerous distance / overlap):
#   tbv_mine.yaml                      0.951 +- 0.268 m  2 649 / 0  0.246  2 / 1
#   + anchor_deferred                  0.899 +- 0.234 m  3 376 / 0  0.416  2 / 1
#   + anchor_deferred, 400 m reach     0.832 +- 0.213 m  4 219 / 2  0.543  4 / 3  (not a candidate)
#   tbv_mine_reach.yaml                1.023 +- 0.147 m  5 953 / 1  0.728  1 / 1
#   tbv_mine_reach.yaml + calibration  0.807 +- 0.104 m  5 850 / 14 0.713 16 / 15 (not a candidate)
# The rules, written down before this suite was first run (sums over the ten seeds; false =
# loops.by_direction.opposite.accepted_false, the overlap rule; dangerous under both rules;
# counts from scripts/loop_counts.py OUT, SLAM ATE from OUT/summary.md):
#  A. anchor_deferred: true is adopted in tbv_mine.yaml if its row accepts no more false
#     opposite-direction loops than the file as shipped, has no more dangerous failures under either
#     rule, an opposite recall not lower, and a paired median SLAM ATE difference (deferred - shipped)
#     of at most +0.02 m.
#  B. Then (sessions 14 and 18's rule) the reach file's loop and odometry settings replace the
#     default's if the reach file's row accepts no false opposite-direction loop, has no more
#     dangerous failures under either rule than the default's row chosen by A, and closes a larger
#     share of the opposite opportunities.
# Nothing is tuned on these seeds.
#   rslam bench configs/bench/mine_deferred_default_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_deferred_default_fresh_seeds
seeds: 301-310
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_deferred, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops_opposite.params.anchor_max_path_m=250.0, nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops_opposite.params.anchor_deferred=true, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine_reach, config: ../radar4d/tbv_mine_reach.yaml, set: [nodes.loops_opposite.params.anchor_prior_rescaled=false, nodes.graph.params.rescale_odometry=false, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
