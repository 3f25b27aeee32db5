#!/usr/bin/env bash
# Issue #20 item 4: the paper's Fig. 3 (left) per radar profile and detection model. For each
# world × radar_profile × radar_detection_model cell, three alignment classifiers (CorAl measures
# only, CFEAR measures only, both) are trained on seed 101 and evaluated on held-out seed 202,
# exactly as scripts/alignment-roc.sh does for the default simulator.
#
# Usage (from a folder holding configs/, e.g. the repository or a scratch copy of it):
#   [RSLAM=build/bin/rslam] [OUT=runs/profile_roc] [WORLDS="forest mine"] \
#   [PROFILES="hugin_a3 ti_iwr6843"] [MODELS="independent radar_like"] [CELLS="world:profile:model ..."] \
#   scripts/profile-roc.sh
# CELLS, when given, replaces the WORLDS × PROFILES × MODELS product (to run a cut set in order).
# Writes, per cell C = <world>_<profile>_<model>:
#   OUT/models/C/alignment_<set>.yaml   the trained models (never into the repository's models/)
#   OUT/C/roc_<set>.json                held-out ROC points and AUROC
#   OUT/C-train/, OUT/C-eval/           the data runs (log.txt has the AUROC lines)
#   OUT/C-samples.csv                   every held-out sample (measures, label, valid)
# and, at the end, OUT/summary.md (the AUROC table) and OUT/alignment_roc_profiles.png/.pdf.
# A cell whose OUT/C/roc_*.json already exist is skipped (rerun: delete OUT/C).
# Over seeds (issue #17): EVAL_SEEDS="201 ... 210" evaluates each cell's models (trained on seed 101
# as above, or already in OUT/models/C) on each of those seeds into OUT/C/seed-S/roc_<set>.json,
# run folders OUT/C-eval-S/; a seed already there is skipped. Summary per cell:
# scripts/roc_over_seeds.py OUT/C (the table, the figure and STAGES=pr are the single-seed layout's only).
#
# STAGES="roc pr" (default "roc") adds the loop-verification precision-recall of the sparse profile
# (docs/results.md, "Loop verification"): in PR_WORLD (forest) with radar_profile PR_PROFILE
# (ti_iwr6843) and radar_detection_model PR_MODEL (radar_like), the loop verifier is trained on
# seeds PR_TRAIN_SEEDS (101-110) with the CFEAR-only alignment model of the roc stage's cell
# (seed 101), and configs/radar4d/tbv.yaml runs on held-out seeds PR_EVAL_SEEDS (201-205) twice:
# with these profile-trained models, and with the shipped (dense, forest) models. Writes
# OUT/pr/models/loop_verifier.yaml, OUT/pr/train-loops/, OUT/pr/{profile,shipped}_models/seed-S/,
# OUT/pr/verification_pr.md (scripts/verification_pr.py per run, both truth rules) and
# OUT/pr/verification_pr.png/.pdf. Nothing is tuned on the evaluation seeds.
# Sim caches: RSLAM_CACHE_DIR (e.g. /tmp/roc_cache) is honoured by rslam itself.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
RSLAM=${RSLAM:-build/bin/rslam}
OUT=${OUT:-runs/profile_roc}
CONFIG=${CONFIG:-configs/radar4d/odometry.yaml}
SETS=(--feature-set "coral=H_j,H_s,H_o" --feature-set "cfear=C_f,C_o,C_a" --feature-set "combined=H_j,H_s,H_o,C_f,C_o,C_a")
if [[ -z "${CELLS:-}" ]]; then
  CELLS=""
  for world in ${WORLDS:-forest mine}; do
    for profile in ${PROFILES:-hugin_a3 ti_iwr6843}; do
      for model in ${MODELS:-independent radar_like}; do CELLS+=" $world:$profile:$model"; done
    done
  done
