#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build folder for a bounded time (make fuzz).
#   scripts/run-fuzz.sh <build-fuzz> [seconds per target, default 60] [target...]
# Each target starts from its seeds (<build>/fuzz/seeds/<target>, written by the fuzz_seeds
# target; fuzz_config also reads the repository's YAML files in place) and keeps what it learns in
# <build>/fuzz/corpus/<target>, so a rerun continues where the last one stopped. A crash, leak,
# timeout or sanitizer report leaves its input in <build>/fuzz/artifacts/ and makes the script
# exit 1 after the remaining targets have run; reproduce with `<build>/fuzz/<target> <artifact>`.
set -uo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:?usage: run-fuzz.sh <build-fuzz> [seconds] [target...]}
SECONDS_PER_TARGET=${2:-60}
shift $(( $# >= 2 ? 2 : 1 ))
TARGETS=("$@")
if [ ${#TARGETS[@]} -eq 0 ]; then
  TARGETS=(fuzz_config fuzz_trajectory fuzz_cloud_codec fuzz_bag_reader fuzz_polar_png fuzz_oxford_text)
fi

# Leaks are bugs too, except third-party libraries' process-lifetime singletons (scripts/lsan.supp).
mkdir -p "$BUILD/fuzz/artifacts"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

failed=()
for t in "${TARGETS[@]}"; do
  exe="$BUILD/fuzz/$t"
  if [ ! -x "$exe" ]; then
    echo "run-fuzz: $exe not built" >&2
    failed+=("$t(not built)")
    continue
  fi
  corpus="$BUILD/fuzz/corpus/$t"
  mkdir -p "$corpus"
  extra=()
  [ -d "$BUILD/fuzz/seeds/$t" ] && extra+=("$BUILD/fuzz/seeds/$t")
  if [ "$t" = fuzz_config ]; then extra+=(configs tests/framework/configs); fi
  # rosbag_storage (Debian's, not ours) sizes its buffer from a record's uint32 header length
  # before checking it against the file, so a damaged bag makes it ask for up to 4 GiB; that is
  # reported in docs/testing.md, and the limit here lets the fuzzer get past it to rslam's code.
  # The RSS limit still catches memory actually used.
  malloc_mb=1024
  if [ "$t" = fuzz_bag_reader ]; then malloc_mb=4200; fi
  echo "=== $t: ${SECONDS_PER_TARGET}s"
  # -timeout: an input that takes over 10 s is a hang (a decoder loop that does not end);
  # -rss_limit_mb / -malloc_limit_mb: a length field that makes the decoder allocate gigabytes.
  if "$exe" -max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb="$malloc_mb" \
       -print_final_stats=1 -artifact_prefix="$BUILD/fuzz/artifacts/$t-" "$corpus" "${extra[@]}" \
       > "$BUILD/fuzz/$t.log" 2>&1; then
    grep -E "^stat::number_of_executed_units|^#[0-9]+ *DONE" "$BUILD/fuzz/$t.log" | tail -2
  else
    echo "run-fuzz: $t FAILED (log $BUILD/fuzz/$t.log):" >&2
    grep -E "ERROR|SUMMARY|Test unit written|runtime error" "$BUILD/fuzz/$t.log" | head -8 >&2
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "run-fuzz: failures: ${failed[*]}" >&2
  exit 1
fi
echo "run-fuzz: ${#TARGETS[@]} targets, ${SECONDS_PER_TARGET}s each, no crash"
