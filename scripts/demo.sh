#!/usr/bin/env bash
# make demo: run the default pipeline on the embedded default data (the simulator) and print
# the summary and the run folder.
set -euo pipefail
BUILD=${1:-build}
out="runs/demo-$(date +%Y%m%d-%H%M%S)"
"$BUILD/bin/rslam" run configs/demo.yaml --out "$out"
echo
echo "Open $out/metrics.json for every number, $out/loops.csv for every loop candidate."
