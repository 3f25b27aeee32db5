#!/usr/bin/env bash
# Checks every tracked C++ file against .clang-format with clang-format-14 (Debian 12's; another
# version formats differently, so the version is pinned). --fix rewrites the files instead.
# Usage: scripts/check-format.sh [--fix]
set -euo pipefail
cd "$(dirname "$0")/.."
CF=${CLANG_FORMAT:-clang-format-14}
if ! command -v "$CF" > /dev/null; then
  echo "check-format: $CF not found (apt-get install clang-format-14; scripts/install-deps.sh does)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [ "${1:-}" = "--fix" ]; then
  "$CF" -i --style=file "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
  exit 0
fi
report=$(mktemp)
trap 'rm -f "$report"' EXIT
if ! "$CF" --dry-run --Werror --style=file "${files[@]}" 2> "$report"; then
  grep -E "^[^ ].*: (error|warning):" "$report" | cut -d: -f1 | sort -u | sed 's/^/  not formatted: /' >&2
  echo "check-format: run scripts/check-format.sh --fix (clang-format-14, .clang-format)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted as .clang-format says"
