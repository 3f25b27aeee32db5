# Training seeds 101-110 (session 25): opposite-direction candidates deferred for want of an anchor
# judged, after a wait, with the pose graph's estimate along the axis (loop.tbv anchor_fallback_after_m).
# Why: on fresh seed 389 (session 24, configs/bench/mine_contenders_min1_fresh_seeds.yaml) no
# junction registration was verified, so the opposite node had no anchor: 959 verified candidates
# waited to the end and no opposite loop closed (recall 0, SLAM 48 % of odometry). In 50 seeds run
# with the file it is the only one, but a route without a verified junction (an out-and-back
# tunnel) is the same case, and the anchored prior has nothing to give there.
# The training reproduction: rows no_anchors* raise anchor_min_translation_fraction to 1.0 (a weakest
# translation direction holding all of the largest's information: never met), so no loop becomes an
# anchor on any training seed — every seed is seed 389's case.
# The wait, chosen before any run from the training runs of the file (configs/bench/mine_train_contenders.yaml,
# row shipped_min1): its 976 deferred opposite loops were decided 60 s (median) to 116 s (max) after
# their query, ~90-175 m of path at the route's ~1.5 m/s; 200 m leaves those decisions to the anchors.
# Rows: file (tbv_mine.yaml as shipped), fallback (+ the estimate fed back to loops_opposite, wait 200 m),
# no_anchors, no_anchors_fallback.
# Decision (written before the run): the fallback goes on to fresh seeds only if on these seeds
# (a) row fallback has no more false / dangerous loops than row file (either truth rule) and
# (b) row no_anchors_fallback closes opposite loops (recall > 0) with 0 false opposite loops and no
# more dangerous failures than no_anchors.
# Result (session 25): both parts held. Row fallback: 2 opposite loops more (seed 105, both true, decided
# ~130 s after their query), nothing else changed (SLAM ATE 0.705 m both; the other nine seeds' trajectories
# equal to the file's). no_anchors: opposite recall 0.009, SLAM ATE 1.254 m (47.6 % of odometry, as seed
# 389's 48 %); no_anchors_fallback: opposite recall 0.518 (2 245 true, 0 false under either rule), 0 / 0
# dangerous, 7 wrong edges of 3 228 (the file: 7 of 4 063), SLAM ATE 0.934 m (34.9 %; paired median
# -0.426 m against no_anchors, higher on 3 of 10 seeds).
# Rows fallback_end and no_anchors_fallback_end (added after that result): + anchor_fallback_at_end, the
# candidates still waiting when the input ends judged then. Why: on the integration test's half mine
# (seed 303) the fallback's loops came only for queries 200 m before the route's end; the last pass had
# none and SLAM ATE went 0.507 -> 0.805 m; with the flush 0.268 m (127 opposite loops, none false).
# Decision for it (written before these rows were run): as (a) and (b) above, rows fallback_end and
# no_anchors_fallback_end in place of fallback and no_anchors_fallback, here and on the half route
# (configs/bench/mine_train_anchor_fallback_half.yaml), and there no_anchors_fallback_end's paired
# median SLAM ATE no higher than no_anchors'.
# Result for them (session 25): that decision held (fallback_end: 6 096 true opposite loops, 0 false, 0 / 0
# dangerous; no_anchors_fallback_end: recall 0.781, 0 false, SLAM ATE 0.738 m; half route in its file), but
# with anchors fallback_end cost 0.044 m of paired median SLAM ATE (0.705 -> 0.740 m, worse on 8 of 10
# seeds): the flushed loops' edges are 0.39 m off along the axis (median; anchored ones 0.13 m,
# scripts/opposite_edge_errors.py --edges). So at_end was not taken to fresh seeds; it stays an option.
#   rslam bench configs/bench/mine_train_anchor_fallback.yaml -j 2 --no-cache
# Counts: /usr/bin/python3 scripts/loop_counts.py OUT
# Data: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent (the defaults).
rslam_suite: 1
name: mine_train_anchor_fallback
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
  - { name: mine, set: [nodes.data.params.world=mine] }
