# Seeds 341-350, never used before (session 23): tbv_mine.yaml as shipped against the same file
# with the same-direction node's consistency check (consistency_window_m: 20; chosen on training
# seeds 101-110, configs/bench/mine_train_consistency.yaml, where it removes seed 103's false
# same-direction loop and no true one).
# Rule H, written before this suite was run: `consistency_window_m: 20` goes into tbv_mine.yaml's
# `loops` node if, against the file as shipped, on these seeds
#   (1) no more loops of either direction are accepted false, under either truth rule;
#   (2) no more dangerous failures under either truth rule;
#   (3) same-direction recall (loops.by_direction.same) falls by at most 0.02;
#   (4) opposite-direction recall falls by at most 0.02;
#   (5) the paired median SLAM ATE difference is at most +0.02 m.
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
# Result (session 23): rule H holds on all five — (1) false loops 1 / 1 -> 1 / 1 (distance / overlap
# rule), (2) dangerous 1 / 1 -> 1 / 1, (3) same-direction recall 0.677 -> 0.677 (1 010 -> 1 009
# true), (4) opposite 0.714 -> 0.714, (5) paired median SLAM ATE 0.000 m (0.727 m both) -> adopted.
# It did not catch the one dangerous loop here (seed 346, query 609 -> candidate 6, 7.0 m apart,
# sharing 5 % of the view: the second loop of its revisit, one loop to compare with, below
# consistency_min_loops 2) and rejected one true loop (seed 343).
# Row consistent_min1 was added after rule H had been decided and rule J adopted (seeds 351-360): a
# measurement on these seen seeds of the file as it was then (commit e5fde3f), not a decision: seed
# 346's loop rejected too, dangerous 1 / 1 -> 0 / 0. The held-out seeds 201-210 then took the check
# out of tbv_mine.yaml again (configs/bench/mine_consistency_default_seeds.yaml: seed 204).
# The row tbv_mine pins the check off: it is this suite's baseline whatever the file says.
#   rslam bench configs/bench/mine_consistency_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_consistency_fresh_seeds
seeds: 341-350
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=0.0, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent_min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=1, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
