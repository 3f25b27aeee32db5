# Held-out seeds 201-210 (session 24): the rows of configs/bench/mine_contenders_strict_fresh_seeds.yaml,
# run here only if its rule K' held there, under the same five conditions against tbv_mine before the
# option goes into tbv_mine.yaml. For this option a check on the known failure of session 23 (seed
# 204, configs/bench/mine_consistency_default_seeds.yaml) that suggested it, not a clean evaluation.
# Row contenders_min1 (consistency_min_loops 1) was added for rule L
# (configs/bench/mine_contenders_min1_fresh_seeds.yaml) and is run only if rule L held there.
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
#   rslam bench configs/bench/mine_contenders_strict_default_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_contenders_strict_default_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: contenders, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.consistency_contenders=true, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: contenders_min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=1, nodes.loops.params.consistency_contenders=true, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
