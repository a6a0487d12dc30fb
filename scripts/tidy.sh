#!/usr/bin/env bash
# Runs clang-tidy with the checks of .clang-tidy over every source file of Repose (libraries,
# tools, tests, bench) and fails on any finding. It needs only a configured build folder for the
# compile commands (build-tidy/, or $REPOSE_TIDY_BUILD_DIR); nothing is compiled.
# Usage: scripts/tidy.sh [file regex ...]   (all of the tree when none is given)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${REPOSE_TIDY_BUILD_DIR:-$root/build-tidy}
"$root/scripts/install-deps.sh" --tidy --sanitize  # --sanitize: clang++, whose flags clang-tidy reads
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release >/dev/null
[ $# -gt 0 ] || set -- "^$root/(libdem|libdoe|libimage|tools|tests|bench)/"
# .clang-tidy makes every finding an error, so that clang-tidy, and run-clang-tidy, fail on it.
log=$build/tidy.log
status=0
# (run-clang-tidy 14 always asks for colours: they are taken out of the log.)
run-clang-tidy -p "$build" -j "$(nproc)" -quiet "$@" 2>&1 | sed 's/\x1b\[[0-9;]*m//g' >"$log" || status=$?
# A header's finding comes once for each file that includes it: list each once.
grep -E '^/.*: (warning|error): ' "$log" | sort -u || true
if [ "$status" -ne 0 ]; then
  echo "tidy: clang-tidy failed: $(grep -E '^/.*: (warning|error): ' "$log" | sort -u | wc -l) findings, with their lines in $log" >&2
  exit 1
fi
echo "tidy: clean"
