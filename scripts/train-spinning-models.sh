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
  # The mine's odometry (configs/spinning/tbv_mine.yaml) keeps the motion prior along tunnel axes
  # below a 5 % share of the constraint (threshold chosen on seed 101: 0.05 gave 15.5 % drift,
  # 0.1 17.2 %, 0.2 22.6 %) and fits surface points over 0.75 m instead of 3 m, so that the walls'
  # roughness stays in the normals (chosen on seeds 101 and 102; docs/results.md, issue #12).
  if [ "$world" = mine ]; then
    common+=(--set nodes.odom.params.degeneracy_threshold=0.05 --set nodes.odom.params.surface_radius_m=0.75)
  fi
  "$RSLAM" train alignment configs/spinning/odometry.yaml --quiet --quality quality.cfear "${common[@]}" \
    --out "$out/alignment_cfear.yaml" --run-dir runs/train/spinning-$world-alignment
  "$RSLAM" train loops configs/spinning/tbv.yaml --quiet "${common[@]}" \
    --set nodes.loops.params.alignment_classifier.params.model="$out/alignment_cfear.yaml" \
    --out "$out/loop_verifier.yaml" --run-dir runs/train/spinning-$world-loops
done
