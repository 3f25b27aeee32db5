# Seeds 351-360, never used before (session 23): tbv_mine.yaml as shipped (the same-direction node's
# consistency check with consistency_min_loops 2) against consistency_min_loops 1 — a loop with one
# earlier loop of its revisit to compare with is judged by it. Why: on fresh seeds 341-350 the one
# dangerous loop (seed 346, query 609) was the second of its revisit, one loop to compare with, and
# went unjudged; the hypothesis comes from evaluation data, so it is decided on seeds not seen. The
# risk: a wrong first loop of a revisit vetoes the right ones after it for 20 m (unless a later
# estimate moves its edge). Training seeds 101-110: configs/bench/mine_train_consistency.yaml row
# consistent_min1.
# Rule J, written before this suite was run: `consistency_min_loops: 1` goes into tbv_mine.yaml's
# `loops` node if, against the file as shipped, on these seeds
#   (1) no more loops of either direction are accepted false, under either truth rule;
#   (2) no more dangerous failures under either truth rule;
#   (3) same-direction recall (loops.by_direction.same) falls by at most 0.02;
#   (4) opposite-direction recall falls by at most 0.02;
#   (5) the paired median SLAM ATE difference is at most +0.02 m;
# and on the training seeds the row consistent_min1 has no more false or dangerous loops than
# consistent and a same-direction recall at most 0.02 lower.
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
# Result (session 23): the two rows identical (SLAM ATE 0.614 +- 0.154 m, 0 / 0 dangerous, the check
# firing once, seed 360, in both), the training rows identical too: rule J held, and min_loops 1 went
# into tbv_mine.yaml (commit e5fde3f) — until the held-out seeds 201-210 took the whole check out
# again (configs/bench/mine_consistency_default_seeds.yaml: on seed 204 a revisit's loops placed ~6 m
# off by one prior outvoted the right ones; SLAM ATE 0.64 -> 2.31 m, 40 loops false by the 6 m rule).
#   rslam bench configs/bench/mine_consistency_min1_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_consistency_min1_fresh_seeds
seeds: 351-360
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent_min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=1, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
