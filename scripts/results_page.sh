#!/usr/bin/env bash
# Joins experiment summaries into one results page, copying the plots next to it.
#   scripts/results_page.sh PAGE.md INTRO.md DIR...
# PAGE.md gets INTRO.md, then each DIR/summary.md one heading level down, its plots copied to
# <page folder>/results/<dir name>/ and linked from there. Used for docs/RESULTS.md and by
# scripts/experiments_all.sh.
set -euo pipefail

if (($# < 3)); then
  echo "usage: $0 PAGE.md INTRO.md DIR..." >&2
  exit 2
fi
page="$1"
intro="$2"
shift 2
page_dir="$(dirname "$page")"
tmp="$page.tmp.$$"
trap 'rm -f "$tmp"' EXIT
cat "$intro" >"$tmp"
for dir in "$@"; do
  [[ -f "$dir/summary.md" ]] || { echo "$dir has no summary.md" >&2; exit 2; }
  name="$(basename "$dir")"
  mkdir -p "$page_dir/results/$name"
  for png in "$dir"/*.png; do
    [[ -e "$png" ]] && cp "$png" "$page_dir/results/$name/"
  done
  {
    echo
    sed -e 's/^#/##/' -e "s#](\([^)/]*\.png\))#](results/$name/\1)#g" "$dir/summary.md"
  } >>"$tmp"
done
mv "$tmp" "$page"
trap - EXIT
echo "wrote $page" >&2
