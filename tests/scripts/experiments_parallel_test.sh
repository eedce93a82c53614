#!/usr/bin/env bash
# Runs scripts/experiments_parallel.sh on a --quick experiment in 3 shards with GNU parallel and
# checks that the merged tables equal an unsharded run's, timing columns aside.
#   experiments_parallel_test.sh RISKPLAN_BINARY WORK_DIR EXPERIMENT [options...]
set -euo pipefail
cli="$1"
work="$2"
name="$3"
shift 3
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
command -v parallel >/dev/null 2>&1 ||
  { echo "GNU parallel is not installed (Debian package 'parallel', scripts/packages.txt)" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
log="$work/parallel.log"
RISKPLAN_CLI="$cli" "$root/scripts/experiments_parallel.sh" 3 "$name" "$work/sharded" --quick "$@" \
  2>&1 | tee "$log"
# The script falls back to a loop without parallel; make sure the parallel branch ran.
if grep -q "GNU parallel not found" "$log"; then
  echo "the shards did not run through GNU parallel" >&2
  exit 1
fi
for i in 0 1 2; do
  grep -q "^# shard $i/3$" "$work/sharded/shard-$i"/*.csv ||
    { echo "$work/sharded/shard-$i: no CSV of shard $i/3" >&2; exit 1; }
  # Every shard must have done runs, or the merge would prove little.
  [[ -n "$(grep -hv '^#' "$work/sharded/shard-$i"/*.csv | grep -v '^run,' | head -1)" ]] ||
    { echo "$work/sharded/shard-$i: no rows (give the experiment at least 3 runs)" >&2; exit 1; }
done
[[ -s "$work/sharded/merged/summary.md" ]] || { echo "no merged summary.md" >&2; exit 1; }

"$cli" experiment "$name" --out "$work/unsharded" --quick --no-progress "$@"
/usr/bin/python3 "$here/compare_experiment_csv.py" "$work/unsharded" "$work/sharded/merged"
