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
#   build/bin/rslam run configs/radar4d/tbv_mine_reach.yaml --out runs/mine_reach
# Sensor: simulated 4D radar, radar_profile hugin_a3, radar_detection_model independent; models trained on it.
include: tbv_mine.yaml
pipeline: radar4d_tbv_mine_reach
nodes:
  - name: odom
    params: { calibrate_scale: false }
  - name: loops_opposite
    params: { anchor_max_path_m: 800.0, anchor_deferred: true }
