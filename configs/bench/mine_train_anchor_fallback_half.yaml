# Training seeds 101-110 on half the mine's route (route_length_scale 0.5; session 25): the anchor
# fallback where the revisits are shorter and fewer. Why: on the half mine of the integration test
# (seed 303, MineLoops.AnchorFallbackClosesOppositeLoopsOnARouteWithoutAnchors) the fallback closed
# 45 opposite loops, all true, none dangerous, yet SLAM ATE went 0.507 -> 0.805 m (odometry 0.786 m;
# with anchors 0.286 m); this asks on training seeds whether that is the rule on short routes.
# Rows as in configs/bench/mine_train_anchor_fallback.yaml, with fallback_end and no_anchors_fallback_end
# (anchor_fallback_at_end: the candidates still waiting when the input ends judged then; its decision
# is written in that file).
# Result (session 25): with anchors the fallback closed 40 opposite loops more (1 424 -> 1 464 true, the
# file's one false and one dangerous loop under the overlap rule in every row), wrong edges 8 -> 19, paired
# median SLAM ATE +0.002 m; at_end added nothing there. Without anchors the 200 m wait made SLAM worse, as on
# seed 303: 0.825 +- 0.407 -> 0.979 +- 0.448 m (recall 0.009 -> 0.161); with at_end 0.485 +- 0.445 m (recall
# 0.416, 0 false, 62 wrong edges of 1 441), about the file's 0.466 m.
#   rslam bench configs/bench/mine_train_anchor_fallback_half.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_anchor_fallback_half
seeds: 101-110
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
  - name: fallback_end
    config: ../radar4d/tbv_mine.yaml
    set:
      - "nodes.loops_opposite.feedback=[graph.estimate]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=200.0
      - nodes.loops_opposite.params.anchor_fallback_at_end=true
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
  - name: no_anchors_fallback_end
    config: ../radar4d/tbv_mine.yaml
    set:
      - nodes.loops_opposite.params.anchor_min_translation_fraction=1.0
      - "nodes.loops_opposite.feedback=[graph.estimate]"
      - nodes.loops_opposite.params.anchor_fallback_after_m=200.0
      - nodes.loops_opposite.params.anchor_fallback_at_end=true
      - nodes.graph.params.loop_information=measured
      - nodes.graph.params.loop_information_scale=1e-2
sequences:
  - { name: mine_half, set: [nodes.data.params.world=mine, nodes.data.params.route_length_scale=0.5] }
