# configs/radar4d/tbv_mine.yaml with the opposite-direction loops' anchored prior trusted over
# 800 m of path instead of 250 m, and the odometry's Doppler scale not calibrated online — the
# recall-first variant of session 13 (docs/results.md, "Session 13"). Why the two go together: the
# anchored prior chains the odometry out along one pass and back along the other, so a constant
# scale error cancels between them, while a scale estimate that wanders between the passes
# (0.5-2.6 % in this mine, where few registrations observe a tunnel's axis) does not.
# Training seeds 101-110 (configs/bench/mine_train_scale.yaml): opposite recall 0.265 -> 0.494 with
# no false opposite loop, SLAM ATE 1.536 -> 1.091 m; 800 m is the largest reach whose accepted
# opposite edges stayed within 3.2 m of the truth along the axis (1 500 m: 5.9 m, recall 0.550).
# The first version used 1 500 m; on held-out seeds 201-210 it accepted 23 opposite loops whose
# facing pairs share < 30 % of their views, all at ~900 m of anchor path. This reach was then
# evaluated on seeds never used before, 211-220 (configs/bench/mine_fresh_seeds.yaml): opposite
# recall 0.491, 0 / 0 dangerous (1 500 m: 32 / 34; tbv_mine.yaml: 1 / 4), SLAM / odometry ATE
# 0.370 ± 0.075.
# Session 14: seeds 221-230, never used before (configs/bench/mine_confirm_seeds.yaml), judged it
# against tbv_mine.yaml under a rule written before the run (no false opposite loop, no more
# dangerous failures, more opposite recall): it accepted 3 false opposite loops (the default 6),
# dangerous 1 / 4 (the default 1 / 90), recall 0.447 (0.283) — better on each count, but not free of
# false loops, so by that rule it stays a variant. anchor_deferred (a candidate that waited for an
# anchor is judged again when one comes) was chosen on training seeds 101-110 (recall 0.494 ->
# 0.722, no false opposite loop) and adopted under a rule written before seeds 231-240 were run
# (configs/bench/mine_deferred_fresh_seeds.yaml): recall 0.477 -> 0.678, the same false and
# dangerous loops. Those seeds also showed this file's failure: on seed 237, whose odometry drifted
# 2.9 % (the others ~0.9 %), 261 opposite loops are false under both truth rules — facing pairs
# chosen by an anchored prior ~3 m or more off along the axis at 500-650 m of anchor path, 800 m
# assumes ~1 % drift (docs/results.md, "Session 14").
# Session 15: those failures were the odometry's. At junction turns the Doppler RANSAC's wide inlier
# band holds a second consensus that slides the vehicle sideways, and the motion prior locks onto it
# for 10-20 s (+60 % speed on seed 237), which the anchored prior then carries into every loop
# beyond. The odometry now counts only velocities a wheeled vehicle can have
# (nonholonomic_max_off_axis_mps 0.5, chosen on training seeds 101-110) — adopted under a rule
# written before seeds 251-260 were run (configs/bench/mine_nhc_fresh_seeds.yaml): seed 259 locked
# in without it (odometry 3.75 %, 245 false opposite loops, SLAM ATE 16.9 m) and not with it
# (0.97 %, 2, 0.85 m); over the ten seeds opposite loops 4 579 / 248 -> 4 999 / 3 (true / false),
# recall 0.587 -> 0.626, dangerous 244 / 250 -> 1 / 4, SLAM ATE 2.62 +- 5.03 -> 0.95 +- 0.11 m
# (docs/results.md, "Session 15").
# Session 20, training seeds 101-110 (configs/bench/mine_train_reach_calibration.yaml): calibration
# back on, with session 19's gate about the prior, lowers SLAM ATE 1.023 -> 0.807 m but accepts 14
# false opposite loops (1 without), 12 on seed 110 whose candidates lie where the estimate was still
# moving (1.000-1.016 in the route's first 200 m, truth 1.005): calibration stays off here. Frozen
# after 200 m (calibration_freeze_after_m) it accepts 2 false opposite loops and 2 / 4 dangerous
# (SLAM ATE 0.950 m): nearer, still more false loops than this file.
# Session 21 (configs/bench/mine_train_rescaled_prior.yaml): with the anchored prior re-integrated
# with the newest scale estimate (loop.tbv anchor_prior_rescaled) the calibrated file's false opposite
# loops fall 14 -> 5, its map stays (0.807 m; 0.705 m with the pose graph's rescale_odometry too):
# still more than this file's 1, so calibration stays off. tbv_mine.yaml's rescale_odometry, which
# this file inherits, does nothing without calibration (every keyframe's velocity_scale is 1).
# Session 22: the overlap rule matched thinned clouds (docs/results.md "Session 22"); under the
# whole-cloud rule the calibrated file with the rescaled prior has no false opposite loop on the
# training seeds, and tbv_mine.yaml took its 800 m reach and rescaled prior under rule G
# (configs/bench/mine_whole_cloud_fresh_seeds.yaml). This file is now tbv_mine.yaml with the
# Doppler scale not calibrated (on seeds 321-330: SLAM ATE 1.005 m against 0.750 m, opposite recall
# 0.714 against 0.700, both without false loops): the variant for odometry without a settled scale.
# Session 26: it inherits tbv_mine.yaml's loop weight (loop_information: scaled_odometry_observed); on
# the training seeds (configs/bench/mine_train_reach_loop_weight.yaml) SLAM ATE 1.023 -> 0.830 m against
# the measured information, the same loops, none false (the figures above are with the measured one).
#   build/bin/rslam run configs/radar4d/tbv_mine_reach.yaml --out runs/mine_reach
# Sensor: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent; models trained on it.
include: tbv_mine.yaml
pipeline: radar4d_tbv_mine_reach
nodes:
  - name: odom
    # nonholonomic_max_off_axis_mps: 0.5 (session 15) comes from tbv_mine.yaml.
    params: { calibrate_scale: false }
  - name: loops_opposite
    params: { anchor_max_path_m: 800.0, anchor_deferred: true }
