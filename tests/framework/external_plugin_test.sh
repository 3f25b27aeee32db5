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
# Its unit test, built with the installed SDK's test kit (<rslam/testing.hpp>).
test -x "$work/build/test_range_filter"
ctest --test-dir "$work/build" --output-on-failure > "$work/unit.log" || { cat "$work/unit.log"; exit 1; }

export RSLAM_PLUGIN_PATH="$work/build:$build_dir/tests/plugins"
"$work/prefix/bin/rslam" plugins describe features.range_filter | grep -q "max_range_m (double, default 80 m"

# Installed, the plugin lands in the author's prefix (not rslam's, nor /usr) ...
cmake --install "$work/build" --prefix "$work/author" > "$work/author-install.log"
test -f "$work/author/lib/rslam/plugins/rslam_range_filter.so"
test ! -e "$work/prefix/lib/rslam/plugins/rslam_range_filter.so"
test ! -e /usr/lib/rslam/plugins/rslam_range_filter.so
# ... and the documented search path finds it there.
RSLAM_PLUGIN_PATH="$work/author/lib/rslam/plugins" "$work/prefix/bin/rslam" plugins list |
  grep "features.range_filter" | grep -q "$work/author/lib/rslam/plugins"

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

# rslam::io comes with the package (the library beneath plugins and the runtime): a program of the
# author's own finds it with find_package(rslam) and reads and writes trajectories, ROC and JSON.
mkdir -p "$work/io-src"
cat > "$work/io-src/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.20)
project(rslam_io_user LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(rslam 0.1 REQUIRED)
add_executable(io_user io_user.cpp)
target_link_libraries(io_user PRIVATE rslam::io)
CMAKE
cat > "$work/io-src/io_user.cpp" <<'CPP'
#include <rslam/io/json.hpp>
#include <rslam/io/roc.hpp>
#include <rslam/io/trajectory_io.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  rslam::StampedPose pose;
  pose.stamp_ns = 1'500'000'000;
  rslam::io::writeTum(argv[1], {pose});
  const auto back = rslam::io::readTrajectory(argv[1]);
  const auto roc = rslam::io::computeRoc({0.9, 0.1}, {true, false});
  rslam::io::JsonWriter json;
  json.beginObject().field("poses", back.size()).field("stamp", rslam::io::formatStampSeconds(back.at(0).stamp_ns));
  json.field("auroc", roc.auroc).endObject();
  std::cout << json.str() << '\n';
  return 0;
}
CPP
cmake -S "$work/io-src" -B "$work/io-build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/io-configure.log"
cmake --build "$work/io-build" > "$work/io-build.log"
io_out=$("$work/io-build/io_user" "$work/io.tum")
test "$io_out" = '{"poses":1,"stamp":"1.500000000","auroc":1}' || { echo "io_user printed: $io_out"; exit 1; }
echo "rslam::io found through find_package(rslam) and used out of tree: ok"

# A descriptor plugin built on its own against the installed SDK (plugins/descriptors/polar_fourier
# uses the SDK only), installed into its own prefix, configured into loop.tbv: it runs the small
# world and changes the loop candidates. The installed rslam has a descriptor.polar_fourier of its
# own, so the author's library shadows it: validate and run warn, and the run records which ran.
cmake -S "$source_dir/plugins/descriptors/polar_fourier" -B "$work/pf-build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/pf-configure.log"
cmake --build "$work/pf-build" -j 2 > "$work/pf-build.log"
cmake --install "$work/pf-build" --prefix "$work/pf-author" > "$work/pf-install.log"
pf_lib="$work/pf-author/lib/rslam/plugins/descriptor_polar_fourier.so"
test -f "$pf_lib"
export RSLAM_PLUGIN_PATH="$work/pf-author/lib/rslam/plugins"
small=(--set nodes.data.params.world=small --set nodes.data.params.seed=303 --quiet)
"$work/prefix/bin/rslam" validate "$source_dir/configs/radar4d/tbv.yaml" \
  --set nodes.loops.params.descriptor=descriptor.polar_fourier 2> "$work/validate.err"
grep -q "warning: plugin 'descriptor.polar_fourier' 1.0.0 is loaded from '$pf_lib'" "$work/validate.err"
"$work/prefix/bin/rslam" run "$source_dir/configs/radar4d/tbv.yaml" "${small[@]}" --out "$work/run-sc" 2> /dev/null
"$work/prefix/bin/rslam" run "$source_dir/configs/radar4d/tbv.yaml" "${small[@]}" \
  --set nodes.loops.params.descriptor=descriptor.polar_fourier --out "$work/run-pf" 2> "$work/run-pf.err"
grep -q "warning: plugin 'descriptor.polar_fourier'" "$work/run-pf.err"
grep -q "is loaded from '$pf_lib'" "$work/run-pf/log.txt"
grep -q '"status": "ok"' "$work/run-pf/metrics.json"
grep -q "\"library\": \"$pf_lib\"" "$work/run-pf/metrics.json"
grep -q "# plugin descriptor.polar_fourier 1.0.0 (SDK .*) from $pf_lib" "$work/run-pf/config.resolved.yaml"
test "$(wc -l < "$work/run-pf/loops.csv")" -gt 1
! cmp -s "$work/run-sc/loops.csv" "$work/run-pf/loops.csv"
echo "out-of-tree descriptor installed into its own prefix, shadowing warned, ran in loop.tbv: ok"
