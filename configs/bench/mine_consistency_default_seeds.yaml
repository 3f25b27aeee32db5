# The held-out seeds 201-210 (session 23; evaluation only): tbv_mine.yaml as shipped (no consistency
# check) against the same-direction node's consistency check as adopted under rules H and J
# (consistency_window_m 20 with consistency_min_loops 1, configs/bench/mine_consistency_min1_fresh_seeds.yaml)
# and with consistency_min_loops 2 (rule H's). The check was in tbv_mine.yaml at commit e5fde3f;
# this suite's measurement of it took it out again.
# Result (session 23; counts /usr/bin/python3 scripts/loop_counts.py OUT): see docs/results.md
# "Session 23". Seed 204: a revisit's same-direction loops from query 615 on, placed ~6 m off along
# the tunnel by the prior (all consistent with each other), outvoted the right loops from 696 on
# (0 of 12 agreeing), so the estimate never came right and the early edges were never moved:
# SLAM ATE 0.64 -> 2.31 m, 40 loops false by the 6 m rule.
#   rslam bench configs/bench/mine_consistency_default_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_consistency_default_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent_min1, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=1, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: consistent, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_contenders=false, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
