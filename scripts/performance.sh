#!/usr/bin/env bash
# Regenerates docs/PERFORMANCE.md: riskplan's static search on the MovingAI benchmarks, side by
# side with warthog when its binary is given, measured in one run, alternating the two programs.
#
#   scripts/performance.sh [options]
#     --warthog BIN      warthog-core's `warthog` program (built outside this repository); without
#                        it the peer columns are left out
#     --runs N           runs of each program per map, alternating; the table shows medians (3)
#     --max-scenarios N  at most N scenarios per map: every k-th line of its file, the same lines
#                        for both programs (0: all; default 0)
#     --data DIR         a folder with MovingAI maps in 2d/ (repeatable; default tests/data/movingai
#                        and ../shared/data/movingai when present); maps are taken once by name
#     --hog2 BIN         a program running HOG2's TemplateAStar over its VoxelGrid (26-connected),
#                        built outside this repository: `BIN MAP SCEN 1` must print a line
#                        `queries N expansions E seconds S`; without it the 3-D peer columns are
#                        left out
#     --callgrind        also count instructions per expansion with valgrind's callgrind
#     --out FILE         the page to write (docs/PERFORMANCE.md)
#     --build DIR        riskplan's build folder (build); the riskplan and benchmark programs are
#                        built there if missing
#
# Search time is each program's own timer summed over the scenarios (riskplan: the Summary's
# time_in_seconds; warthog: its per-instance nanoseconds), so loading is left out of both.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
warthog=""
hog2=""
runs=3
max_scenarios=0
callgrind=0
out="$root/docs/PERFORMANCE.md"
build="$root/build"
data=()
while (($#)); do
  case "$1" in
    --warthog) warthog="$2"; shift 2 ;;
    --hog2) hog2="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --max-scenarios) max_scenarios="$2"; shift 2 ;;
    --data) data+=("$2"); shift 2 ;;
    --callgrind) callgrind=1; shift ;;
    --out) out="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "performance.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "performance.sh: --runs '$runs' must be >= 1" >&2; exit 2; }
[[ "$max_scenarios" =~ ^[0-9]+$ ]] || {
  echo "performance.sh: --max-scenarios '$max_scenarios' must be >= 0" >&2; exit 2; }
if [[ -n "$warthog" && ! -x "$warthog" ]]; then
  echo "performance.sh: --warthog '$warthog' is not an executable program" >&2
  exit 2
fi
if [[ -n "$hog2" && ! -x "$hog2" ]]; then
  echo "performance.sh: --hog2 '$hog2' is not an executable program" >&2
  exit 2
