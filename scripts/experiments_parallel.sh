#!/usr/bin/env bash
# Runs one experiment in N shards on this machine with GNU parallel, then merges them.
#   scripts/experiments_parallel.sh N NAME OUT [riskplan experiment options...]
#   e.g. scripts/experiments_parallel.sh 2 strategies results/strategies --runs 40 --seed 1
# Shard i goes to OUT/shard-<i>, the merged result to OUT/merged (experiments/README.md). Without
# GNU parallel (Debian package `parallel`) the shards run one after another. RISKPLAN_CLI names
# another riskplan binary (default: build/bin/riskplan of this checkout).
set -euo pipefail

if (($# < 3)); then
  echo "usage: $0 N NAME OUT [riskplan experiment options...]" >&2
  exit 2
fi
count="$1"
name="$2"
out="$3"
shift 3
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="${RISKPLAN_CLI:-$root/build/bin/riskplan}"
[[ -x "$cli" ]] || { echo "$cli not built: run scripts/run.sh --version first" >&2; exit 1; }
mkdir -p "$out"

if command -v parallel >/dev/null 2>&1; then
  seq 0 $((count - 1)) | parallel --halt now,fail=1 --line-buffer \
    "$cli" experiment "$name" --shard "{}/$count" --out "$out/shard-{}" --no-progress "$@"
else
  echo "GNU parallel not found: running the $count shards one after another" >&2
  for ((i = 0; i < count; i++)); do
    "$cli" experiment "$name" --shard "$i/$count" --out "$out/shard-$i" --no-progress "$@"
  done
fi
shards=()
for ((i = 0; i < count; i++)); do shards+=("$out/shard-$i"); done
"$cli" experiment merge "${shards[@]}" --out "$out/merged"
