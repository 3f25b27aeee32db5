#!/usr/bin/env bash
# The paper's Fig. 3 (left): ROC/AUROC of three alignment classifiers — CorAl measures only,
# CFEAR measures only, both — trained on seed 101 and evaluated on held-out seed 202, per world.
# Writes models/radar4d/<world>/roc/alignment_<set>.yaml (models) and runs/roc/<world>/roc_<set>.json.
# Over seeds (issue #17): EVAL_SEEDS="201 202 ... 210" evaluates on each of them into
# runs/roc/<world>/seed-<S>/ (summary: scripts/roc_over_seeds.py runs/roc/<world>); TRAIN=0 keeps the
# models already in models/radar4d/<world>/roc (e.g. to run seeds in two processes at once).
set -euo pipefail
BUILD=${1:-build}
RSLAM="$BUILD/bin/rslam"
SETS=(--feature-set coral=H_j,H_s,H_o --feature-set cfear=C_f,C_o,C_a --feature-set combined=H_j,H_s,H_o,C_f,C_o,C_a)
EVAL_SEEDS=${EVAL_SEEDS:-202}
for world in ${WORLDS:-forest mine}; do
  if [ "${TRAIN:-1}" != 0 ]; then
    "$RSLAM" train alignment configs/radar4d/odometry.yaml --quiet "${SETS[@]}" \
      --set nodes.data.params.world=$world --set nodes.data.params.seed=101 \
      --out models/radar4d/$world/roc --run-dir runs/roc/$world-train
  fi
  for seed in $EVAL_SEEDS; do
    # The single default seed keeps the old layout, which plot_roc.py draws.
    if [ "$EVAL_SEEDS" = 202 ]; then out=runs/roc/$world run=runs/roc/$world-eval
    else out=runs/roc/$world/seed-$seed run=runs/roc/$world-eval-$seed; fi
    "$RSLAM" train alignment configs/radar4d/odometry.yaml --quiet "${SETS[@]}" \
      --set nodes.data.params.world=$world --set nodes.data.params.seed=$seed \
      --evaluate models/radar4d/$world/roc --out $out --run-dir $run
    grep -h "AUROC" $run/log.txt
  done
done
[ "$EVAL_SEEDS" = 202 ] || exit 0
# The figure (one panel per world): runs/roc/alignment_roc.png and .pdf. Needs python3-matplotlib;
# without it the ROC data above still stand, so a failure here does not fail the script.
/usr/bin/python3 scripts/plot_roc.py --root runs/roc --out runs/roc/alignment_roc ${WORLDS:-forest mine} ||
  echo "alignment-roc.sh: ROC figure not drawn (see above; python3-matplotlib missing?)" >&2
