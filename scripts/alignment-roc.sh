#!/usr/bin/env bash
# The paper's Fig. 3 (left): ROC/AUROC of three alignment classifiers — CorAl measures only,
# CFEAR measures only, both — trained on seed 101 and evaluated on held-out seed 202, per world.
# Writes models/radar4d/<world>/roc/alignment_<set>.yaml (models) and runs/roc/<world>/roc_<set>.json.
set -euo pipefail
BUILD=${1:-build}
RSLAM="$BUILD/bin/rslam"
SETS=(--feature-set coral=H_j,H_s,H_o --feature-set cfear=C_f,C_o,C_a --feature-set combined=H_j,H_s,H_o,C_f,C_o,C_a)
for world in ${WORLDS:-forest mine}; do
  "$RSLAM" train alignment configs/radar4d/odometry.yaml --quiet "${SETS[@]}" \
    --set nodes.data.params.world=$world --set nodes.data.params.seed=101 \
    --out models/radar4d/$world/roc --run-dir runs/roc/$world-train
  "$RSLAM" train alignment configs/radar4d/odometry.yaml --quiet "${SETS[@]}" \
    --set nodes.data.params.world=$world --set nodes.data.params.seed=202 \
    --evaluate models/radar4d/$world/roc --out runs/roc/$world --run-dir runs/roc/$world-eval
  grep -h "AUROC" runs/roc/$world-eval/log.txt
done
# The figure (one panel per world): runs/roc/alignment_roc.png and .pdf. Needs python3-matplotlib;
# without it the ROC data above still stand, so a failure here does not fail the script.
/usr/bin/python3 scripts/plot_roc.py --root runs/roc --out runs/roc/alignment_roc ${WORLDS:-forest mine} ||
  echo "alignment-roc.sh: ROC figure not drawn (see above; python3-matplotlib missing?)" >&2
