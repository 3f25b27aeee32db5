#!/usr/bin/env bash
# The layering of docs/architecture.md, checked in the code: a plugin depends on the SDK and
# rslam_io only. No file under plugins/ includes a runtime header (rslam/framework/..., rslam/eval/...,
# whatever folders framework/ has under include/rslam/), and no plugin CMakeLists links a runtime
# library (rslam_framework, rslam_eval).
set -euo pipefail
source_dir=$1
cd "$source_dir"

framework_dirs=$(find framework -type d -path '*/include/rslam/*' -prune -printf '%f\n' | sort -u | paste -sd '|')
test -n "$framework_dirs"
status=0
if grep -rnE "#[[:space:]]*include[[:space:]]*[<\"]rslam/($framework_dirs)/" plugins; then
  echo "plugins/ includes runtime headers (rslam/{$framework_dirs}/...): use the SDK or rslam_io (sdk/io)" >&2
  status=1
fi
if grep -rnE --include=CMakeLists.txt --include='*.cmake' '\b(rslam_framework|rslam_eval|rslam::eval)\b' plugins |
  grep -vE '^[^:]+:[0-9]+:[[:space:]]*#'; then
  echo "a plugin links a runtime library: link rslam_sdk / rslam_io only" >&2
  status=1
fi
if grep -rnE --exclude="$(basename "$0")" 'HAVE_EVAL' plugins tests; then
  echo "a plugin's abilities depend on how the runtime was built (HAVE_EVAL)" >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "plugins depend on the SDK and rslam_io only (runtime folders: $framework_dirs): ok"
exit "$status"
