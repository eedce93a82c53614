# The targets section of scripts/performance.sh: sourced by it, not run on its own. It uses the
# caller's variables and functions (riskplan, build, tmp, runs, maps, maps3, nav, map_path,
# nav_summary, ratio, median, fmt_ms, peer2, peer3) and adds two functions:
#   measure_targets  runs every measurement below, `runs` times where the figure is a time
#   print_targets    writes the page's "Targets" section from them
#
# What is measured, with the command the page quotes for each:
#   - D* Lite against repeated A* on every 2-D map (navigate, sensor radius 10, default tie rule),
#     and pooled over the maps;
#   - a single pose-graph repair, D* Lite against A* from scratch (planners_incremental_benchmark);
#   - Anytime D* against the staged pipeline from scratch, 3-D navigation in the default world;
#   - the simulator: real time per CPU second of a 25-goal smooth mission, and its CPU split;
#   - the risk layer against bare OctoMap insertion at 0.2 m (maps_insertion_benchmark);
#   - loading the largest 3-D voxel map: CPU and peak memory per voxel.

tgt_nav_maps=()
tgt_pose=()    # per run: "astar_median_us dstar_median_us"
tgt_any=()     # per run: "staged_median_us anytime_median_us x_median mismatches"
tgt_fly=()     # per run: "cpu_s factor ray_s map_s plan_s physics_s control_s logging_s goals"
tgt_ins=""     # "ratio risk_ms bare_ms"
tgt_load=()    # per run: "cpu_s max_rss_kb"
tgt_load_map=""
tgt_load_cells=0
tgt_small_map=""
tgt_small_cells=0
tgt_small_rss=0

