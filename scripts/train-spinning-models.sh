#!/usr/bin/env bash
# Trains the spinning-radar pipeline's classifiers (configs/spinning/tbv.yaml) per environment on
# seed 101 only, at half route length (the spinning simulator runs ~6x real time).
# Usage: [WORLDS="forest mine"] scripts/train-spinning-models.sh [build-dir]
set -euo pipefail
BUILD=${1:-build}
RSLAM="$BUILD/bin/rslam"
for world in ${WORLDS:-forest mine}; do
  out=models/spinning/$world
  mkdir -p "$out"
  common=(--set nodes.data.params.world=$world --set nodes.data.params.seed=101 --set nodes.data.params.route_length_scale=0.5)
  "$RSLAM" train alignment configs/spinning/odometry.yaml --quiet --quality quality.cfear "${common[@]}" \
    --out "$out/alignment_cfear.yaml" --run-dir runs/train/spinning-$world-alignment
  "$RSLAM" train loops configs/spinning/tbv.yaml --quiet "${common[@]}" \
    --set nodes.loops.params.alignment_classifier.params.model="$PWD/$out/alignment_cfear.yaml" \
    --out "$out/loop_verifier.yaml" --run-dir runs/train/spinning-$world-loops
done
