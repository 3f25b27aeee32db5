# Training seeds 101-110 (session 23): the same-direction loop node of tbv_mine.yaml with the
# consistency check against its own recent loops (consistency_window_m; loop.tbv).
# Why: the dangerous failure left in the default file on the training seeds (seed 103, query 693,
# candidate 89: 7.5 m apart in truth sharing 4.5 % of the view, its edge saying 0.07 m) breaks the
# sequence of its revisit: the loops of queries 681-691 tie each query to the keyframe ~609 before
# it, 693 to the one 604 before, 7 m further along the tunnel than the odometry puts it. Every
# loop of the node chained with the odometry on both passes predicts where the next one goes.
# Settings chosen before any run: 20 m of recent queries (~13 loops), 2 m + 5 % of the odometry
# chained (the edge-error line of loops.edge_error; TBV's odom_sigma), at least 2 loops to compare.
# Pre-checked by a throwaway replay (not in the repository; this suite's runs supersede it) on this
# file's training runs from session 22 (loops.csv + keyframes.csv, the accepted loops in order):
# seed 103's loop inconsistent with all 11 recent loops, none of the 1 003 true same-direction loops
# rejected; seed 109's (placed right, 6.49 m apart) passes;
# insensitive to the window (10 / 20 / 40 m) and min_loops 1 / 2; at 1 m + 2 % 5 true ones go.
# consistent_deferred (added after the fresh seeds 341-350 of rule H, whose one dangerous loop —
# seed 346, query 609 — came second in its revisit, with one loop to compare with, below
# consistency_min_loops 2): such a candidate is held until enough of the node's loops, later ones
# included, lie within the window (consistency_defer), then judged. That option and its row were
# removed after this result; to rerun them: git checkout faa9fdc, this suite there.
# Result (session 23; counts /usr/bin/python3 scripts/loop_counts.py OUT): `consistent` rejects one
# candidate in ten runs, seed 103's false loop; SLAM ATE 0.705 m in both rows to the last digit
# shown, same-direction 1 004 true / 1 false -> 1 004 / 0, dangerous (distance / overlap) 2 / 1 ->
# 1 / 0 (seed 109's, placed right 6.49 m apart, false by the 6 m line only) -> the candidate for
# rule H. `consistent_deferred`: worse — same-direction 978 true / 2 false, recall 0.691 -> 0.673,
# SLAM ATE 0.708 m: on seed 101 the first two loops of a revisit (603, 604 -> 4), 4 m off, were held
# together, confirmed each other and then vetoed 11 true loops; the file without deferral moves
# those two edges with later estimates (reanchor_on_estimate), held loops do not move. Not a candidate.
# consistent_min1 (added with consistent_deferred, for the same seed 346): one loop to compare with is
# enough to judge by (consistency_min_loops 1). Result: the same runs as `consistent`.
# The check went into tbv_mine.yaml under rules H and J (fresh seeds 341-360) and came out again on
# the held-out seeds 201-210 (configs/bench/mine_consistency_default_seeds.yaml, seed 204).
#   rslam bench configs/bench/mine_train_consistency.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_consistency
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=0.0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent_min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=1, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
