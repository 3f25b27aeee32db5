#!/usr/bin/env bash
# The plugin author's path, end to end: install rslam to a temporary prefix, build the
# out-of-tree example plugin against it with find_package(rslam), and run a pipeline with the
# installed CLI that loads the freshly built plugin.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d /tmp/rslam-external-XXXXXX)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/rslam/rslamConfig.cmake"
test -x "$work/prefix/bin/rslam"

cmake -S "$source_dir/sdk/examples/range_filter" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/build" -j 2 > "$work/build.log"
test -f "$work/build/rslam_range_filter.so"

export RSLAM_PLUGIN_PATH="$work/build:$build_dir/tests/plugins"
"$work/prefix/bin/rslam" plugins describe features.range_filter | grep -q "max_range_m (double, default 80 m"

cat > "$work/pipeline.yaml" <<'YAML'
rslam: 1
pipeline: external_example
nodes:
  - { name: data, plugin: test.circle_source, params: { scans: 10 } }
  - { name: filter, plugin: features.range_filter, inputs: [data.radar], params: { max_range_m: 5.0 } }
YAML
"$work/prefix/bin/rslam" run "$work/pipeline.yaml" --quiet --out "$work/run"
# The test source puts 36 points at 10 m per scan: a 5 m bound drops all 360.
grep -q '"points_dropped": 360' "$work/run/metrics.json"
grep -q '"status": "ok"' "$work/run/metrics.json"
echo "external plugin built against the installed SDK and ran: ok"
