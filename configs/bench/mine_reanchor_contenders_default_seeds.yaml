# Held-out seeds 201-210 (session 24), evaluation only: the rows of
# configs/bench/mine_reanchor_contenders_fresh_seeds.yaml (its rule K decides what is run here) on
# the seeds of the README's headline row, under the same five conditions against tbv_mine before
# any goes into tbv_mine.yaml. For `contenders` this is a check on the known failure of session 23
# (seed 204, configs/bench/mine_consistency_default_seeds.yaml), which suggested the option: not a
# clean evaluation.
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT; the paired figures: OUT/summary.md.
# Result (session 24): reanchor3 holds all five — the same counts as tbv_mine (false 0 / 0,
# dangerous 0 / 0, same-direction recall 0.672, opposite 0.706, 4 026 edges), 7 of 6 677 accepted
# loops on another keyframe (seed 201: 1, seed 207: 6), each nearer its query in truth; SLAM ATE
# moved on seeds 201 (+0.0002 m) and 207 (-0.0003 m) only -> reanchor_steps 3 went into
# tbv_mine.yaml, and tbv_mine here pins 1 since. The row `contenders` ran at commit 23b3a3b (the
# option before edec512; withdrawn after seeds 361-370, see there): a measurement, no decision. The
# row `both` was dropped unrun with it.
#   rslam bench configs/bench/mine_reanchor_contenders_default_seeds.yaml -j 2 --no-cache
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_reanchor_contenders_default_seeds
seeds: 201-210
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: tbv_mine, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=1, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: reanchor3, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.reanchor_steps=3, nodes.loops.params.consistency_window_m=0.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - { name: contenders, config: ../radar4d/tbv_mine.yaml, set: [nodes.loops.params.consistency_window_m=20.0, nodes.loops.params.consistency_min_loops=2, nodes.loops.params.consistency_contenders=true, nodes.loops.params.reanchor_steps=1, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
