# Seen seeds 334, 346 and 361 (session 24; a measurement, not a decision): the three fresh seeds on
# which a same-direction dangerous loop was found in sessions 22-24 (334: 646 -> 40, 4.3 m; 346:
# 609 -> 6, 7.0 m, second of its revisit; 361: 615 -> 8, 3.8 m), through tbv_mine.yaml as shipped
# since session 24 (the consistency check with contenders, reanchor_steps 3) and the same file
# without the check. Row min1 (consistency_min_loops 1) was added after rule L
# (configs/bench/mine_contenders_min1_fresh_seeds.yaml) put it into tbv_mine.yaml; tbv_mine pins 2
# since, as it was run.
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
#   rslam bench configs/bench/mine_contenders_seen_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_contenders_seen_seeds
seeds: [334, 346, 361]
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: without_check, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_min_loops=2, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_min_loops=1, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
