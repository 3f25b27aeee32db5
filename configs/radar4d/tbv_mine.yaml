# The paper's 4D radar SLAM in the simulated mine, in one command, with the mine's own models
# (trained on seed 101, the opposite-direction verifier on seeds 101-110, by scripts/train-models.sh;
# this file runs held-out seed 202; docs/results.md has all ten held-out seeds 201-210):
#   build/bin/rslam run configs/radar4d/tbv_mine.yaml --out runs/mine
# Two loop nodes feed one pose graph:
# - loops: the paper's single-keyframe loop closure for same-direction revisits, with a
#   registration that keeps its initial guess along a tunnel's unobservable axis; along that axis
#   the loop takes the position the pose graph currently estimates (fed back from the graph,
#   which optimises while running; the odometry's until the first optimisation) and goes to the
#   keyframe nearest the query (re-anchoring), and its edge claims no information there; each loop
#   must agree with the revisit's loops of the last 20 m, chained with the odometry, unless the loops
#   it was rejected by are outnumbered later by those it agrees with (session 24);
# - loops_opposite: opposite-direction revisits. A forward-looking radar passing a spot in the
#   other direction sees a disjoint scene, but the stretch behind one pass is the stretch ahead of
#   the other: descriptors and registration use the keyframes of the last 30 m (360° ScanContext),
#   the guess's rotation is the odometry's (a straight tunnel's descriptor cannot tell its two
#   ends apart), and the edge goes to the candidate-submap keyframe that faces the query (the
#   pair whose own views overlap, also with the query moved 4 m either way along the axis),
#   nearest 11 m and at most 14 m away. Along the axis the loop's position is the odometry
#   chained through the nearest earlier opposite loop that observed every translation (an
#   anchor, at a junction or bend) within 800 m of path (session 22; 250 m before), re-integrated
#   with the newest Doppler scale estimate, or it waits for one (anchor_deferred, session 20) — for
#   200 m of path, then it takes the pose graph's estimate (anchor_fallback_after_m, session 25); its verifier is trained on labels taken across the axis (session 12,
#   docs/results.md "Anchored").
# Session 8 chose the feedback (same-direction node only) and the 4 m margin on training seeds
# 101-110 (docs/results.md, "Along the axis from the pose graph"); session 9 the moved edges (both
# nodes) and the same-direction registration's 0.05 threshold ("Moved edges").
# - reanchor_on_estimate (same-direction node): an accepted loop that rests on a prior along the
#   axis is placed again under each new estimate of the graph; where it lands on another keyframe
#   its edge moves (loop_revisions.csv keeps where it was, metrics.json loops.moved_edges the
#   figures as first accepted).
# Sensor: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent; models trained on it.
include: tbv.yaml
pipeline: radar4d_tbv_mine
nodes:
  - name: data
    params: { world: mine, seed: 202 }
  - name: odom
    # A wheeled vehicle does not slide sideways: at junction turns a Doppler RANSAC consensus that
    # says it does can hold most of a tunnel scan, and the motion prior then keeps it for seconds
    # (the odometry 60 % fast for 18 s; every loop resting on it false). 0.5 m/s chosen on training
    # seeds 101-110 (session 15); adopted under rules written before seeds 251-260 were run
    # (configs/bench/mine_nhc_default_fresh_seeds.yaml, for this file: false loops 57 -> 18, dangerous
    # 53 / 57 -> 17 / 18, opposite recall 0.191 -> 0.302, SLAM ATE 3.47 +- 5.38 -> 1.37 +- 0.96 m;
    # docs/results.md "Session 15"). Older suites pin it off so their rows reproduce.
    # The Doppler scale's pairs are gated about the prior's scale 1, not the current estimate: in
    # the mine most 10 m pair registrations are poor, and on seed 290 a first pair 4.7 % short moved
    # the estimate-following gate off the right pairs for good (1.080 for a true 1.005). Adopted
    # under a rule written before seeds 291-300 were run (configs/bench/calibration_estimator_fresh_seeds.yaml):
    # worst scale error after 200 m 0.726 +- 0.311 -> 0.588 +- 0.245 %, paired median SLAM ATE
    # -0.24 m, false loops 1 / 2 -> 0 / 1 (distance / overlap rule); docs/results.md "Session 19".
    # The forest keeps the gate about the estimate (its rule failed by 0.003 points). Older suites pin
    # calibration_pair_gate=estimate so their rows reproduce.
    params: { nonholonomic_max_off_axis_mps: 0.5, calibration_pair_gate: prior }
  - name: loops
    feedback: [graph.estimate]
    params:
      direction: same
      along_axis_from_odometry: true
      along_axis_prior: estimate
      reanchor_distance_m: 10.0
      # A newly accepted loop's edge follows its relative pose along the path to the keyframe nearest
      # the query, up to 3 reach-lengths from the one retrieval gave (session 24; before, within one:
      # a candidate retrieved 16 m along the tunnel and registered right kept an edge 6.5 m long, on
      # training seed 109 a dangerous failure by the 6 m line). Training seeds 101-110: 7 of 6 851
      # loops moved, each nearer its query in truth, dangerous 2 / 1 -> 1 / 1; adopted under rule K
      # written before seeds 361-370 were run (configs/bench/mine_reanchor_contenders_fresh_seeds.yaml:
      # 16 loops nearer, every count and the paired SLAM ATE unchanged) and then measured on 201-210
      # (configs/bench/mine_reanchor_contenders_default_seeds.yaml: 7 nearer, the same). Older suites pin 1.
      reanchor_steps: 3
      # Accepted loops resting on the prior along the axis move with each new estimate (session 9).
      reanchor_on_estimate: true
      # The spinning mine's threshold (session 6): at 0.02 the 11 false same-direction loops of seeds
      # 101-110 had slid 3-9 m along the tunnel while the criterion called the translation observable.
      registration: { params: { degeneracy_threshold: 0.05 } }
      alignment_classifier: { params: { model: ../../models/radar4d/mine/alignment_cfear.yaml } }
      verifier: { params: { model: ../../models/radar4d/mine/same_loop_verifier.yaml } }
      # The paper's y_th; no false candidate of the training seed scored above 0.332 (rslam train
      # loops prints it): the threshold is the larger of the two.
      threshold: 0.9
      # At junctions a registration can snap to the crossing tunnel, 90 deg off the odometry's yaw
      # (598 of the 607 false same-direction candidates of seeds 101-110 disagree by > 20 deg); the
      # odometry's yaw drifts ~0.4 deg/100 m here, so a loop may disagree by 10 deg + 0.5 deg/100 m.
      max_yaw_disagreement_deg: 10.0
      yaw_drift_deg_per_100m: 0.5
      # Each accepted loop is checked against the revisit's recent loops (consistency_window_m): one
      # that most of the loops of the last 20 m of queries contradict is rejected, and kept as a
      # contender; a later loop that agrees with the contenders and passes only by their support
      # accepts them (consistency_contenders). Session 23's check alone was adopted under rules H and
      # J (fresh seeds 341-360) and came out again on held-out seed 204, where a revisit's loops, all
      # placed ~6 m off along the tunnel by one prior, outvoted the right loops after them (SLAM ATE
      # 0.64 -> 2.31 m, 40 dangerous). With contenders (session 24) the right ones win once they
      # outnumber the wrong ones in the window. Training seeds 101-110: seed 103's wrong loop
      # rejected, nothing else; adopted under rule K' written before seeds 371-380 were run
      # (configs/bench/mine_contenders_strict_fresh_seeds.yaml: nothing rejected there) and then the
      # same conditions on 201-210 (configs/bench/mine_contenders_strict_default_seeds.yaml: seed 204
      # 0.641 m as without the check, seed 201 5 true loops rejected; 201-210 were seen, and 204
      # suggested the option: a check, not a clean evaluation). Older suites pin it off.
      consistency_window_m: 20.0
      consistency_contenders: true
      # One recent loop is enough to judge by (session 23's rule J, for the check alone): with
      # contenders one wrong loop's veto is not final — the next loop that agrees with the rejected
      # one accepts it. Seed 346's dangerous loop came second in its revisit, one loop to compare
      # with. Adopted under rule L (configs/bench/mine_contenders_min1_fresh_seeds.yaml: fresh seeds
      # 381-390 and training the same runs as with 2; 201-210 the same). Older suites pin 2.
      consistency_min_loops: 1
  - name: loops_opposite
    plugin: loop.tbv
    inputs: [odom.keyframe]
    # The graph's estimate, for the candidates no anchor ever reaches (anchor_fallback_after_m, below).
    feedback: [graph.estimate]
    # Along the axis: the anchored prior (session 12; before: the odometry, and each accepted edge
    # moved with the graph's estimate, session 9 — both were metres off where the passes were far
    # apart along the path, and the facing pairs they chose missed each other's view).
    params:
      direction: opposite
      submap_distance_m: 30.0
      submap_voxel_m: 1.0
      candidates: 3
      initial_rotation: odometry
      along_axis_from_odometry: true
      reanchor_distance_m: 10.0
      opposite_edge: facing
      # Along the axis the position is a prior's, a metre or more off: choose the keyframe whose
      # overlap survives 4 m either way (session 8: 8 m: 22 / 28 dangerous, 4 m: 14 / 20).
      facing_axis_margin_m: 4.0
      # Facing pairs share a view at 6-15 m (scripts/facing_profile.py over the training runs): the
      # largest estimated overlap lies near 15 m, where a few metres of error leave the window.
      facing_target_separation_m: 11.0
      facing_max_separation_m: 14.0
      # From a few metres apart two facing radars look past each other: at junction turns the search
      # found no keyframe in the window and fell back to pairs 3-5 m apart, placed right but sharing
      # 17-26 % of their views (false by the overlap rule). Training seeds 101-110: judged facing
      # pairs under 5 m share >= 30 % in at most 26 % of cases, from 5 m on about half or more.
      # Adopted under rules written before seeds 281-290 were run (configs/bench/mine_facing_fresh_seeds.yaml,
      # session 18): false opposite loops 3 -> 0 (tbv_mine_reach.yaml 2 -> 1), recall and SLAM ATE
      # unchanged. Older suites pin it off.
      facing_min_separation_m: 5.0
      along_axis_prior: anchored
      # Training seeds 101-110 (session 12): anchors whose weakest translation direction held < 0.2 of
      # the translation information were up to 5.8 m off along the axis (>= 0.2: at most 0.8 m); a
      # registered yaw > 2.5 deg (+ 0.5 deg/100 m of the anchor's path) from the anchored prior's
      # caught every edge more than 5 deg wrong (25 of 6 041, at 139 right ones' cost).
      # Beyond ~260 m of path the anchored prior was 2-4 m off along the axis on seeds 108 and 110
      # (session 12): 250 m until session 22. With both pieces of the prior re-integrated with the
      # newest scale estimate (anchor_prior_rescaled, below) the reach of tbv_mine_reach.yaml, 800 m,
      # held on the training seeds 101-110 too (configs/bench/mine_train_whole_cloud_truth.yaml:
      # SLAM ATE 0.861 -> 0.705 m, opposite recall 0.415 -> 0.712, 0 false opposite loops under the
      # whole-cloud overlap rule, dangerous 2 / 1 -> 2 / 1). Adopted with it under rule G, written
      # before seeds 321-330 were run (configs/bench/mine_whole_cloud_fresh_seeds.yaml): SLAM ATE
      # 0.966 -> 0.750 m (paired median -0.161 m, p 0.02), 40.0 -> 31.5 % of odometry, opposite
      # recall 0.387 -> 0.700, no false loop and no dangerous failure in either row, wrong edges
      # 13 of 2 675 -> 13 of 4 009. Older suites pin 250 m and the prior unrescaled.
      anchor_max_path_m: 800.0
      # The anchored prior's two odometry pieces re-integrated with the newest Doppler scale estimate
      # (Keyframe::velocity_scale, session 21): the passes are minutes apart and the online estimate
      # moves in the route's first few hundred metres; a scale that changed between them does not
      # cancel in the prior the way a constant one does. Adopted with the 800 m reach (above).
      anchor_prior_rescaled: true
      # A candidate judged without an anchor within that reach is judged again when one comes
      # (session 14's option of tbv_mine_reach.yaml). Training seeds 101-110: opposite recall
      # 0.246 -> 0.416, no false opposite loop, dangerous unchanged. Adopted under rules written
      # before seeds 301-310 were run (configs/bench/mine_deferred_default_fresh_seeds.yaml, session
      # 20): recall 0.215 -> 0.366, false opposite 2 -> 2, dangerous 2 / 2 -> 2 / 2, paired median SLAM
      # ATE -0.016 m. Older suites pin it off.
      anchor_deferred: true
      # A candidate still waiting 200 m of path after its query is judged with the graph's estimate along
      # the axis (session 25): on a route where no junction registration is verified there is no anchor,
      # and fresh seed 389 closed no opposite loop (959 verified candidates waited to the end). 200 m: the
      # training runs' anchors decided their deferred candidates within 175 m. Training seeds 101-110: 2 true
      # loops more, nothing else; with anchors withheld opposite recall 0.009 -> 0.518, 0 false, SLAM ATE
      # 1.25 -> 0.93 m. Adopted under rule M written before seeds 391-400 were run
      # (configs/bench/mine_anchor_fallback_fresh_seeds.yaml: 2 true loops more, SLAM the same; anchors
      # withheld: recall 0.005 -> 0.500, 0 false, SLAM ATE 1.40 -> 0.80 m, lower on 10 of 10 seeds), then
      # checked on 201-210 (configs/bench/mine_anchor_fallback_default_seeds.yaml: never reached, the same
      # runs). Older suites pin it off. On a short route without anchors the wait leaves the last 200 m
      # without loops and made SLAM worse (training seeds, half route: 0.83 -> 0.98 m); there set
      # anchor_fallback_at_end: true (what still waits when the input ends, judged then: 0.49 m). It stays
      # off here: with anchors it cost 0.044 m of paired median SLAM ATE on the training seeds' full route
      # (docs/results.md "Session 25").
      anchor_fallback_after_m: 200.0
      anchor_min_translation_fraction: 0.2
      anchor_max_yaw_disagreement_deg: 2.5
      # At junction turns (103-136 deg) facing pairs placed right to 0.5 m shared only 22-29 % of
      # their views (the short training routes, route_length_scale 0.3): facing keyframes within
      # 30 deg of antiparallel only (a verified loop at such a turn still anchors the prior).
      opposite_min_yaw_deg: 150.0
      # The same-direction node's 0.05 (session 10, training seeds 101-110 with the calibrated
      # odometry): at 0.02, 5 accepted facing edges were > 2 m wrong in a direction they claimed to
      # constrain (edge_error), 1 at 0.05; dangerous 4 / 5 -> 2 / 3, opposite loops 770 -> 735.
      registration: { plugin: registration.cfear, params: { dof: 3, cost: p2d, degeneracy_threshold: 0.05 } }
      quality: [quality.cfear]
      alignment_classifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/radar4d/mine/alignment_cfear.yaml, features: [C_f, C_o, C_a] }
      verifier:
        plugin: classifier.logistic_regression
        params: { model: ../../models/radar4d/mine/opposite_loop_verifier.yaml, features: [d_odom, d_sc, d_align] }
      # Trained on the pooled candidates of seeds 101-110 (scripts/train-models.sh, --label
      # across_axis); no false candidate of them scored above 0.846: the paper's 0.9.
      threshold: 0.9
      # The same odometry yaw gate as the same-direction node.
      max_yaw_disagreement_deg: 10.0
      yaw_drift_deg_per_100m: 0.5
  - name: graph
    inputs: [odom.keyframe, loops.loop, loops_opposite.loop]
    # Loop weight (session 26): TBV's odometry information x 2e-6 on the directions each loop's
    # registration observed, none along its unobservable ones (loop_information:
    # scaled_odometry_observed). The measured information x 1e-2 (sessions 11-25; its scale chosen on
    # seed 101 then) is believed only under the tight Cauchy loss (loss 1.0 or none: SLAM ATE 0.705 ->
    # 2.30 / 2.42 m on the training seeds, configs/bench/mine_train_loop_loss.yaml); TBV's isotropic
    # weight believes a degenerate loop's position along the axis, where its edge rests on a prior.
    # Training seeds 101-110: SLAM ATE 0.705 -> 0.475 m, lower on 10 of 10, the same loops
    # (configs/bench/mine_train_loop_weight_observed.yaml); adopted under rule O, written before fresh
    # seeds 401-410 were run (configs/bench/mine_loop_weight_fresh_seeds.yaml: 0.680 -> 0.437 m), and
    # held on 201-210 (configs/bench/mine_loop_weight_default_seeds.yaml: 0.752 -> 0.481 m).
    # mode incremental: optimised every 5 s of data (~7 m) after a loop, the estimate fed back to
    # the same-direction loop node.
    # rescale_odometry (session 21): the odometry edges re-integrated with the newest Doppler scale
    # estimate at every optimisation (the first few hundred metres were integrated while it moved).
    # Training seeds 101-110: SLAM ATE 0.899 -> 0.861 m, the same loops; adopted under a rule written
    # before seeds 311-320 were run (configs/bench/mine_graph_rescale_fresh_seeds.yaml): there
    # 1.167 -> 1.076 m, paired median -0.058 m, no false or dangerous loop either way.
    params:
      loop_information: scaled_odometry_observed
      loop_information_scale: 2.0e-6
      mode: incremental
      incremental_period_s: 5.0
      rescale_odometry: true
