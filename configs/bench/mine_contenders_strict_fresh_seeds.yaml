# Seeds 371-380, never used before (session 24): tbv_mine.yaml as shipped (with reanchor_steps 3)
# against the same file with the same-direction node's consistency check (consistency_window_m 20,
# min 2) and its rejected candidates kept as contenders (consistency_contenders) as changed at commit
# edec512: only a candidate that passes by the contenders' support against most of its recent loops
# accepts them late. The option before that change held rule K on seeds 361-370 but there accepted
# seed 361's dangerous loop again after the check had rejected it
# (configs/bench/mine_reanchor_contenders_fresh_seeds.yaml).
# Training seeds 101-110 (reasoning, not a new run): the option before the change accepted no
# contender there (configs/bench/mine_train_contenders.yaml, the same runs as the check alone), and
# the changed one accepts a subset of what it would, so its training runs are those too: seed 103's
# wrong loop rejected, nothing else.
# Rule K', written before this suite was run: the row `contenders` goes into tbv_mine.yaml if,
# against `tbv_mine`, on these seeds
#   (1) no more loops of either direction are accepted false, under either truth rule;
#   (2) no more dangerous failures under either truth rule;
#   (3) same-direction recall (loops.by_direction.same) falls by at most 0.02;
#   (4) opposite-direction recall falls by at most 0.02;
#   (5) the paired median SLAM ATE difference is at most +0.02 m;
# and then the same five hold on seeds 201-210 (configs/bench/mine_contenders_strict_default_seeds.yaml),
# which for this option is a check on the known failure that suggested it (seed 204, session 23),
# not a clean evaluation.
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
# Result (session 24): rule K' holds, with nothing to show — the check rejected no candidate on these
# ten seeds, and the rows are the same runs: false 0 / 0, dangerous 0 / 0, same-direction 996 true
# (recall 0.669), opposite 5 749 (0.713), SLAM ATE 0.670 ± 0.125 m (29.0 % of odometry), paired
# median 0.000 m.
#   rslam bench configs/bench/mine_contenders_strict_fresh_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_contenders_strict_fresh_seeds
seeds: 371-380
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: contenders, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.consistency_contenders=true, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