fi
STAGES=${STAGES:-roc}
EVAL_SEEDS=${EVAL_SEEDS:-202}
mkdir -p "$OUT"
[[ " $STAGES " == *" roc "* ]] || CELLS=""
# The models of cell $c (trained on seed 101), and their evaluation on one seed: SEED OUT RUN [more flags].
train_cell() {
  "$RSLAM" train alignment "$CONFIG" --quiet "${SETS[@]}" "${PARAMS[@]}" --set nodes.data.params.seed=101 \
    --out "$OUT/models/$c" --run-dir "$OUT/$c-train"
}
evaluate_cell() {
  local seed=$1 out=$2 run=$3
  shift 3
  "$RSLAM" train alignment "$CONFIG" --quiet "${SETS[@]}" "${PARAMS[@]}" --set nodes.data.params.seed="$seed" \
    --evaluate "$OUT/models/$c" --out "$out" --run-dir "$run" "$@"
  grep -h "AUROC" "$run/log.txt" || true
}
for cell in $CELLS; do
  IFS=: read -r world profile model <<<"$cell"
  c="${world}_${profile}_${model}"
  PARAMS=(--set "nodes.data.params.world=$world" --set "nodes.data.params.radar_profile=$profile"
          --set "nodes.data.params.radar_detection_model=$model")
  if [[ "$EVAL_SEEDS" != 202 ]]; then
    if [[ ! -f "$OUT/models/$c/alignment_combined.yaml" ]]; then
      rm -rf "${OUT:?}/$c-train" "${OUT:?}/models/$c"
      train_cell
    fi
    for seed in $EVAL_SEEDS; do
      if compgen -G "$OUT/$c/seed-$seed/roc_*.json" >/dev/null; then continue; fi
      rm -rf "${OUT:?}/$c/seed-$seed" "${OUT:?}/$c-eval-$seed"
      t0=$(date +%s)
      evaluate_cell "$seed" "$OUT/$c/seed-$seed" "$OUT/$c-eval-$seed"
      echo "$c seed-$seed $(($(date +%s) - t0))" >>"$OUT/timings.txt"
    done
    continue
  fi
  if compgen -G "$OUT/$c/roc_*.json" >/dev/null; then
    echo "profile-roc.sh: $c done already (delete $OUT/$c to rerun)"
    continue
  fi
  t0=$(date +%s)
  rm -rf "${OUT:?}/$c-train" "${OUT:?}/$c-eval" "${OUT:?}/models/$c" "${OUT:?}/$c" "${OUT:?}/$c-samples.csv"   # a half-done cell
  train_cell
  evaluate_cell 202 "$OUT/$c" "$OUT/$c-eval" --samples "$OUT/$c-samples.csv"
  t1=$(date +%s)
  echo "profile-roc.sh: $c: $((t1 - t0)) s"
  echo "$c $((t1 - t0))" >>"$OUT/timings.txt"
done
[[ "$EVAL_SEEDS" == 202 ]] || exit 0  # over seeds: roc_over_seeds.py OUT/<cell> per cell
# The table and the figure (python3-matplotlib; a failure to draw does not fail the script).
/usr/bin/python3 "$HERE/plot_profile_roc.py" --root "$OUT" --out "$OUT/alignment_roc_profiles" --summary "$OUT/summary.md" ||
  echo "profile-roc.sh: figure not drawn (python3-matplotlib missing?)" >&2

[[ " $STAGES " == *" pr "* ]] || exit 0
PR_WORLD=${PR_WORLD:-forest}
PR_PROFILE=${PR_PROFILE:-ti_iwr6843}
PR_MODEL=${PR_MODEL:-radar_like}
PR_TRAIN_SEEDS=${PR_TRAIN_SEEDS:-101,102,103,104,105,106,107,108,109,110}
PR_EVAL_SEEDS=${PR_EVAL_SEEDS:-201 202 203 204 205}
TBV=${TBV:-configs/radar4d/tbv.yaml}
PR="$OUT/pr"
ALIGN="$(cd "$OUT" && pwd)/models/${PR_WORLD}_${PR_PROFILE}_${PR_MODEL}/alignment_cfear.yaml"
[[ -f "$ALIGN" ]] || { echo "profile-roc.sh: $ALIGN missing: run the roc stage's cell ${PR_WORLD}:${PR_PROFILE}:${PR_MODEL} first" >&2; exit 1; }
mkdir -p "$PR/models"
VERIFIER="$(cd "$PR/models" && pwd)/loop_verifier.yaml"
SIM=(--set "nodes.data.params.world=$PR_WORLD" --set "nodes.data.params.radar_profile=$PR_PROFILE"
     --set "nodes.data.params.radar_detection_model=$PR_MODEL")
if [[ ! -f "$VERIFIER" ]]; then
  rm -rf "${PR:?}/train-loops"
  t0=$(date +%s)
  "$RSLAM" train loops "$TBV" --quiet "${SIM[@]}" --seeds "$PR_TRAIN_SEEDS" \
    --set nodes.loops.params.alignment_classifier.params.model="$ALIGN" \
    --out "$VERIFIER" --run-dir "$PR/train-loops"
  echo "pr-train-loops $(($(date +%s) - t0))" >>"$OUT/timings.txt"
fi
RUNS=()
for seed in $PR_EVAL_SEEDS; do
  for which in profile shipped; do
    run="$PR/${which}_models/seed-$seed"
    RUNS+=("$run")
    [[ -f "$run/metrics.json" ]] && continue
    rm -rf "$run"
    MODELS_SET=()
    [[ $which == profile ]] && MODELS_SET=(--set nodes.loops.params.alignment_classifier.params.model="$ALIGN"
                                          --set nodes.loops.params.verifier.params.model="$VERIFIER")
    t0=$(date +%s)
    "$RSLAM" run "$TBV" --quiet "${SIM[@]}" --set "nodes.data.params.seed=$seed" "${MODELS_SET[@]}" --out "$run"
    echo "pr-${which}-$seed $(($(date +%s) - t0))" >>"$OUT/timings.txt"
  done
done
{ echo "distance rule (< 6 m):"; /usr/bin/python3 "$HERE/verification_pr.py" "${RUNS[@]}"
  echo; echo "overlap rule (>= 30 %):"; /usr/bin/python3 "$HERE/verification_pr.py" --overlap "${RUNS[@]}"; } |
  tee "$PR/verification_pr.md"
/usr/bin/python3 "$HERE/verification_pr.py" "${RUNS[@]}" --plot "$PR/verification_pr" >/dev/null ||
  echo "profile-roc.sh: PR figure not drawn" >&2
