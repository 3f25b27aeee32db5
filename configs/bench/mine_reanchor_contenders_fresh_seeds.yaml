# Seeds 361-370, never used before (session 24): tbv_mine.yaml as shipped against two changes to its
# same-direction node, each chosen on training seeds 101-110, and both together:
# - reanchor3: reanchor_steps 3 — a newly accepted loop's edge follows its relative pose along the
#   path to the keyframe nearest the query (configs/bench/mine_train_reanchor_steps.yaml: 7 of
#   ~7 000 loops moved, each nearer its query in truth; seed 109's dangerous loop placed right
#   6.49 m apart goes to the keyframe 0.17 m away; dangerous 2 / 1 -> 1 / 1; SLAM ATE unchanged);
# - contenders: the consistency check of session 23 (consistency_window_m 20, min 2) with the
#   candidates it rejects kept as contenders (consistency_contenders; configs/bench/
#   mine_train_contenders.yaml: on training the same runs as the check alone — seed 103's lone wrong
#   loop rejected, nothing else; no training seed has a revisit whose first loops are wrong);
# - both.
# Rule K, written before this suite was run, for each of reanchor3 and contenders against tbv_mine:
#   (1) no more loops of either direction are accepted false, under either truth rule;
#   (2) no more dangerous failures under either truth rule;
#   (3) same-direction recall (loops.by_direction.same) falls by at most 0.02;
#   (4) opposite-direction recall falls by at most 0.02;
#   (5) the paired median SLAM ATE difference is at most +0.02 m.
# A change that holds rule K here is then run on the held-out seeds 201-210
# (configs/bench/mine_reanchor_contenders_default_seeds.yaml) under the same five conditions before
# it goes into tbv_mine.yaml — for contenders that is a check on the known failure of session 23
# (seed 204) which suggested the option, not a clean evaluation. If both changes hold, both go in
# only if the row `both` holds the five conditions too, on both suites.
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
# Result (session 24): rule K holds for reanchor3, contenders and both — the four rows have the same
# counts: (1) false loops 0 / 1 -> 0 / 1 (distance / overlap rule), (2) dangerous 0 / 1 -> 0 / 1
# (seed 361's same-direction 615 -> 8, 3.76 m apart, 24 % shared), (3) same-direction recall 0.674
# (1 005 true), (4) opposite 0.702 (5 679), (5) paired median SLAM ATE 0.000 m (0.741 m).
# reanchor3 put 16 of 6 685 accepted loops on another keyframe (seed 366: 1, seed 369: 15), every one
# nearer its query in truth (369's 671: 5.68 -> 0.65 m); one seed's SLAM ATE moved by 0.001 m.
# contenders: the check rejected one candidate in ten runs, seed 361's dangerous loop (0 of 4 recent
# loops agreeing), and a later true candidate (618 -> 9) that agreed with 5 of 5 recent loops and,
# within the 2 m tolerance, with it as well accepted it again 3.3 s later: the same dangerous loop.
# That was a flaw, found here after the rule was decided: the option changed at commit edec512
# (only a candidate that passes by the contenders' support against most of its recent loops accepts
# them). The changed option is a new candidate, decided on fresh seeds 371-380
# (configs/bench/mine_contenders_strict_fresh_seeds.yaml); the rows here ran at commit 23b3a3b.
#   rslam bench configs/bench/mine_reanchor_contenders_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_reanchor_contenders_fresh_seeds
seeds: 361-370
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: reanchor3, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: contenders, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.consistency_contenders=true, nodes.loops.params.reanchor_steps=1, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: both, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.consistency_contenders=true, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
