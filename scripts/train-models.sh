#!/usr/bin/env bash
# Trains the classifiers the shipped 4D-radar pipelines use, one set per environment, on seed 101
# only (results are reported on other seeds). Usage, from the repository root (paths below are
# relative to it, as the models' recorded commands are): scripts/train-models.sh [build-dir]
set -euo pipefail
BUILD=${1:-build}
RSLAM="$BUILD/bin/rslam"
for world in forest mine; do
  out=models/radar4d/$world
  mkdir -p "$out"
  # Alignment classifier, CFEAR measures only (the paper's choice after its Fig. 3 comparison).
  "$RSLAM" train alignment configs/radar4d/odometry.yaml --quiet --quality quality.cfear \
    --set nodes.data.params.world=$world --set nodes.data.params.seed=101 \
    --out "$out/alignment_cfear.yaml" --run-dir "runs/train/$world-alignment"
  # Loop verifier over [d_odom, d_sc, d_align], from every candidate of a run without verifier.
  "$RSLAM" train loops configs/radar4d/tbv.yaml --quiet \
    --set nodes.data.params.world=$world --set nodes.data.params.seed=101 \
    --set nodes.loops.params.alignment_classifier.params.model="$out/alignment_cfear.yaml" \
    --out "$out/loop_verifier.yaml" --run-dir "runs/train/$world-loops"
done
# The mine's two direction-specialised verifiers of configs/radar4d/tbv_mine.yaml. Each run prints
# the probability above which no false candidate of the training data scored; tbv_mine.yaml's
# thresholds are the larger of that (rounded up) and the paper's 0.9.
mine=models/radar4d/mine
"$RSLAM" train loops configs/radar4d/tbv.yaml --quiet \
  --set nodes.data.params.world=mine --set nodes.data.params.seed=101 \
  --set nodes.loops.params.alignment_classifier.params.model="$mine/alignment_cfear.yaml" \
  --set nodes.loops.params.direction=same --set nodes.loops.params.along_axis_from_odometry=true \
  --set nodes.loops.params.reanchor_distance_m=10 \
  --out "$mine/same_loop_verifier.yaml" --run-dir runs/train/mine-same-loops
# ... and with the conditioning features (configs/bench/mine_ablation.yaml, row conditioning_features).
"$RSLAM" train loops configs/radar4d/tbv.yaml --quiet \
  --set nodes.data.params.world=mine --set nodes.data.params.seed=101 \
  --set nodes.loops.params.alignment_classifier.params.model="$mine/alignment_cfear.yaml" \
  --set nodes.loops.params.direction=same --set nodes.loops.params.along_axis_from_odometry=true \
  --set nodes.loops.params.reanchor_distance_m=10 \
  --features d_odom --features d_sc --features d_align --features reg_log_min_fraction --features reg_constrained_dof \
  --out "$mine/same_loop_verifier_conditioning.yaml" --run-dir runs/train/mine-same-loops-conditioning
# The opposite-direction verifier pools the ten training seeds 101-110 (one collection run each,
# ~10 min): with one seed its no-false threshold rested on a handful of false candidates. Its
# labels are taken across the tunnel's axis where the registration reported one unobservable
# (--label across_axis, session 12): along it the loop takes a prior, and the verifier is asked
# whether the registration is right, not where along the tunnel the keyframes are.
"$RSLAM" train loops configs/radar4d/tbv_mine.yaml --node loops_opposite --quiet --label across_axis \
  --set nodes.loops_opposite.params.opposite_edge=candidate --set nodes.loops.params.verifier=none \
  --seeds 101,102,103,104,105,106,107,108,109,110 \
  --out "$mine/opposite_loop_verifier.yaml" --run-dir runs/train/mine-opposite-loops
# ... and by the TBV rule (within 6 m), as before session 12 (the ablation row distance_labels).
"$RSLAM" train loops configs/radar4d/tbv_mine.yaml --node loops_opposite --quiet \
  --set nodes.loops_opposite.params.opposite_edge=candidate --set nodes.loops.params.verifier=none \
  --seeds 101,102,103,104,105,106,107,108,109,110 \
  --out "$mine/opposite_loop_verifier_distance.yaml" --run-dir runs/train/mine-opposite-loops-distance
# The TI IWR6843 profile in the indoor world, hand-carried (configs/radar4d/ti_indoor_tbv.yaml, the
# real TI bag's loop pipeline on its simulated twin; issue #20 item 4). The alignment classifier
# pairs every consecutive keyframe (min_pair_distance_m 0, set on the command's train_alignment
# node): the walker's sway makes keyframes every ~0.22 m, and at the default 0.5 m seed 101 gives
# 13 samples. The verifier pools training seeds 101-110; ti_indoor_tbv.yaml's threshold is the
# larger of 0.9 and the printed no-false probability rounded up to two decimals.
"$RSLAM" train alignment configs/radar4d/ti_indoor_sim.yaml --quiet --quality quality.cfear \
  --set nodes.data.params.seed=101 --set nodes.train_alignment.params.min_pair_distance_m=0 \
  --out models/radar4d/ti_indoor/alignment_cfear.yaml --run-dir runs/train/ti_indoor-alignment
"$RSLAM" train loops configs/radar4d/ti_indoor_tbv.yaml --quiet \
  --seeds 101,102,103,104,105,106,107,108,109,110 \
  --out models/radar4d/ti_indoor/loop_verifier.yaml --run-dir runs/train/ti_indoor-loops
