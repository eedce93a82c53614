#!/usr/bin/env bash
# Runs every experiment of `riskplan experiment list` (but selftest) into OUT/<name> and writes
# OUT/RESULTS.md, the concatenation of their summaries (what docs/RESULTS.md is made from).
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

{
  echo "# Results of every experiment"
  echo
  echo "Made by \`scripts/experiments_all.sh $out $*\` on $(date -u +%Y-%m-%dT%H:%M:%SZ)."
  echo "Each section is \`$out/<name>/summary.md\`; its first lines give the exact command."
  for name in $names; do
    echo
    if [[ -f "$out/$name/summary.md" ]]; then
      # One level down: the summary's "# name" becomes "## name", its "## x" becomes "### x".
      sed -e 's/^#/##/' -e "s#](\([^)]*\.png\))#]($name/\1)#g" "$out/$name/summary.md"
    else
      echo "## $name"
      echo
      echo "Failed: see \`$out/$name.log\`."
    fi
  done
} >"$out/RESULTS.md.tmp" && mv "$out/RESULTS.md.tmp" "$out/RESULTS.md"
echo "wrote $out/RESULTS.md" >&2
((${#failed[@]} == 0)) || { echo "failed: ${failed[*]}" >&2; exit 1; }
