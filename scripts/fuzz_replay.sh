#!/bin/bash
# Replays every checked-in fuzz corpus (fuzz/corpus/*/) through its libFuzzer program (seconds),
# after building them with clang-14 in build-fuzz/ (every library, minutes on a cold cache). The
# tests replay the same corpora without libFuzzer (tests/fuzz/tests.cmake); this script also checks
# that the fuzz build compiles. Without clang++-14 it says so and exits 0.
#   scripts/fuzz_replay.sh [BUILD_DIR]      (default build-fuzz/, configured as scripts/fuzz.sh does)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export RISKPLAN_FUZZ_BUILD=${1:-${RISKPLAN_FUZZ_BUILD:-$root/build-fuzz}}
if ! command -v clang++-14 >/dev/null; then
  echo "fuzz_replay.sh: clang++-14 not installed; corpora not replayed"
  exit 0
fi
status=0
for dir in "$root"/fuzz/corpus/*/; do
  target=$(basename "$dir")
  # -runs=0 with corpus folders: run every input once and stop (no new inputs are tried).
  mkdir -p "$RISKPLAN_FUZZ_BUILD"
  if "$root/scripts/fuzz.sh" "$target" 60 -runs=0 >"$RISKPLAN_FUZZ_BUILD/replay-$target.log" 2>&1; then
    echo "fuzz replay $target: $(ls "$dir" | wc -l) inputs ok"
  else
    echo "fuzz replay $target: FAILED (see $RISKPLAN_FUZZ_BUILD/replay-$target.log)"
    status=1
  fi
done
exit $status
