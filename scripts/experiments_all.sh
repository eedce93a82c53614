#!/usr/bin/env bash
# Runs every experiment of `riskplan experiment list` (but selftest) into OUT/<name> and writes
# OUT/RESULTS.md, their summaries joined by scripts/results_page.sh (as docs/RESULTS.md is).
#   scripts/experiments_all.sh OUT [--seed S] [--quick] [other options for every experiment]
# Runs per experiment: its default, or RISKPLAN_RUNS_<name> (dashes as underscores), e.g.
#   RISKPLAN_RUNS_strategies=10 RISKPLAN_RUNS_unknown_terrain=40 scripts/experiments_all.sh out
# RISKPLAN_EXPERIMENTS="a b" runs only those. An experiment that fails is reported and skipped.
set -uo pipefail

if (($# < 1)); then
  echo "usage: $0 OUT [options for every experiment...]" >&2
  exit 2
fi
out="$1"
shift
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$root/build/bin/riskplan"
[[ -x "$cli" ]] || { echo "$cli not built: run scripts/run.sh --version first" >&2; exit 1; }
mkdir -p "$out"

names="${RISKPLAN_EXPERIMENTS:-$("$cli" experiment list | awk '$1 != "selftest" {print $1}')}"
failed=()
for name in $names; do
  var="RISKPLAN_RUNS_${name//-/_}"
  runs=()
  [[ -n "${!var:-}" ]] && runs=(--runs "${!var}")
  echo "=== $name ${runs[*]} $*" >&2
  start=$(date +%s)
  if "$cli" experiment "$name" --out "$out/$name" --overwrite "${runs[@]}" "$@" \
      >"$out/$name.log" 2>&1; then
    echo "    done in $(($(date +%s) - start)) s" >&2
  else
    echo "    FAILED after $(($(date +%s) - start)) s: see $out/$name.log" >&2
    failed+=("$name")
  fi
done

dirs=()
for name in $names; do
  [[ -f "$out/$name/summary.md" ]] && dirs+=("$out/$name")
done
printf '# Results of every experiment\n\nMade by `scripts/experiments_all.sh %s` on %s.\n' \
  "$out $*" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" >"$out/intro.md"
((${#failed[@]} == 0)) || printf '\nFailed (see OUT/<name>.log): %s\n' "${failed[*]}" >>"$out/intro.md"
((${#dirs[@]} == 0)) || "$root/scripts/results_page.sh" "$out/RESULTS.md" "$out/intro.md" "${dirs[@]}"
((${#failed[@]} == 0)) || { echo "failed: ${failed[*]}" >&2; exit 1; }