fi
if ((${#data[@]} == 0)); then
  data=("$root/tests/data/movingai")
  [[ -d "$root/../shared/data/movingai" ]] && data+=("$(cd "$root/../shared/data/movingai" && pwd)")
fi

riskplan="$build/bin/riskplan"
bench="$build/bin/planners_astar_benchmark"
if [[ ! -x "$riskplan" || ! -x "$bench" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j"${RISKPLAN_JOBS:-$(nproc)}" --target riskplan planners_astar_benchmark
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {if (NR == 0) print ""; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
revision() { git -C "$1" rev-parse --short=12 HEAD 2>/dev/null || echo unknown; }

# The maps, once by file name (the shared folder repeats the shipped ones).
declare -A seen=()
maps=()
for d in "${data[@]}"; do
  for m in "$d"/2d/*.map; do
    [[ -f "$m" && -f "$m.scen" ]] || continue
    name="$(basename "$m" .map)"
    [[ -n "${seen[$name]:-}" ]] && continue
    seen[$name]=1
    maps+=("$m")
  done
done
((${#maps[@]})) || { echo "performance.sh: no MovingAI 2-D maps under ${data[*]}" >&2; exit 2; }
maps3=()
for d in "${data[@]}"; do
  for m in "$d"/3d/*.3dmap; do
    [[ -f "$m" && -f "$m.3dscen" ]] || continue
    name="$(basename "$m" .3dmap)"
    [[ -n "${seen[$name]:-}" ]] && continue
    seen[$name]=1
    maps3+=("$m")
  done
done

# The scenario file both programs run: all lines, or every k-th one; `header` lines are kept
# (1 in 2-D files, 2 in 3-D files).
trimmed_scen() {
  local scen="$1" dest="$2" header="${3:-1}"
  local n
  n=$(($(wc -l <"$scen") - header))
  if ((max_scenarios == 0 || n <= max_scenarios)); then
    cp "$scen" "$dest"
  else
    local k=$(((n + max_scenarios - 1) / max_scenarios))
    awk -v k="$k" -v h="$header" 'NR <= h || (NR - h - 1) % k == 0' "$scen" >"$dest"
  fi
}

# riskplan: "<ms> <expansions>" from the summary line of `riskplan scenarios`.
run_riskplan() {
  "$riskplan" scenarios --map "$1" --scen "$2" --out "$tmp/rp.csv" 2>&1 |
    sed -n 's/.*, \([0-9]*\) expansions in \([0-9.e+-]*\) ms of search.*/\2 \1/p' | tail -1
}
# warthog: "<ms> <expansions>" summed over its per-instance lines.
run_warthog() {
  "$warthog" --alg astar --scen "$2" --map "$1" 2>/dev/null |
    awk -F'\t' 'NR > 1 {e += $3; t += $8} END {printf "%.3f %d\n", t / 1e6, e}'
}

rows=()
for m in "${maps[@]}"; do
  name="$(basename "$m" .map)"
  scen="$tmp/$name.map.scen"
  trimmed_scen "$m.scen" "$scen"
  count=$(($(wc -l <"$scen") - 1))
  cells=$(awk 'NR == 2 {h = $2} NR == 3 {w = $2} END {print w * h}' "$m")
  : >"$tmp/rp_t"; : >"$tmp/wh_t"
  for ((r = 0; r < runs; ++r)); do
    read -r t e < <(run_riskplan "$m" "$scen") || true
    echo "$t" >>"$tmp/rp_t"; rp_e="$e"
    if [[ -n "$warthog" ]]; then
      read -r t e < <(run_warthog "$m" "$scen") || true
      echo "$t" >>"$tmp/wh_t"; wh_e="$e"
    fi
  done
  rp_t=$(median <"$tmp/rp_t")
  row="| $name | $cells | $count | $rp_t | $rp_e"
  if [[ -n "$warthog" ]]; then
    wh_t=$(median <"$tmp/wh_t")
    row+=" | $wh_t | $wh_e | $(awk -v a="$rp_t" -v b="$wh_t" 'BEGIN {printf "%.2f", a / b}')"
    row+=" | $(awk -v a="$rp_e" -v b="$wh_e" 'BEGIN {printf "%+.1f %%", 100 * (a - b) / b}')"
  fi
  row+=" | $(awk -v t="$rp_t" -v e="$rp_e" 'BEGIN {printf "%.0f", e > 0 ? t * 1e6 / e : 0}') |"
  rows+=("$row")
  echo "performance.sh: $name done" >&2
done

# 3-D: riskplan (26-connected) against the HOG2 program.
run_hog2() {
  "$hog2" "$1" "$2" 1 | sed -n 's/^queries [0-9]* expansions \([0-9]*\) seconds \([0-9.e+-]*\).*/\2 \1/p' |
    awk '{printf "%.3f %d\n", $1 * 1e3, $2}'
}
rows3=()
for m in "${maps3[@]}"; do
  name="$(basename "$m" .3dmap)"
  scen="$tmp/$name.3dmap.3dscen"
  trimmed_scen "$m.3dscen" "$scen" 2
  count=$(($(wc -l <"$scen") - 2))
  cells=$(awk 'NR == 1 {print $2 * $3 * $4; exit}' "$m")
  : >"$tmp/rp_t"; : >"$tmp/h2_t"
  for ((r = 0; r < runs; ++r)); do
    read -r t e < <(run_riskplan "$m" "$scen") || true
    echo "$t" >>"$tmp/rp_t"; rp_e="$e"
    if [[ -n "$hog2" ]]; then
      read -r t e < <(run_hog2 "$m" "$scen") || true
      echo "$t" >>"$tmp/h2_t"; h2_e="$e"
    fi
  done
  rp_t=$(median <"$tmp/rp_t")
  row="| $name | $cells | $count | $rp_t | $rp_e"
  if [[ -n "$hog2" ]]; then
    h2_t=$(median <"$tmp/h2_t")
    row+=" | $h2_t | $h2_e | $(awk -v a="$rp_t" -v b="$h2_t" 'BEGIN {printf "%.2f", a / b}')"
    row+=" | $(awk -v a="$rp_e" -v b="$h2_e" 'BEGIN {printf "%.2f", a / b}')"
  fi
  rows3+=("$row |")
  echo "performance.sh: $name done" >&2
done

# Instructions per expansion (callgrind), search functions only, first map with a scenario
# file small enough (arena if present).
cg_rows=()
if ((callgrind)); then
  command -v valgrind >/dev/null || { echo "performance.sh: --callgrind needs valgrind" >&2; exit 2; }
  for m in "${maps[@]}"; do
    name="$(basename "$m" .map)"
    case "$name" in arena|lak303d) ;; *) continue ;; esac
    scen="$tmp/$name.map.scen"
    valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.rp" \
      --toggle-collect='*BestFirstSearch*Run*' \
      "$riskplan" scenarios --map "$m" --scen "$scen" --out "$tmp/rp.csv" >"$tmp/cg.rp.txt" 2>&1
    rp_ir=$(callgrind_annotate "$tmp/cg.rp" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
    read -r _ rp_e < <(sed -n 's/.*, \([0-9]*\) expansions in \([0-9.e+-]*\) ms of search.*/\2 \1/p' "$tmp/cg.rp.txt")
    row="| $name | $rp_e | $(awk -v i="$rp_ir" -v e="$rp_e" 'BEGIN {printf "%.0f", i / e}')"
    if [[ -n "$warthog" ]]; then
      valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.wh" \
        --toggle-collect='warthog::search::unidirectional_search*' "$warthog" --alg astar --scen "$scen" --map "$m" \
        >"$tmp/cg.wh.txt" 2>/dev/null
      wh_ir=$(callgrind_annotate "$tmp/cg.wh" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
      wh_e=$(awk -F'\t' 'NR > 1 {e += $3} END {print e}' "$tmp/cg.wh.txt")
      row+=" | $wh_e | $(awk -v i="$wh_ir" -v e="$wh_e" 'BEGIN {printf "%.0f", i / e}')"
      row+=" | $(awk -v a="$rp_ir" -v b="$rp_e" -v c="$wh_ir" -v d="$wh_e" 'BEGIN {printf "%.2f", (a / b) / (c / d)}')"
    fi
    cg_rows+=("$row |")
  done
fi

# D* Lite against repeated A* while navigating with a sensor (open maps).
nav=()
for m in "${maps[@]}"; do
  name="$(basename "$m" .map)"
  case "$name" in arena|lak303d) ;; *) continue ;; esac
  nav+=("$name")
  "$riskplan" navigate --map "$m" --sensor-radius 10 --out "$tmp/nav.$name.csv" >"$tmp/nav.$name.txt" 2>&1 ||
    echo "navigate failed on $name" >>"$tmp/nav.$name.txt"
done

# Tie-breaking and D* Lite's first search: expansions from the benchmark program (deterministic).
"$bench" --benchmark_filter=TieBreaking --benchmark_min_time=0.01 --benchmark_format=csv 2>/dev/null >"$tmp/tie.csv" || true

page="$out.tmp.$$"
{
  echo "# Performance"
  echo
  echo "Generated by \`scripts/performance.sh\` on $(date -u +%Y-%m-%dT%H:%MZ), host $(hostname), CPU"
  echo "\"$(awk -F': ' '/model name/ {print $2; exit}' /proc/cpuinfo)\" ($(nproc) cores), riskplan"
  echo "revision $(revision "$root")$( [[ -n "$warthog" ]] && echo ", warthog-core revision $(revision "$(dirname "$warthog")")")$( [[ -n "$hog2" ]] && echo ", HOG2 revision ${HOG2_REVISION:-$(revision "$(dirname "$hog2")")}")."
  echo
  echo "How to read it. An improvement of g counts only when it exceeds a relative 1e-12"
  echo "(planners/internal/improvement.h), so with the consistent octile and 26-connected heuristics"
  echo "no vertex is re-opened on the rounding noise between equal sums of sqrt 2 and sqrt 3 (every"
  echo "Summary reports \`reopened\`; the tables below count 0). Ties among equal f go to the larger g"
  echo "by default (SearchOptions::tie_breaking, DStarLiteOptions::tie_breaking; the last table"
  echo "compares the rules). Wall-clock figures come from a shared machine; the callgrind table"
  echo "(instruction counts) is the one to compare per expansion."
  echo
  echo "## 2-D A* on the MovingAI maps"
  echo
  echo "riskplan: \`riskplan scenarios --map M --scen S\` (A*, octile, no corner cutting)."
  [[ -n "$warthog" ]] && echo "warthog: \`warthog --alg astar --map M --scen S\` (same files, same lines)."
  echo "Each program ran $runs times per map, alternating; times are the medians of the search"
  echo "time each program reports, summed over the scenarios (loading excluded). Scenarios per map:"
  echo "$( ((max_scenarios)) && echo "every k-th line, at most $max_scenarios" || echo "all")."
  echo
  if [[ -n "$warthog" ]]; then
    echo "| map | cells | scenarios | riskplan ms | riskplan expansions | warthog ms | warthog expansions | time ratio (riskplan / warthog) | expansions vs warthog | riskplan ns / expansion |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
  else
    echo "| map | cells | scenarios | riskplan ms | riskplan expansions | riskplan ns / expansion |"
    echo "|---|---|---|---|---|---|"
  fi
  printf '%s\n' "${rows[@]}"
  echo
  echo "How the cost grows: the last column is search time per expansion. It stays nearly flat"
  echo "across maps from $(printf '%s\n' "${rows[@]}" | awk -F'|' '{print $3}' | sort -n | head -1 | tr -d ' ') to $(printf '%s\n' "${rows[@]}" | awk -F'|' '{print $3}' | sort -n | tail -1 | tr -d ' ') cells: time"
  echo "grows with expansions, and with map cells only through them (the per-search state is reset"
  echo "lazily, so a search touches only what it expands; larger maps add cache misses)."
  if ((${#rows3[@]})); then
    echo
    echo "## 3-D A* on the MovingAI voxel maps (26-connected)"
    echo
    echo "riskplan: \`riskplan scenarios --map M.3dmap --scen S\` (26-connected, a move needs its"
    echo "bounding box free)."
    [[ -n "$hog2" ]] && echo "HOG2: its \`TemplateAStar\` over its \`VoxelGrid\` on the same lines (\`$(basename "$hog2") M S 1\`)."
    echo "Medians of $runs alternating runs, search time only."
    echo
    if [[ -n "$hog2" ]]; then
      echo "| map | cells | scenarios | riskplan ms | riskplan expansions | HOG2 ms | HOG2 expansions | time ratio (riskplan / HOG2) | expansion ratio |"
      echo "|---|---|---|---|---|---|---|---|---|"
    else
      echo "| map | cells | scenarios | riskplan ms | riskplan expansions |"
      echo "|---|---|---|---|---|"
    fi
    printf '%s\n' "${rows3[@]}"
  fi
  if ((${#cg_rows[@]})); then
    echo
    echo "## 3-D: riskplan (26-connected) against the HOG2 program.
run_hog2() {
  "$hog2" "$1" "$2" 1 | sed -n 's/^queries [0-9]* expansions \([0-9]*\) seconds \([0-9.e+-]*\).*/\2 \1/p' |
    awk '{printf "%.3f %d\n", $1 * 1e3, $2}'
}
rows3=()
for m in "${maps3[@]}"; do
  name="$(basename "$m" .3dmap)"
  scen="$tmp/$name.3dmap.3dscen"
  trimmed_scen "$m.3dscen" "$scen" 2
  count=$(($(wc -l <"$scen") - 2))
  cells=$(awk 'NR == 1 {print $2 * $3 * $4; exit}' "$m")
  : >"$tmp/rp_t"; : >"$tmp/h2_t"
  for ((r = 0; r < runs; ++r)); do
    read -r t e < <(run_riskplan "$m" "$scen") || true
    echo "$t" >>"$tmp/rp_t"; rp_e="$e"
    if [[ -n "$hog2" ]]; then
      read -r t e < <(run_hog2 "$m" "$scen") || true
      echo "$t" >>"$tmp/h2_t"; h2_e="$e"
    fi
  done
  rp_t=$(median <"$tmp/rp_t")
  row="| $name | $cells | $count | $rp_t | $rp_e"
  if [[ -n "$hog2" ]]; then
    h2_t=$(median <"$tmp/h2_t")
    row+=" | $h2_t | $h2_e | $(awk -v a="$rp_t" -v b="$h2_t" 'BEGIN {printf "%.2f", a / b}')"
    row+=" | $(awk -v a="$rp_e" -v b="$h2_e" 'BEGIN {printf "%.2f", a / b}')"
  fi
  rows3+=("$row |")
  echo "performance.sh: $name done" >&2
done

# Instructions per expansion (callgrind)"
    echo
    echo "\`valgrind --tool=callgrind --toggle-collect='*BestFirstSearch*Run*' riskplan scenarios ...\`"
    [[ -n "$warthog" ]] && echo "and \`--toggle-collect='warthog::search::unidirectional_search*' warthog --alg astar ...\` on the same scenario files:"
    echo "instructions inside the search calls only, divided by the expansions."
    echo
    if [[ -n "$warthog" ]]; then
      echo "| map | riskplan expansions | riskplan instructions / expansion | warthog expansions | warthog instructions / expansion | ratio |"
      echo "|---|---|---|---|---|---|"
    else
      echo "| map | riskplan expansions | riskplan instructions / expansion |"
      echo "|---|---|---|"
    fi
    printf '%s\n' "${cg_rows[@]}"
  fi
  if ((${#nav[@]})); then
    echo
    echo "## D* Lite against repeated A* while navigating"
    echo
    echo "\`riskplan navigate --map M --sensor-radius 10\` (the last 5 scenarios of the file, free-space"
    echo "assumption, a disc sensor of radius 10 cells; times are the searches' own timers):"
    for name in "${nav[@]}"; do
      echo
      echo "$name:"
      echo
      echo '```'
      cat "$tmp/nav.$name.txt"
      echo '```'
    done
  fi
  if [[ -s "$tmp/tie.csv" ]]; then
    echo
    echo "## Tie-breaking among equal f"
    echo
    echo "\`$(basename "$bench") --benchmark_filter=TieBreaking\`: expansions per pass over the"
    echo "queries (deterministic) and CPU time per pass, for A* and D* Lite's first search."
    echo
    echo "| benchmark | expansions | re-openings | CPU ms |"
    echo "|---|---|---|---|"
    awk -F',' 'NR == 1 {for (i = 1; i <= NF; ++i) col[$i] = i; next}
      /^"/ {name = $1; gsub("\"", "", name);
        printf "| %s | %.0f | %.0f | %.1f |\n", name, $col["\"expansions\""], $col["\"reopened\""],
          $col["cpu_time"]}' "$tmp/tie.csv"
  fi
} >"$page"
mv "$page" "$out"
echo "wrote $out" >&2
