# Training seeds 101-110 (session 24): the consistency check of session 23 (consistency_window_m 20,
# 2 m + 5 %, min 2: the `consistent` row of configs/bench/mine_train_consistency.yaml) with the
# candidates it rejects kept as contenders (loop.tbv consistency_contenders): a later candidate
# counts the contenders that agree with it as support against the recent loops that disagree, and
# one that passes so accepts them late.
# Why: a plain majority of the loops accepted first can lock in a wrong revisit. On held-out seed
# 204 (session 23, configs/bench/mine_consistency_default_seeds.yaml) the loops from query 615 were
# all placed ~6 m off along the tunnel by one prior and agreed with each other; the right loops from
# 696 on were each rejected by them (0 of 12 accepted), SLAM ATE 0.64 -> 2.31 m. PCM keeps the
# largest mutually consistent set, not the first; within a window a run of rejected loops that
# agree should win once it outnumbers the accepted ones it contradicts.
# Caveat, said before any run: seed 204 is evaluation data and its failure suggested this; no
# training seed has such a revisit, so training can only show the option costs nothing here
# (seed 103's lone wrong loop must still be rejected). The decision is taken on fresh seeds
# (configs/bench/mine_contenders_fresh_seeds.yaml) under a rule written before they are run;
# seeds 201-210 are run too, as a check on the known failure, not as a clean evaluation.
# Result (session 24): the same runs as the check alone, trajectories equal to the last digit on all
# ten seeds — one candidate rejected (seed 103's), no contender ever supported; SLAM ATE 0.705 m,
# same-direction 1 004 true / 0 false, dangerous 1 / 0 (seed 109's) in both rows.
# Row shipped_session24 (added after rule K' and the seeds 201-210 had put reanchor_steps 3, the check
# and its contenders into tbv_mine.yaml): the file as shipped then, on the training seeds (it pins
# consistency_min_loops 2 since rule L put 1 into the file; shipped_min1 is the file since).
#   rslam bench configs/bench/mine_train_contenders.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_contenders
seeds: 101-110
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: consistent, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: contenders, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.consistency_contenders=true, nodes.loops.params.reanchor_steps=1, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: shipped_session24, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_min_loops=2, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: shipped_min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_min_loops=1, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
