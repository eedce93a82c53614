#!/usr/bin/env bash
# Regenerates docs/PERFORMANCE.md: riskplan's static search on the MovingAI benchmarks, side by
# side with warthog-core (2-D) and HOG2 (3-D) when their programs are given, measured in one run,
# alternating the programs; then re-openings, tie-breaking, D* Lite against repeated A* while
# navigating, and how the cost grows with map size.
#
#   scripts/performance.sh [options]
#     --warthog BIN      warthog-core's `warthog` program (built outside this repository); without
#                        it the 2-D peer columns are left out
#     --hog2 BIN         a program running HOG2's TemplateAStar over its VoxelGrid (26-connected),
#                        built outside this repository: `BIN MAP SCEN` must print a line
#                        `queries N expansions E seconds S` (S: search time); without it the 3-D
#                        peer columns are left out
#     --runs N           runs of each program per map, alternating; the tables show medians (3)
#     --max-scenarios N  at most N scenarios per map: every k-th line of its file, the same lines
#                        for every program (0: all; default 0)
#     --data DIR         a folder with MovingAI maps in 2d/ and 3d/ (repeatable; default
#                        tests/data/movingai and ../shared/data/movingai when present); maps are
#                        taken once by name
#     --callgrind        also count instructions per expansion with valgrind's callgrind
#     --skip-targets     leave out the targets section (D* Lite on every 2-D map, the pose-graph
#                        repair, Anytime D* in 3-D, the simulator, the risk layer, loading)
#     --skip-regression  leave out the D* Lite tie-order regression problem (maze512-4-0, line
#                        8952; its larger-g run alone takes minutes)
#     --out FILE         the page to write (docs/PERFORMANCE.md)
#     --build DIR        riskplan's build folder (build); the riskplan and benchmark programs are
#                        built there if missing
#   Environment: WARTHOG_REVISION, HOG2_REVISION name the peers' source revisions (their build
#   folders are not git checkouts); WARTHOG_COMMAND, HOG2_COMMAND describe how they were built.
#
# Search time is each program's own timer summed over the scenarios (riskplan: the Summary's
# time_in_seconds; warthog: its per-instance nanoseconds; HOG2: the program's timer around each
# GetPath), so loading is left out of all three. The page is written only when the run completes.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
warthog=""
hog2=""
runs=3
max_scenarios=0
callgrind=0
regression=1
targets=1
out="$root/docs/PERFORMANCE.md"
build="$root/build"
data=()
command_line="scripts/performance.sh $*"
while (($#)); do
  case "$1" in
    --warthog) warthog="$2"; shift 2 ;;
    --hog2) hog2="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --max-scenarios) max_scenarios="$2"; shift 2 ;;
    --data) data+=("$2"); shift 2 ;;
    --callgrind) callgrind=1; shift ;;
    --skip-regression) regression=0; shift ;;
    --skip-targets) targets=0; shift ;;
    --out) out="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    -h|--help) sed -n '2,33p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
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
if ((targets)); then
  for b in planners_incremental_benchmark maps_insertion_benchmark; do
    [[ -x "$build/bin/$b" ]] && continue
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$build" -j"${RISKPLAN_JOBS:-$(nproc)}" --target "$b"
  done
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
started="$(date -u +%Y-%m-%dT%H:%MZ)"
load_start="$(cut -d' ' -f1-3 /proc/loadavg)"

