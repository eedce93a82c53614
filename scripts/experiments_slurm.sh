#!/usr/bin/env bash
# A Slurm job array that runs one experiment in shards and merges them (experiments/README.md).
#   sbatch --array=0-31 scripts/experiments_slurm.sh strategies results/strategies --runs 400 --seed 1
# Each array task runs shard $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT into
# OUT/shard-<i>; the last one to finish merges every shard into OUT/merged. Extra arguments are
# passed to `riskplan experiment NAME` unchanged; they must be the same for every task.
# Build once on the cluster first (scripts/run.sh --version) so that every task uses one binary.
#SBATCH --job-name=riskplan-experiment
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

if (($# < 2)); then
  echo "usage: sbatch --array=0-(N-1) $0 NAME OUT [riskplan experiment options...]" >&2
  exit 2
fi
name="$1"
out="$2"
shift 2
root="${RISKPLAN_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cli="$root/build/bin/riskplan"
index="${SLURM_ARRAY_TASK_ID:?run this through sbatch --array}"
count="${SLURM_ARRAY_TASK_COUNT:?run this through sbatch --array}"

mkdir -p "$out"
"$cli" experiment "$name" --shard "$index/$count" --out "$out/shard-$index" --no-progress "$@"
touch "$out/shard-$index.done"

# The last shard to finish merges (flock makes "last" well defined on a shared file system).
exec 9>"$out/.merge.lock"
flock 9
done_count=$(find "$out" -maxdepth 1 -name 'shard-*.done' | wc -l)
if ((done_count == count)) && [[ ! -e "$out/merged/summary.md" ]]; then
  shards=()
  for ((i = 0; i < count; i++)); do shards+=("$out/shard-$i"); done
  "$cli" experiment merge "${shards[@]}" --out "$out/merged"
fi