measure_targets() {
  local m name r f
  # D* Lite on every 2-D map: arena and lak303d come from the tie-rule table's default-rule runs.
  for m in "${maps[@]}"; do
    name="$(basename "$m" .map)"
    f="$tmp/nav.$name.smaller-g.csv"
    if [[ ! -s "$f" ]]; then
      # maze512-4-0's A* baseline alone runs for minutes; --verify would run it a second time.
      local verify=(--verify)
      [[ "$name" == maze* ]] && verify=()
      "$riskplan" navigate --map "$m" --sensor-radius 10 --tie-breaking smaller-g "${verify[@]}" \
        --out "$f" >"$tmp/nav.$name.smaller-g.txt" 2>&1 || echo "navigate failed on $name" >&2
    fi
    tgt_nav_maps+=("$name")
    echo "performance.sh: targets: navigate $name done" >&2
  done

  local bench_inc="$build/bin/planners_incremental_benchmark"
  for ((r = 0; r < runs; ++r)); do
    "$bench_inc" --benchmark_filter='BM_RepairPose/(astar_from_scratch|dstar_lite)$' \
      --benchmark_repetitions=5 --benchmark_format=csv 2>/dev/null >"$tmp/pose.csv" || true
    tgt_pose+=("$(awk -F',' 'NR == 1 {for (i = 1; i <= NF; ++i) c[$i] = i; next}
        $1 == "\"BM_RepairPose/astar_from_scratch_median\"" {a = $c["\"median_cpu_us\""]}
        $1 == "\"BM_RepairPose/dstar_lite_median\"" {d = $c["\"median_cpu_us\""]}
        END {print a + 0, d + 0}' "$tmp/pose.csv")")
  done
  echo "performance.sh: targets: pose-graph repair done" >&2

  for ((r = 0; r < runs; ++r)); do
    "$riskplan" navigate --world default --problems 5 --seed 1 --planners staged,anytime-dstar \
      --verify --out "$tmp/nav3d.csv" >"$tmp/nav3d.txt" 2>&1 || echo "navigate --world failed" >&2
    tgt_any+=("$(awk '$1 == "staged" {s = $7} $1 == "anytime-dstar" {a = $7; x = $14; mm = $12}
        END {print s + 0, a + 0, x + 0, mm + 0}' "$tmp/nav3d.txt")")
  done
  echo "performance.sh: targets: Anytime D* done" >&2

  for ((r = 0; r < runs; ++r)); do
    "$riskplan" fly --world default --strategy smooth --planner staged --goals 25 --seed 1 \
      --no-plots --out "$tmp/fly.$r" >"$tmp/fly.txt" 2>&1 || echo "fly failed" >&2
    tgt_fly+=("$(awk '/s CPU \(/ {for (i = NF; i >= 1; --i) if ($i == "CPU" && $(i + 1) ~ /^\(/) {cpu = $(i - 2); f = $(i + 1)}
          gsub(/[^0-9.]/, "", f)}
        $NF == "%" && $1 == "physics" {ph = $2} $NF == "%" && $1 == "ray" {ray = $3}
        $NF == "%" && $1 == "map" {mu = $3} $NF == "%" && $1 == "planning" {pl = $2}
        $NF == "%" && $1 == "control" {co = $2} $NF == "%" && $1 == "logging" {lo = $2}
        $1 == "goal" && /reached/ {g++}
        END {print cpu + 0, f + 0, ray + 0, mu + 0, pl + 0, ph + 0, co + 0, lo + 0, g + 0}' "$tmp/fly.txt")")
    rm -rf "$tmp/fly.$r"
  done
  echo "performance.sh: targets: simulator done" >&2

  "$build/bin/maps_insertion_benchmark" --benchmark_filter='res_mm:200/cell_mm:200' \
    --benchmark_repetitions=5 --benchmark_format=csv 2>/dev/null >"$tmp/ins.csv" || true
  tgt_ins="$(awk -F',' 'NR == 1 {for (i = 1; i <= NF; ++i) c[$i] = i; next}
      $1 ~ /_median"$/ {print $c["\"ratio\""], $c["\"risk_ms_per_frame\""], $c["\"bare_ms_per_frame\""]}' "$tmp/ins.csv")"
  echo "performance.sh: targets: risk layer done" >&2

  # The largest 3-D map, and the smallest for the process's own memory (program, libraries,
  # scenario file): the difference per voxel is what the map itself takes.
  local cells
  for m in "${maps3[@]}"; do
    cells=$(awk 'NR == 1 {print $2 * $3 * $4; exit}' "$m")
    if ((cells > tgt_load_cells)); then tgt_load_cells=$cells; tgt_load_map="$m"; fi
    if ((tgt_small_cells == 0 || cells < tgt_small_cells)); then tgt_small_cells=$cells; tgt_small_map="$m"; fi
  done
  load_once() { # map -> "cpu_s max_rss_kb"
    /usr/bin/time -f '%U %S %M' -o "$tmp/load.time" "$riskplan" scenarios --map "$1" \
      --scen "$1.3dscen" --limit 1 --out "$tmp/load.csv" >/dev/null 2>&1 || true
    awk '{print $1 + $2, $3}' "$tmp/load.time"
  }
  if [[ -n "$tgt_load_map" && -x /usr/bin/time ]]; then
    for ((r = 0; r < runs; ++r)); do
      tgt_load+=("$(load_once "$tgt_load_map")")
      [[ "$tgt_small_map" != "$tgt_load_map" ]] && load_once "$tgt_small_map" | awk '{print $2}' >>"$tmp/small.rss"
    done
    [[ -s "$tmp/small.rss" ]] && tgt_small_rss=$(median <"$tmp/small.rss" | awk '{printf "%.0f", $1}')
  fi
  echo "performance.sh: targets: loading done" >&2
}

# "x y" lines -> the median of column k.
tgt_median_col() { awk -v k="$1" '{print $k}' | median; }
tgt_verdict() { # value op threshold -> met / not met
  awk -v v="$1" -v t="$3" -v op="$2" 'BEGIN {ok = (op == "<=" ? v <= t : v >= t); print (ok ? "met" : "**not met**")}'
}