median() { sort -g | awk '{v[NR] = $1} END {if (NR == 0) print ""; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
revision() { git -C "$1" rev-parse --short=12 HEAD 2>/dev/null || echo unknown; }
fmt_ms() { awk -v t="$1" 'BEGIN {printf (t >= 100 ? "%.0f" : (t >= 10 ? "%.1f" : "%.2f")), t}'; }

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
map_path() { # name -> path of the 2-D map
  local m
  for m in "${maps[@]}"; do [[ "$(basename "$m" .map)" == "$1" ]] && { echo "$m"; return; }; done
}

# The scenario file every program runs: all lines, or every k-th one; `header` lines are kept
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
scen_note=()

# riskplan: "<ms> <expansions> <re-openings> <within printed precision>/<total>" from the
# summary line of `riskplan scenarios`.
parse_riskplan() {
  sed -n 's/.*within printed precision \([0-9]*\/[0-9]*\), \([0-9]*\) expansions in \([0-9.e+-]*\) ms of search.* \([0-9]*\) re-openings.*/\3 \2 \4 \1/p' | tail -1
}
run_riskplan() {
  "$riskplan" scenarios --map "$1" --scen "$2" --out "$tmp/rp.csv" 2>&1 | parse_riskplan
}
# warthog: "<ms> <expansions>" summed over its per-instance lines (columns by header name).
# Its rows go to a file, read after it exits, as riskplan's do (--out): every program writes its
# output the same way. Written into a pipe that a reader empties line by line, a program's own
# timer read about 3x less on the loaded machine than with the same output in a file (warthog
# and riskplan alike, lak303d, load average 9): each written line wakes the reader, so the
# program loses the processor at its writes, between searches, instead of inside them.
run_warthog() {
  "$warthog" --alg astar --scen "$2" --map "$1" >"$tmp/wh.out" 2>/dev/null
  awk -F'\t' 'NR == 1 {for (i = 1; i <= NF; ++i) c[$i] = i; next}
    {e += $c["expanded"]; t += $c["nanos"]} END {printf "%.3f %d\n", t / 1e6, e}' "$tmp/wh.out"
}
# HOG2: "<ms> <expansions>".
run_hog2() {
  "$hog2" "$1" "$2" | sed -n 's/^queries [0-9]* expansions \([0-9]*\) seconds \([0-9.e+-]*\).*/\2 \1/p' |
    awk '{printf "%.3f %d\n", $1 * 1e3, $2}'
}

rows=()
peer2=()  # name riskplan_ms warthog_ms riskplan_expansions warthog_expansions
peer3=()  # the same against HOG2
growth=()  # cells expansions ms (for the fit)
for m in "${maps[@]}"; do
  name="$(basename "$m" .map)"
  scen="$tmp/$name.map.scen"
  trimmed_scen "$m.scen" "$scen"
  count=$(($(wc -l <"$scen") - 1))
  all=$(($(wc -l <"$m.scen") - 1))
  ((count < all)) && scen_note+=("$name $count of $all")
  cells=$(awk 'NR == 2 {h = $2} NR == 3 {w = $2} END {print w * h}' "$m")
  : >"$tmp/rp_t"; : >"$tmp/wh_t"
  rp_e=0; rp_r=0; rp_ok=""; wh_e=0
  for ((r = 0; r < runs; ++r)); do
    read -r t e reo ok < <(run_riskplan "$m" "$scen") || true
    echo "$t" >>"$tmp/rp_t"; rp_e="$e"; rp_r="$reo"; rp_ok="$ok"
    if [[ -n "$warthog" ]]; then
      read -r t e < <(run_warthog "$m" "$scen") || true
      echo "$t" >>"$tmp/wh_t"; wh_e="$e"
    fi
  done
  rp_t=$(median <"$tmp/rp_t")
  growth+=("$name $cells $rp_e $rp_t $count 2")
  row="| $name | $cells | $count | $rp_ok | $(fmt_ms "$rp_t") | $rp_e | $rp_r"
  if [[ -n "$warthog" ]]; then
    wh_t=$(median <"$tmp/wh_t")
    row+=" | $(fmt_ms "$wh_t") | $wh_e | $(awk -v a="$rp_t" -v b="$wh_t" 'BEGIN {printf "%.2f", a / b}')"
    row+=" | $(awk -v a="$rp_e" -v b="$wh_e" 'BEGIN {printf "%+.2f %%", 100 * (a - b) / b}')"
    peer2+=("$name $rp_t $wh_t $rp_e $wh_e")
  fi
  rows+=("$row |")
  echo "performance.sh: $name done" >&2
done

# 3-D: riskplan (26-connected) against the HOG2 program.
rows3=()
for m in "${maps3[@]}"; do
  name="$(basename "$m" .3dmap)"
  scen="$tmp/$name.3dmap.3dscen"
  trimmed_scen "$m.3dscen" "$scen" 2
  count=$(($(wc -l <"$scen") - 2))
  all=$(($(wc -l <"$m.3dscen") - 2))
  ((count < all)) && scen_note+=("$name $count of $all")
  cells=$(awk 'NR == 1 {print $2 * $3 * $4; exit}' "$m")
  : >"$tmp/rp_t"; : >"$tmp/h2_t"
  rp_e=0; rp_r=0; rp_ok=""; h2_e=0
  for ((r = 0; r < runs; ++r)); do
    read -r t e reo ok < <(run_riskplan "$m" "$scen") || true
    echo "$t" >>"$tmp/rp_t"; rp_e="$e"; rp_r="$reo"; rp_ok="$ok"
    if [[ -n "$hog2" ]]; then
      read -r t e < <(run_hog2 "$m" "$scen") || true
      echo "$t" >>"$tmp/h2_t"; h2_e="$e"
    fi
  done
  rp_t=$(median <"$tmp/rp_t")
  growth+=("$name $cells $rp_e $rp_t $count 3")
  row="| $name | $cells | $count | $rp_ok | $(fmt_ms "$rp_t") | $rp_e | $rp_r"
  if [[ -n "$hog2" ]]; then
    h2_t=$(median <"$tmp/h2_t")
    row+=" | $(fmt_ms "$h2_t") | $h2_e | $(awk -v a="$rp_t" -v b="$h2_t" 'BEGIN {printf "%.2f", a / b}')"
    row+=" | $(awk -v a="$rp_e" -v b="$h2_e" 'BEGIN {printf "%.2f", a / b}')"
    peer3+=("$name $rp_t $h2_t $rp_e $h2_e")
  fi
  rows3+=("$row |")
  echo "performance.sh: $name done" >&2
done

# Instructions per expansion (callgrind), search calls only, on arena and lak303d (the trimmed
# scenario files of the 2-D table).
cg_rows=()
if ((callgrind)); then
  command -v valgrind >/dev/null || { echo "performance.sh: --callgrind needs valgrind" >&2; exit 2; }
  for name in arena lak303d; do
    m="$(map_path "$name")"
    [[ -n "$m" ]] || continue
    scen="$tmp/$name.map.scen"
    valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.rp" \
      --toggle-collect='*BestFirstSearch*Run*' \
      "$riskplan" scenarios --map "$m" --scen "$scen" --out "$tmp/rp.csv" >"$tmp/cg.rp.txt" 2>&1
    rp_ir=$(callgrind_annotate "$tmp/cg.rp" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
    read -r _ rp_e _ _ < <(parse_riskplan <"$tmp/cg.rp.txt")
    row="| $name | $rp_e | $(awk -v i="$rp_ir" -v e="$rp_e" 'BEGIN {printf "%.0f", i / e}')"
    if [[ -n "$warthog" ]]; then
      valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.wh" \
        --toggle-collect='warthog::search::unidirectional_search*' "$warthog" --alg astar --scen "$scen" --map "$m" \
        >"$tmp/cg.wh.txt" 2>/dev/null
      wh_ir=$(callgrind_annotate "$tmp/cg.wh" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
      wh_e=$(awk -F'\t' 'NR == 1 {for (i = 1; i <= NF; ++i) c[$i] = i; next} {e += $c["expanded"]} END {print e}' "$tmp/cg.wh.txt")
      row+=" | $wh_e | $(awk -v i="$wh_ir" -v e="$wh_e" 'BEGIN {printf "%.0f", i / e}')"
      row+=" | $(awk -v a="$rp_ir" -v b="$rp_e" -v c="$wh_ir" -v d="$wh_e" 'BEGIN {printf "%.2f", (a / b) / (c / d)}')"
    fi
    cg_rows+=("$row |")
    echo "performance.sh: callgrind $name done" >&2
  done
fi

# D* Lite against repeated A* while navigating with a sensor (open maps), under each tie rule
# of D* Lite (the A* baseline keeps its default).
nav_summary() { # csv planner -> "problems reached replans search_s expansions max_replan_s mismatches"
  awk -F',' -v p="$2" '!/^#/ && $8 == p {n++; r += ($9 == "reached-goal"); rp += $13; e += $14;
      t += $18 / 1e6; if ($21 / 1e6 > mx) mx = $21 / 1e6; mm += $22}
    END {printf "%d %d %d %.6f %d %.6f %d\n", n, r, rp, t, e, mx, mm}' "$1"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.1f", (b > 0 ? a / b : 0)}'; }
nav=()
for name in arena lak303d; do
  m="$(map_path "$name")"
  [[ -n "$m" ]] || continue
  for rule in smaller-g larger-g none; do
    "$riskplan" navigate --map "$m" --sensor-radius 10 --tie-breaking "$rule" --verify \
      --out "$tmp/nav.$name.$rule.csv" >"$tmp/nav.$name.$rule.txt" 2>&1 ||
      echo "navigate failed on $name ($rule)" >&2
  done
  nav+=("$name")
  echo "performance.sh: navigate $name done" >&2
done

# The D* Lite tie-order regression problem: maze512-4-0, scenario line 8952, alone.
reg_rows=()
maze="$(map_path maze512-4-0)"
if ((regression)) && [[ -n "$maze" ]]; then
  (echo "version 1"; sed -n 8952p "$maze.scen") >"$tmp/one.scen"
  for rule in smaller-g larger-g; do
    "$riskplan" navigate --map "$maze" --scen "$tmp/one.scen" --count 1 --planners dstar-lite \
      --tie-breaking "$rule" --out "$tmp/reg.$rule.csv" >"$tmp/reg.$rule.txt" 2>&1 ||
      echo "navigate failed on maze512-4-0 line 8952 ($rule)" >&2
    read -r _ reached replans secs exps max_s _ < <(nav_summary "$tmp/reg.$rule.csv" dstar-lite) || true
    read -r _ _ _ a_secs a_exps _ _ < <(nav_summary "$tmp/reg.$rule.csv" astar) || true
    reg_rows+=("| $rule | $reached | $replans | $exps | $(printf %.3f "$secs") | $(printf %.3f "$max_s") | $a_exps | $(printf %.3f "$a_secs") | $(ratio "$a_secs" "$secs") | $(ratio "$a_exps" "$exps") |")
    echo "performance.sh: regression problem ($rule) done" >&2
  done
fi

# The targets: every measurement the page's targets table compares (scripts/performance_targets.sh).
if ((targets)); then
  # shellcheck source=scripts/performance_targets.sh
  source "$root/scripts/performance_targets.sh"
  measure_targets
fi

# Tie-breaking and D* Lite's first search: expansions from the benchmark program (deterministic).
"$bench" --benchmark_filter=TieBreaking --benchmark_min_time=0.01 --benchmark_format=csv 2>/dev/null >"$tmp/tie.csv" || true
load_end="$(cut -d' ' -f1-3 /proc/loadavg)"

page="$out.tmp.$$"
{
  echo "# Performance"
  echo
  echo "Generated by \`$command_line\`, started $started, on host $(hostname), CPU"
  echo "\"$(awk -F': ' '/model name/ {print $2; exit}' /proc/cpuinfo)\" ($(nproc) cores); load average"
  if awk -v a="${load_start%% *}" -v b="${load_end%% *}" 'BEGIN {exit !(a < 1.5 && b < 1.5)}'; then
    echo "(1, 5, 15 min) $load_start at the start and $load_end at the end: below 1.5 both times, so"
    echo "little besides this script ran on the machine (a virtual machine's host may still have); the"
    echo "callgrind table (instruction counts) is the one to compare per expansion. riskplan revision $(revision "$root")$(git -C "$root" diff --quiet HEAD 2>/dev/null || echo " (with uncommitted changes)")."
  else
    echo "(1, 5, 15 min) $load_start at the start and $load_end at the end: the machine was shared,"
    echo "so wall-clock figures carry that noise; the callgrind table (instruction counts) is the one"
    echo "to compare per expansion. riskplan revision $(revision "$root")$(git -C "$root" diff --quiet HEAD 2>/dev/null || echo " (with uncommitted changes)")."
  fi
  if [[ -n "$warthog" ]]; then
    echo "warthog-core revision ${WARTHOG_REVISION:-$(revision "$(dirname "$warthog")")}${WARTHOG_COMMAND:+, built by \`$WARTHOG_COMMAND\`}."
  fi
  if [[ -n "$hog2" ]]; then
    echo "HOG2 revision ${HOG2_REVISION:-$(revision "$(dirname "$hog2")")}${HOG2_COMMAND:+, built by \`$HOG2_COMMAND\`}."
  fi
  echo
  echo "Scenarios: $( ((${#scen_note[@]})) && echo "every k-th line of a file, at most $max_scenarios per map, the same lines for every program ($(IFS=';'; echo "${scen_note[*]}" | sed 's/;/; /g'))" || echo "every line of every file")."
  echo
  echo "An improvement of g counts only when it exceeds a relative 1e-12"
  echo "(planners/internal/improvement.h), so with the consistent octile and 26-connected heuristics"
  echo "no vertex is re-opened on the rounding noise between equal sums of sqrt 2 and sqrt 3; the"
  echo "re-openings columns are the sums of Summary::reopened over the scenarios."
  echo
  echo "## 2-D A* on the MovingAI maps"
  echo
  echo "riskplan: \`riskplan scenarios --map M --scen S\` (A*, octile, no corner cutting, ties to the"
  echo "larger g)."
  [[ -n "$warthog" ]] && echo "warthog: \`warthog --alg astar --map M --scen S\` (same files, same lines)."
  echo "Each program ran $runs times per map, alternating; times are the medians of the search"
  echo "time each program reports, summed over the scenarios (loading excluded). Both write their"
  echo "rows into a file (a program writing into a pipe read line by line loses the processor at"
  echo "its writes rather than inside its searches, and its timer then reads up to 3x less on a"
  echo "loaded machine; scripts/performance.sh). \"within\": the"
  echo "scenarios whose cost riskplan found equal to the published optimum within its printed precision."
  echo
  if [[ -n "$warthog" ]]; then
    echo "| map | cells | scenarios | within | riskplan ms | riskplan expansions | re-openings | warthog ms | warthog expansions | time ratio (riskplan / warthog) | expansions vs warthog |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|"
  else
    echo "| map | cells | scenarios | within | riskplan ms | riskplan expansions | re-openings |"
    echo "|---|---|---|---|---|---|---|"
  fi
  printf '%s\n' "${rows[@]}"
  if ((${#rows3[@]})); then
    echo
    echo "## 3-D A* on the MovingAI voxel maps (26-connected)"
    echo
    echo "riskplan: \`riskplan scenarios --map M.3dmap --scen S\` (26-connected, a move needs its"
    echo "bounding box free, ties to the larger g)."
    [[ -n "$hog2" ]] && echo "HOG2: its \`TemplateAStar\` over its \`VoxelGrid\` (same move rule) on the same lines, \`$(basename "$hog2") M S\`."
    echo "Medians of $runs alternating runs, search time only."
    echo
    if [[ -n "$hog2" ]]; then
      echo "| map | cells | scenarios | within | riskplan ms | riskplan expansions | re-openings | HOG2 ms | HOG2 expansions | time ratio (riskplan / HOG2) | expansion ratio (riskplan / HOG2) |"
      echo "|---|---|---|---|---|---|---|---|---|---|---|"
    else
      echo "| map | cells | scenarios | within | riskplan ms | riskplan expansions | re-openings |"
      echo "|---|---|---|---|---|---|---|"
    fi
    printf '%s\n' "${rows3[@]}"
  fi
  echo
  echo "## How the cost grows with map size"
  echo
  echo "riskplan's median search time of the tables above per expansion and per scenario, against"
  echo "the map's cells. The fits are least squares on the logarithms over the maps of one dimension:"
  echo "an exponent near 1 for time against expansions means a constant cost per expansion."
  echo
  echo "| map | cells | expansions / scenario | ms / scenario | ns / expansion |"
  echo "|---|---|---|---|---|"
  printf '%s\n' "${growth[@]}" | sort -k2,2n | awk '{printf "| %s | %d | %.0f | %.3f | %.0f |\n", $1, $2, $3 / $5, $4 / $5, ($3 > 0 ? $4 * 1e6 / $3 : 0)}'
  echo
  fit() { # select: 2 (2-D names) or 3; prints the exponents
    awk -v want="$1" '{
        if ($6 != want || $3 <= 0 || $4 <= 0) next;
        n++; x1 = log($3 / $5); x2 = log($2); y = log($4 / $5);
        a1 += x1; a2 += x2; yy += y; a11 += x1 * x1; a22 += x2 * x2; a1y += x1 * y; a2y += x2 * y }
      END { if (n < 2) { print "n/a n/a 0"; exit }
        s1 = (n * a1y - a1 * yy) / (n * a11 - a1 * a1); s2 = (n * a2y - a2 * yy) / (n * a22 - a2 * a2);
        printf "%.2f %.2f %d\n", s1, s2, n }'
  }
  read -r e2 c2 n2 < <(printf '%s\n' "${growth[@]}" | fit 2)
  read -r e3 c3 n3 < <(printf '%s\n' "${growth[@]}" | fit 3)
  echo "- 2-D ($n2 maps): time per scenario grows as expansions^$e2 and as cells^$c2."
  ((n3 >= 2)) && echo "- 3-D ($n3 maps): time per scenario grows as expansions^$e3 and as cells^$c3."
  echo
  echo "The search state is reset lazily (generation stamps): a search touches only what it"
  echo "expands, so the map's size enters through the number of expansions (longer paths on larger"
  echo "maps) and through memory traffic, which the ns / expansion column shows."
  if ((${#cg_rows[@]})); then
    echo
    echo "## Instructions per expansion (callgrind)"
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
  if [[ -s "$tmp/tie.csv" ]]; then
    echo
    echo "## Tie-breaking among equal f"
    echo
    echo "\`$(basename "$bench") --benchmark_filter=TieBreaking --benchmark_min_time=0.01\`: expansions"
    echo "per pass over the queries (deterministic) and CPU time per pass, for A* and for D* Lite's"
    echo "first search (Initialize + Solve), under each rule (SearchOptions::tie_breaking,"
    echo "DStarLiteOptions::tie_breaking)."
    echo
    echo "| benchmark | queries | expansions | re-openings | CPU ms |"
    echo "|---|---|---|---|---|"
    awk -F',' 'NR == 1 {for (i = 1; i <= NF; ++i) col[$i] = i; next}
      /^"/ {name = $1; gsub("\"", "", name); sub("BM_TieBreaking/", "", name);
        printf "| %s | %.0f | %.0f | %.0f | %.2f |\n", name, $col["\"queries\""], $col["\"expansions\""],
          $col["\"reopened\""], $col["cpu_time"]}' "$tmp/tie.csv"
  fi
  if ((${#nav[@]})); then
    echo
    echo "## D* Lite against repeated A* while navigating"
    echo
    echo "\`riskplan navigate --map M --sensor-radius 10 --tie-breaking RULE --verify\` (the last 5"
    echo "scenarios of the file, free-space assumption, a disc sensor of radius 10 cells; search"
    echo "time is the searches' own timers; --verify checks every replan against a fresh A*). The A*"
    echo "baseline (from scratch every replan) keeps its default order; RULE is D* Lite's."
    echo
    echo "| map | D* Lite tie rule | reached | replans | D* Lite expansions | D* Lite search s | A* expansions | A* search s | time ratio (A* / D* Lite) | expansion ratio | mismatches |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|"
    for name in "${nav[@]}"; do
      for rule in smaller-g larger-g none; do
        f="$tmp/nav.$name.$rule.csv"
        read -r _ reached replans secs exps _ mm < <(nav_summary "$f" dstar-lite) || true
        read -r _ _ _ a_secs a_exps _ _ < <(nav_summary "$f" astar) || true
        xt=$(ratio "$a_secs" "$secs"); xe=$(ratio "$a_exps" "$exps")
        secs=$(printf %.4f "$secs"); a_secs=$(printf %.4f "$a_secs")
        echo "| $name | $rule | $reached | $replans | $exps | $secs | $a_exps | $a_secs | $xt | $xe | $mm |"
      done
    done
    echo
    echo "Pooled over the maps above, smaller-g (the default):"
    cat $(for name in "${nav[@]}"; do echo "$tmp/nav.$name.smaller-g.csv"; done) >"$tmp/nav.pooled.csv"
    read -r _ _ _ secs exps _ _ < <(nav_summary "$tmp/nav.pooled.csv" dstar-lite)
    read -r _ _ _ a_secs a_exps _ _ < <(nav_summary "$tmp/nav.pooled.csv" astar)
    echo "$(ratio "$a_secs" "$secs")x less search time, $(ratio "$a_exps" "$exps")x fewer expansions."
  fi
  if ((${#reg_rows[@]})); then
    echo
    echo "## D* Lite's tie order on a maze repair (maze512-4-0, scenario line 8952)"
    echo
    echo "The problem on which larger g first exploded: a repair that raises a maze corridor found"
    echo "blocked. Alone, under smaller g and larger g first (the rule none was not run on this"
    echo "problem):"
    echo
    echo '```'
    echo '(echo "version 1"; sed -n 8952p maze512-4-0.map.scen) > one.scen'
    echo 'riskplan navigate --map maze512-4-0.map --scen one.scen --count 1 --planners dstar-lite --tie-breaking RULE'
    echo '```'
    echo
    echo "| D* Lite tie rule | reached | replans | D* Lite expansions | D* Lite search s | slowest replan s | A* expansions | A* search s | time ratio (A* / D* Lite) | expansion ratio |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
    printf '%s\n' "${reg_rows[@]}"
  fi
  if ((targets)); then
    print_targets
  fi
  echo
  echo "## Earlier measurements"
  echo
  echo "What each change bought, measured by hand against the revision before it, and where the time"
  echo "of the targets not met goes: docs/notes/performance_history.md (not regenerated by this"
  echo "script; docs/notes/incremental.md has the incremental searches' analysis)."
} >"$page"
mv "$page" "$out"
echo "wrote $out" >&2
