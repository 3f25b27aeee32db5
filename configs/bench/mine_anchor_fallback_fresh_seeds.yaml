# Fresh seeds 391-400 (session 25, never run before): loop.tbv anchor_fallback_after_m 200 with the
# estimate fed back to loops_opposite, as chosen on the training seeds
# (configs/bench/mine_train_anchor_fallback.yaml: with anchors the fallback closed 2 more opposite
# loops, both true, and changed nothing else; with anchors withheld opposite recall 0.009 -> 0.518,
# 0 false opposite loops under either rule, 0 / 0 dangerous, SLAM ATE 1.254 -> 0.934 m).
# Rows as in the training suite: file (tbv_mine.yaml as shipped), fallback, no_anchors (no loop can
# become an anchor: every seed is seed 389's case), no_anchors_fallback.
# Rule M (written and committed before this suite was run): fallback goes into tbv_mine.yaml if
# (1) row fallback against row file: no more false loops (distance or overlap rule, either
#     direction), no more dangerous failures under either rule, pooled opposite recall not lower,
#     paired median SLAM ATE difference <= +0.02 m; and
# (2) row no_anchors_fallback against row no_anchors: no false opposite loop under the overlap rule,
#     no more false loops under the distance rule, no more dangerous failures under either rule,
#     pooled opposite recall >= 0.30, paired median SLAM ATE difference <= 0.
# and then the same (1) holds on seeds 201-210 (configs/bench/mine_anchor_fallback_default_seeds.yaml),
# run before the file changes.
# Result (session 25): rule M held. (1) fallback against file: the same counts but 2 more true opposite
# loops (5 506 -> 5 508; 0 false under either rule, 0 / 0 dangerous, 20 wrong edges each), paired median
# SLAM ATE 0.000 m (0.664 +- 0.190 m both). (2) no_anchors_fallback against no_anchors: opposite recall
# 0.005 -> 0.500, 0 false opposite loops under either rule, 0 / 0 dangerous both, SLAM ATE 1.395 +- 0.658
# -> 0.796 +- 0.208 m, lower on 10 of 10 seeds (paired median -0.267 m).
#   rslam bench configs/bench/mine_anchor_fallback_fresh_seeds.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_anchor_fallback_fresh_seeds
seeds: 391-400
seed_key: nodes.data.params.seed
slurm: { cpus_per_task: 1, mem_per_task_mb: 3000, time_limit: "01:00:00" }
pipelines:
  - { name: file, config: ../radar4d/tbv_mine.yaml, set: ["nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2] }
  - name: fallback
    config: ../radar4d/tbv_mine.yaml
    set:
      - "nodes.loops_opposite.feedback=[graph.estimate]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=200.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: no_anchors
    config: ../radar4d/tbv_mine.yaml
    set: [nodes.loops_opposite.params.anchor_min_translation_fraction=1.0, "nodes.loops_opposite.feedback=[]", nodes.loops_opposite.params.anchor_fallback_after_m=0.0, nodes.graph.params.loop_information=measured, nodes.graph.params.loop_information_scale=1e-2]
  - name: no_anchors_fallback
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_min_translation_fraction=1.0
      - "nodes.loops_opposite.feedback=[graph.estimate]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=200.0
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
sequences:
  - { name: mine, set: [nodes.data.params.world=mine] }
