#!/usr/bin/env bash
# A Slurm job array that runs one experiment in shards and merges them (experiments/README.md).
#   sbatch --array=0-31 scripts/experiments_slurm.sh strategies results/strategies --runs 400 --seed 1
# Each array task runs shard $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT into OUT/shard-<i>
# and marks it OUT/shard-<i>.done, or OUT/shard-<i>.failed when riskplan fails. The last task to
# end merges every shard into OUT/merged. If a shard failed, that task refuses to merge, names the
# failed shards and exits 1. Extra arguments go to `riskplan experiment NAME` unchanged; they must
# be the same for every task.
#
# To merge in a job of its own instead, set RISKPLAN_SLURM_MERGE=job for the array and submit
#   sbatch --dependency=afterok:<array job id> scripts/experiments_slurm.sh --merge N NAME OUT
# It runs only when every task succeeded, and it makes the same checks.
#
# Build once on the cluster first (scripts/run.sh --version), so that every task uses one binary.
# RISKPLAN_ROOT names the checkout (default: this script's), RISKPLAN_CLI the binary.
#SBATCH --job-name=riskplan-experiment
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

usage() {
  echo "usage: sbatch --array=0-(N-1) $0 NAME OUT [riskplan experiment options...]" >&2
  echo "       sbatch --dependency=afterok:JOB $0 --merge N NAME OUT" >&2
  exit 2
}
merge_only=0
if [[ "${1:-}" == "--merge" ]]; then
  (($# == 4)) || usage
  merge_only=1
  count="$2"
  shift 2
fi
(($# >= 2)) || usage
name="$1"
out="$2"
shift 2
# Under sbatch the script runs from a copy in Slurm's spool folder, so the checkout is found
# through the submission folder unless RISKPLAN_ROOT says otherwise.
if [[ -n "${RISKPLAN_ROOT:-}" ]]; then
  root="$RISKPLAN_ROOT"
elif [[ -n "${SLURM_SUBMIT_DIR:-}" && -x "$SLURM_SUBMIT_DIR/build/bin/riskplan" ]]; then
  root="$SLURM_SUBMIT_DIR"
else
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fi
cli="${RISKPLAN_CLI:-$root/build/bin/riskplan}"
[[ -x "$cli" ]] || { echo "$cli not built: run scripts/run.sh --version first" >&2; exit 1; }

# Merges OUT/shard-0..N-1 when every one is done; otherwise names the failed or missing shards
# and returns 1.
merge() {
  local failed=() missing=() shards=() i
  for ((i = 0; i < count; i++)); do
    shards+=("$out/shard-$i")
    if [[ -e "$out/shard-$i.failed" ]]; then
      failed+=("$i")
    elif [[ ! -e "$out/shard-$i.done" ]]; then
      missing+=("$i")
    fi
  done
  if ((${#failed[@]} + ${#missing[@]} > 0)); then
    echo "riskplan experiment $name: not merging $out: of $count shards," \
      "${#failed[@]} failed (${failed[*]:-none}) and ${#missing[@]} did not finish" \
      "(${missing[*]:-none}); see their Slurm output, rerun them with" \
      "sbatch --array=<those indices> (same arguments), then merge with" \
      "riskplan experiment merge $out/shard-* --out $out/merged" >&2
    return 1
  fi
  "$cli" experiment merge "${shards[@]}" --out "$out/merged"
}

if ((merge_only)); then
  merge
  exit
fi

index="${SLURM_ARRAY_TASK_ID:?run this through sbatch --array}"
count="${SLURM_ARRAY_TASK_COUNT:?run this through sbatch --array}"
mkdir -p "$out"
rm -f "$out/shard-$index.done" "$out/shard-$index.failed"
status=0
"$cli" experiment "$name" --shard "$index/$count" --out "$out/shard-$index" --no-progress "$@" ||
  status=$?
if ((status == 0)); then
  touch "$out/shard-$index.done"
else
  echo "$status" >"$out/shard-$index.failed"
fi
[[ "${RISKPLAN_SLURM_MERGE:-last}" == "job" ]] && exit "$status"

# The last task to end merges, or refuses (flock makes "last" well defined on a shared file
# system).
exec 9>"$out/.merge.lock"
flock 9
ended=$(find "$out" -maxdepth 1 \( -name 'shard-*.done' -o -name 'shard-*.failed' \) | wc -l)
if ((ended == count)) && [[ ! -e "$out/merged/summary.md" ]]; then
  merge || status=1
fi
exit "$status"
