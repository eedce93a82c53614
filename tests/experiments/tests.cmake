# End-to-end tests of `riskplan navigate --world` (cli/navigate_3d.cc), through the
# CLI test driver of tests/cli/ (riskplan_cli_test: exit status, message, what is left on disk).
if(NOT TARGET riskplan OR NOT COMMAND riskplan_cli_test)
  return()
endif()

set(_nw ${CMAKE_CURRENT_BINARY_DIR}/cli_navigate)
file(MAKE_DIRECTORY ${_nw})

# Two moves from a free cell at 2.5 m: A* (the baseline, added) and D* Lite, one row each.
riskplan_cli_test(navigate_world_two_moves_writes_a_row_per_planner
  EXPECT success REGEX "dstar-lite +astar +1 +0 +3 "
  OUT ${_nw}/two_moves.csv OUT_STATE created
  ARGS navigate --world default --start 5,5,2.5 --goal 70,70,2.5 --max-moves 2
       --planners dstar-lite --verify --out ${_nw}/two_moves.csv)
riskplan_cli_test(navigate_world_start_outside_the_grid_is_named
  EXPECT 2 REGEX "--start 40,40,-5 m is outside the planning grid .0, 80. x .0, 80. x .0, 10. m"
  OUT ${_nw}/outside.csv OUT_STATE absent
  ARGS navigate --world default --start 40,40,-5 --goal 10,10,2 --out ${_nw}/outside.csv)
riskplan_cli_test(navigate_world_start_inside_an_office_is_named
  EXPECT 2 REGEX "--start \\(20, 60, 2\\): inside an obstacle of the world"
  OUT ${_nw}/blocked.csv OUT_STATE absent
  ARGS navigate --world default --start 20,60,2 --goal 10,10,2 --out ${_nw}/blocked.csv)
riskplan_cli_test(navigate_world_nan_goal_is_named
  EXPECT 2 REGEX "--goal 'nan,1,2': 'nan' is not a finite number"
  OUT ${_nw}/nan.csv OUT_STATE absent
  ARGS navigate --world default --start 5,5,2.5 --goal nan,1,2 --out ${_nw}/nan.csv)
riskplan_cli_test(navigate_map_rejects_the_3d_only_staged_planner
  EXPECT 2 REGEX "planner 'staged' runs only in 3-D \\(--world\\)"
  ARGS navigate --map ${CMAKE_CURRENT_LIST_DIR}/../data/movingai/2d/arena.map --planners staged)
# D* Lite's tie order: every rule repairs to a fresh search's cost (--verify exits 1 on a
# mismatch); a rule outside the three is named.
foreach(_rule larger-g smaller-g none)
  riskplan_cli_test(navigate_map_dstar_tie_breaking_${_rule}_matches_fresh_searches
    EXPECT success REGEX "dstar-lite +2 +2 "
    OUT ${_nw}/tie_${_rule}.csv OUT_STATE created
    ARGS navigate --map ${CMAKE_CURRENT_LIST_DIR}/../data/movingai/2d/arena.map --count 2
         --planners dstar-lite --tie-breaking ${_rule} --verify --out ${_nw}/tie_${_rule}.csv)
endforeach()
riskplan_cli_test(navigate_map_unknown_tie_breaking_is_named
  EXPECT 2 REGEX "--tie-breaking: unknown value 'largest-g' \\(valid: larger-g, smaller-g, none\\)"
  OUT ${_nw}/tie_bad.csv OUT_STATE absent
  ARGS navigate --map ${CMAKE_CURRENT_LIST_DIR}/../data/movingai/2d/arena.map
       --tie-breaking largest-g --out ${_nw}/tie_bad.csv)
# Waiting changes on and off: D* Lite repairs to a fresh search's cost either way (--verify); a
# value outside the two is named.
foreach(_defer on off)
  riskplan_cli_test(navigate_map_deferred_changes_${_defer}_matches_fresh_searches
    EXPECT success REGEX "dstar-lite +2 +2 "
    OUT ${_nw}/defer_${_defer}.csv OUT_STATE created
    ARGS navigate --map ${CMAKE_CURRENT_LIST_DIR}/../data/movingai/2d/arena.map --count 2
         --planners dstar-lite --deferred-changes ${_defer} --verify
         --out ${_nw}/defer_${_defer}.csv)
endforeach()
riskplan_cli_test(navigate_map_unknown_deferred_changes_value_is_named
  EXPECT 105 REGEX "--deferred-changes: yes not in \\{on,off\\}"
  OUT ${_nw}/defer_bad.csv OUT_STATE absent
  ARGS navigate --map ${CMAKE_CURRENT_LIST_DIR}/../data/movingai/2d/arena.map
       --deferred-changes yes --out ${_nw}/defer_bad.csv)
riskplan_cli_test(navigate_world_rejects_tie_breaking
  EXPECT 2 REGEX "--tie-breaking are for 2-D maps"
  ARGS navigate --world default --tie-breaking smaller-g)
riskplan_cli_test(experiment_strategies_unknown_strategy_is_named
  EXPECT 2 REGEX "--strategies: unknown strategy '4d' \\(valid: 2d, 3d, risk, prior, smooth\\)"
  OUT ${_nw}/bad_strategies OUT_STATE absent
  ARGS experiment strategies --strategies 2d,4d --runs 1 --no-progress --out ${_nw}/bad_strategies)

# Every experiment's plot scripts (experiments/plots/) draw from the CSVs of a --quick run: the
# run only warns when a plot fails, so these check that each PNG the summary links is written.
# They need Debian's python3 with matplotlib (scripts/packages.txt); without it they are skipped.
# (calibration's reliability plot needs a fit, which a crash-free --quick run cannot give: its
# script is tested through `riskplan calibrate` in tests/calibration/tests.cmake.)
execute_process(COMMAND /usr/bin/python3 -c "import matplotlib"
                RESULT_VARIABLE _matplotlib_missing OUTPUT_QUIET ERROR_QUIET)
if(_matplotlib_missing)
  message(STATUS "python3-matplotlib not found: the experiment plot tests are skipped")
  return()
endif()
set(_pw ${CMAKE_CURRENT_BINARY_DIR}/cli_plots)
file(MAKE_DIRECTORY ${_pw})
foreach(_case IN ITEMS risk-bounds:risk_bounds altitude:altitude heuristics:heuristics_expanded
                      bidirectional:bidirectional_expanded strategies:strategies
                      visual:visual_top latency:latency
                      unknown-terrain:unknown_terrain)
  string(REPLACE ":" ";" _pair ${_case})
  list(GET _pair 0 _name)
  list(GET _pair 1 _png)
  riskplan_cli_test(experiment_${_name}_quick_run_draws_${_png}
    EXPECT success REGEX "wrote [^\n]*summary.md"
    OUT ${_pw}/${_name}/${_png}.png OUT_STATE created
    ARGS experiment ${_name} --quick --overwrite --no-progress --out ${_pw}/${_name})
  # A --quick flight experiment takes about a minute of CPU; on a shared 2-core machine its wall
  # time can pass the CLI tests' 120 s limit, which measures load, not behaviour.
  set_tests_properties(cli.experiment_${_name}_quick_run_draws_${_png} PROPERTIES TIMEOUT 600)
endforeach()