print_targets() {
  echo
  echo "## Targets"
  echo
  echo "Every figure below is measured in this run. Times are medians of $runs runs where a row says"
  echo "so; the D* Lite rows use the searches' own timers (wall clock, one navigation per map)."
  echo
  echo "| target | measured | verdict | command |"
  echo "|---|---|---|---|"
  local line name rp wh re we worst_t="" worst_e="" wt_name="" we_name=""
  if ((${#peer2[@]})); then
    for line in "${peer2[@]}"; do
      read -r name rp wh re we <<<"$line"
      local t e
      # Unrounded, so that the largest is found among values that print alike.
      t=$(awk -v a="$rp" -v b="$wh" 'BEGIN {printf "%.6f", a / b}')
      e=$(awk -v a="$re" -v b="$we" 'BEGIN {d = 100 * (a - b) / b; printf "%.8f", (d < 0 ? -d : d)}')
      if [[ -z "$worst_t" ]] || awk -v a="$t" -v b="$worst_t" 'BEGIN {exit !(a > b)}'; then worst_t=$t; wt_name=$name; fi
      if [[ -z "$worst_e" ]] || awk -v a="$e" -v b="$worst_e" 'BEGIN {exit !(a > b)}'; then worst_e=$e; we_name=$name; fi
    done
    echo "| 2-D A*: search time at most warthog's on every map | largest ratio $(printf %.2f "$worst_t")x ($wt_name) | $(tgt_verdict "$worst_t" "<=" 1) | the 2-D table |"
    echo "| 2-D A*: expansions within 2 % of warthog's on every map | largest difference $(printf %.4f "$worst_e") % ($we_name) | $(tgt_verdict "$worst_e" "<=" 2) | the 2-D table |"
  fi
  if ((${#peer3[@]})); then
    for line in "${peer3[@]}"; do
      read -r name rp wh re we <<<"$line"
      echo "| 3-D A* on $name: time at most 0.5x HOG2's, expansions within 1.2x | $(awk -v a="$rp" -v b="$wh" 'BEGIN {printf "%.2f", a / b}')x time, $(awk -v a="$re" -v b="$we" 'BEGIN {printf "%.2f", a / b}')x expansions | $(awk -v a="$rp" -v b="$wh" -v c="$re" -v d="$we" 'BEGIN {print (a / b <= 0.5 && c / d <= 1.2 ? "met" : "**not met**")}') | the 3-D table |"
    done
  fi

  # D* Lite per map and pooled.
  local secs exps a_secs a_exps mm xt xe
  : >"$tmp/nav.all.csv"
  for name in "${tgt_nav_maps[@]}"; do
    f="$tmp/nav.$name.smaller-g.csv"
    [[ -s "$f" ]] || continue
    cat "$f" >>"$tmp/nav.all.csv"
    read -r _ _ _ secs exps _ mm < <(nav_summary "$f" dstar-lite) || true
    read -r _ _ _ a_secs a_exps _ _ < <(nav_summary "$f" astar) || true
    xt=$(ratio "$a_secs" "$secs"); xe=$(ratio "$a_exps" "$exps")
    local verified="$mm mismatches"
    [[ "$name" == maze* ]] && verified="not verified"
    case "$name" in
      arena | lak303d)
        echo "| D* Lite on $name: at least 30x less search time, 50x fewer expansions than repeated A* | ${xt}x time, ${xe}x expansions ($verified) | $(awk -v t="$xt" -v e="$xe" 'BEGIN {print (t >= 30 && e >= 50 ? "met" : "**not met**")}') | \`riskplan navigate --map $name.map --sensor-radius 10\` |" ;;
      *)
        echo "| D* Lite on $name (in the pooled figure) | ${xt}x time, ${xe}x expansions ($verified) | - | \`riskplan navigate --map $name.map --sensor-radius 10\` |" ;;
    esac
  done
  if [[ -s "$tmp/nav.all.csv" ]]; then
    read -r _ _ _ secs exps _ _ < <(nav_summary "$tmp/nav.all.csv" dstar-lite)
    read -r _ _ _ a_secs a_exps _ _ < <(nav_summary "$tmp/nav.all.csv" astar)
    xt=$(ratio "$a_secs" "$secs"); xe=$(ratio "$a_exps" "$exps")
    echo "| D* Lite pooled over the ${#tgt_nav_maps[@]} maps: at least 50x less time, 100x fewer expansions | ${xt}x time, ${xe}x expansions | $(awk -v t="$xt" -v e="$xe" 'BEGIN {print (t >= 50 && e >= 100 ? "met" : "**not met**")}') | the rows above |"
  fi

  if ((${#tgt_pose[@]})); then
    local pa pd
    pa=$(printf '%s\n' "${tgt_pose[@]}" | tgt_median_col 1)
    pd=$(printf '%s\n' "${tgt_pose[@]}" | tgt_median_col 2)
    local px
    px=$(awk -v a="$pa" -v d="$pd" 'BEGIN {printf "%.2f", (d > 0 ? a / d : 0)}')
    echo "| a single pose-graph repair: median at least 3x faster than A* from scratch | ${px}x (D* Lite $pd us, A* $pa us; median of $runs runs of the benchmark's median repair) | $(tgt_verdict "$px" ">=" 3) | \`planners_incremental_benchmark --benchmark_filter='BM_RepairPose/(astar_from_scratch\\|dstar_lite)\$' --benchmark_repetitions=5\` |"
  fi
  if ((${#tgt_any[@]})); then
    local as aa ax amm
    as=$(printf '%s\n' "${tgt_any[@]}" | tgt_median_col 1)
    aa=$(printf '%s\n' "${tgt_any[@]}" | tgt_median_col 2)
    ax=$(printf '%s\n' "${tgt_any[@]}" | tgt_median_col 3)
    amm=$(printf '%s\n' "${tgt_any[@]}" | awk '{s += $4} END {print s + 0}')
    echo "| Anytime D* against the staged pipeline from scratch, 3-D: median replan at least 40x faster | ${ax}x (staged $as us, Anytime D* $aa us per replan, thread CPU; $amm mismatches over $runs runs) | $(tgt_verdict "$ax" ">=" 40) | \`riskplan navigate --world default --problems 5 --seed 1 --planners staged,anytime-dstar --verify\` |"
  fi
  if ((${#tgt_fly[@]})); then
    local fx fc
    fx=$(printf '%s\n' "${tgt_fly[@]}" | tgt_median_col 2)
    fc=$(printf '%s\n' "${tgt_fly[@]}" | tgt_median_col 1)
    echo "| simulator: at least 100x real time per CPU, 25-goal smooth mission | ${fx}x ($fc s of mission-thread CPU, median of $runs runs) | $(tgt_verdict "$fx" ">=" 100) | \`riskplan fly --world default --strategy smooth --planner staged --goals 25 --seed 1\` |"
  fi
  if [[ -n "$tgt_ins" ]]; then
    local ir irisk ibare
    read -r ir irisk ibare <<<"$tgt_ins"
    echo "| risk layer: at most 1.1x bare \`insertPointCloud\` at 0.2 m | $(printf %.2f "$ir")x ($(printf %.1f "$irisk") against $(printf %.1f "$ibare") ms per frame, median of 5 repetitions) | $(tgt_verdict "$ir" "<=" 1.1) | \`maps_insertion_benchmark --benchmark_filter='res_mm:200/cell_mm:200' --benchmark_repetitions=5\` |"
  fi
  if ((${#tgt_load[@]})); then
    local lc lr bpv marginal="" verdict
    lc=$(printf '%s\n' "${tgt_load[@]}" | tgt_median_col 1)
    lr=$(printf '%s\n' "${tgt_load[@]}" | tgt_median_col 2)
    bpv=$(awk -v r="$lr" -v c="$tgt_load_cells" 'BEGIN {printf "%.2f", r * 1024 / c}')
    if ((tgt_small_rss > 0)); then
      marginal=$(awk -v a="$lr" -v b="$tgt_small_rss" -v c="$tgt_load_cells" -v d="$tgt_small_cells" \
        'BEGIN {printf "%.2f", (a - b) * 1024 / (c - d)}')
    fi
    # 10x faster than the 4-6 s of CPU the load once took: at most 0.4 s (the strict end). The
    # memory target is a slope (memory proportional to the box at 1 byte per voxel): the process's
    # own memory, read on the smallest map, is taken off.
    verdict=$(awk -v c="$lc" -v m="${marginal:-$bpv}" 'BEGIN {print (c <= 0.4 && m <= 1.0 ? "met" : "**not met**")}')
    echo "| loading a 3-D voxel map: memory proportional to the box at most 1 byte per voxel; 10x faster than the 4-6 s of CPU it once took (at most 0.4 s) | $(basename "$tgt_load_map"), $tgt_load_cells voxels: $lc s of CPU (median of $runs), peak RSS $((lr / 1024)) MB ($bpv bytes per voxel for the whole process${marginal:+; $marginal bytes per voxel above the $((tgt_small_rss / 1024)) MB of the same run on $(basename "$tgt_small_map")}) | $verdict | \`/usr/bin/time riskplan scenarios --map $(basename "$tgt_load_map") --scen $(basename "$tgt_load_map").3dscen --limit 1\` |"
  fi

  if ((${#tgt_fly[@]})); then
    echo
    echo "The simulator's mission-thread CPU split (the summary's), run by run:"
    echo
    echo "| run | CPU s | real time per CPU | ray casting s | map update s | planning s | physics s | control s | logging s | goals reached |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
    r=0
    for line in "${tgt_fly[@]}"; do
      r=$((r + 1))
      echo "| $r | $(echo "$line" | awk '{printf "%.2f | %.1fx | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %d", $1, $2, $3, $4, $5, $6, $7, $8, $9}') |"
    done
  fi
}
