# Training seeds 101-110 (session 24): the same-direction loop node of tbv_mine.yaml with the edge of
# a newly accepted loop following its relative pose along the path (loop.tbv reanchor_steps 3, the
# reach edges placed again under an estimate already had) instead of stopping within
# reanchor_distance_m of the retrieved keyframe.
# Why: seed 109's one dangerous loop of the default file (query 697, edge to keyframe 92, 6.49 m apart
# in truth, the edge saying 6.54 m: placed right, false by the 6 m line only) sits at the end of
# reanchor_distance_m from the keyframe retrieval gave; the keyframes of the query's own place lie
# beyond reach. Its neighbours 654 -> 50 (3.9 m) and 676 -> 73 (3.5 m) look the same.
# Setting chosen before any run: 3 steps (kMovedEdgeSteps of reanchor_on_estimate).
# Result (session 24): 7 of 6 851 accepted loops go to another keyframe (seed 109: 654, 666, 676,
# 691, 697; seed 110: 685, 687), each nearer its query in truth (697: 6.49 -> 0.17 m, 654: 3.91 ->
# 0.67 m); dangerous (distance / overlap rule) 2 / 1 -> 1 / 1 (seed 103's left), false 2 / 1 -> 1 / 1;
# SLAM ATE 0.705 m both (paired median 0.000 m), recall unchanged -> the candidate for rule K
# (configs/bench/mine_reanchor_contenders_fresh_seeds.yaml).
#   rslam bench configs/bench/mine_train_reanchor_steps.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_reanchor_steps
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: reanchor3, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
