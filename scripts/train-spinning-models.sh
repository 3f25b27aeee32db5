#!/usr/bin/env bash
# Trains the spinning-radar pipeline's classifiers (configs/spinning/tbv.yaml) on the simulated
# forest, seed 101, at half route length (the spinning simulator runs ~6x real time).
set -euo pipefail
BUILD=${1:-build}
RSLAM="$BUILD/bin/rslam"
out=models/spinning/forest
mkdir -p "$out"
common=(--set nodes.data.params.world=forest --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5)
"$RSLAM" train alignment configs/spinning/odometry.yaml --quiet --quality quality.cfear "${common[@]}" \
  --out "$out/alignment_cfear.yaml" --run-dir runs/train/spinning-forest-alignment
"$RSLAM" train loops configs/spinning/tbv.yaml --quiet "${common[@]}" \
  --set nodes.loops.params.alignment_classifier.params.model="$PWD/$out/alignment_cfear.yaml" \
  --out "$out/loop_verifier.yaml" --run-dir runs/train/spinning-forest-loops
