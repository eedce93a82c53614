# End-to-end tests of build/bin/riskplan (included by tests/CMakeLists.txt). Each test runs the
# binary through tests/cli/run_cli.cmake, which checks the exit status, the message and what is
# left on disk: a failed run must leave no output file, no temporary, and an existing file
# untouched. `ctest -L cli` runs just these.
if(NOT TARGET riskplan)
  return()
endif()

set(RISKPLAN_CLI_DRIVER ${CMAKE_CURRENT_LIST_DIR}/run_cli.cmake)
set(RISKPLAN_CLI_DATA ${CMAKE_CURRENT_LIST_DIR}/../data)
set(RISKPLAN_CLI_WORK ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${RISKPLAN_CLI_WORK})

# riskplan_cli_test(<name> EXPECT success|failure|<code> [REGEX <re>] [OUT <file>
#                   OUT_STATE created|absent|unchanged] [CSV_ROWS <n>] ARGS <riskplan args...>)
function(riskplan_cli_test name)
  cmake_parse_arguments(T "" "EXPECT;REGEX;OUT;OUT_STATE;CSV_ROWS" "ARGS" ${ARGN})
  string(JOIN "@@" joined ${T_ARGS})
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCLI=$<TARGET_FILE:riskplan>" "-DARGS=${joined}"
                   "-DEXPECT=${T_EXPECT}" "-DREGEX=${T_REGEX}" "-DOUT=${T_OUT}"
                   "-DOUT_STATE=${T_OUT_STATE}" "-DCSV_ROWS=${T_CSV_ROWS}"
                   -P ${RISKPLAN_CLI_DRIVER})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

set(_m ${RISKPLAN_CLI_DATA}/movingai)
set(_d ${RISKPLAN_CLI_DATA}/cli)
set(_w ${RISKPLAN_CLI_WORK})
set(_valid_planners "dijkstra, astar, weighted-astar, greedy, bidirectional, safest, staged")

# --- scenarios -------------------------------------------------------------------------------
riskplan_cli_test(scenarios_arena_matches_the_published_optima
  EXPECT success
  REGEX "solved 160/160, max \\|cost - optimal\\| [0-9.e-]+, within printed precision 160/160.*, 0 re-openings"
  OUT ${_w}/arena.csv OUT_STATE created CSV_ROWS 160
  ARGS scenarios --map ${_m}/2d/arena.map --scen ${_m}/2d/arena.map.scen --out ${_w}/arena.csv --check)
riskplan_cli_test(scenarios_3d_defaults_to_26_connectivity
  EXPECT success
  REGEX "solved 40/40, max \\|cost - optimal\\| [0-9.e-]+, within printed precision 40/40"
  OUT ${_w}/simple.csv OUT_STATE created CSV_ROWS 40
  ARGS scenarios --map ${_m}/3d/Simple.3dmap --scen ${_m}/3d/Simple.3dmap.3dscen --limit 40 --out ${_w}/simple.csv --check)
riskplan_cli_test(scenarios_unknown_planner_lists_the_valid_names
  EXPECT failure
  REGEX "--planner: unknown planner 'fastest' \\(valid: ${_valid_planners}\\)"
  OUT ${_w}/unknown_planner.csv OUT_STATE absent
  ARGS scenarios --map ${_m}/2d/arena.map --scen ${_m}/2d/arena.map.scen --planner fastest --out ${_w}/unknown_planner.csv)
riskplan_cli_test(scenarios_map_with_a_short_row_names_file_and_line
  EXPECT 2 REGEX "short_row.map:6: map row 1 has 2 characters, expected width 4"
  OUT ${_w}/short_row.csv OUT_STATE unchanged
  ARGS scenarios --map ${_d}/short_row.map --scen ${_m}/2d/arena.map.scen --out ${_w}/short_row.csv)
riskplan_cli_test(scenarios_truncated_map_names_file_and_line
  EXPECT 2 REGEX "truncated.map:7: file ends after 2 of 4 map rows"
  OUT ${_w}/truncated.csv OUT_STATE absent
  ARGS scenarios --map ${_d}/truncated.map --scen ${_m}/2d/arena.map.scen --out ${_w}/truncated.csv)
riskplan_cli_test(scenarios_bad_map_character_names_file_line_and_column
  EXPECT 2 REGEX "bad_character.map:6: bad character 'x' at column 2"
  ARGS scenarios --map ${_d}/bad_character.map --scen ${_m}/2d/arena.map.scen)
riskplan_cli_test(scenarios_non_numeric_optimal_names_file_and_line
  EXPECT 2 REGEX "bad_number.map.scen:2: optimal cost 'one' is not a number"
  OUT ${_w}/bad_number.csv OUT_STATE absent
  ARGS scenarios --map ${_m}/2d/arena.map --scen ${_d}/bad_number.map.scen --out ${_w}/bad_number.csv)
riskplan_cli_test(scenarios_missing_map_file_is_named
  EXPECT 2 REGEX "no-such.map: cannot open: No such file or directory"
  OUT ${_w}/missing.csv OUT_STATE absent
  ARGS scenarios --map ${_w}/no-such.map --scen ${_m}/2d/arena.map.scen --out ${_w}/missing.csv)
riskplan_cli_test(scenarios_for_another_map_are_rejected_with_their_line
  EXPECT 2 REGEX "arena.map.scen:2: the scenario is for a 49 x 49 map, but the map is 194 x 194"
  ARGS scenarios --map ${_m}/2d/lak303d.map --scen ${_m}/2d/arena.map.scen)
riskplan_cli_test(scenarios_2d_rejects_3d_connectivity
  EXPECT 2 REGEX "--connectivity 26: 2-D maps are searched 8-connected"
  ARGS scenarios --map ${_m}/2d/arena.map --scen ${_m}/2d/arena.map.scen --connectivity 26)
riskplan_cli_test(scenarios_unwritable_output_is_reported
  EXPECT 2 REGEX "no-such-dir/out.csv: cannot create"
  ARGS scenarios --map ${_m}/2d/arena.map --scen ${_m}/2d/arena.map.scen --out ${_w}/no-such-dir/out.csv)

# --- plan ------------------------------------------------------------------------------------
riskplan_cli_test(plan_solves_a_2d_query_and_writes_the_path
  EXPECT success REGEX "status solved, cost 1 \\(exact\\), 2 cells"
  OUT ${_w}/path.csv OUT_STATE created
  ARGS plan --map ${_m}/2d/arena.map --start 1,11 --goal 1,12 --out ${_w}/path.csv)
riskplan_cli_test(plan_pose_graph_with_the_reference_cost_model
  EXPECT success REGEX "graph pose.*status solved.*cost breakdown: total"
  ARGS plan --map ${_m}/3d/Simple.3dmap --graph pose --cost reference --p-n 0.05
       --height-prior reference --start 56,76,52 --goal 48,85,45)
riskplan_cli_test(plan_reads_the_riskplan_voxel_map_format
  EXPECT success REGEX "voxmap, 4 x 3 x 2 cells of 0.5 m.*status solved"
  ARGS plan --map ${_d}/small.voxmap --start 0,0,0 --goal 3,2,1 --lambda 10 --height-prior thesis)
riskplan_cli_test(plan_blocked_start_fails_with_its_status
  EXPECT 1 REGEX "invalid-start: start \\(0, 0, 0\\) is blocked"
  OUT ${_w}/blocked.csv OUT_STATE absent
  ARGS plan --map ${_m}/2d/arena.map --start 0,0 --goal 1,12 --out ${_w}/blocked.csv)
riskplan_cli_test(plan_start_outside_the_map_fails_with_its_status
  EXPECT 1 REGEX "invalid-start: start \\(60, 1, 0\\) is outside the map"
  ARGS plan --map ${_m}/2d/arena.map --start 60,1 --goal 1,12)
riskplan_cli_test(plan_negative_cost_names_the_flag_and_field
  EXPECT 2 REGEX "--c-h: horizontal_cost_per_meter = -1 must be finite and >= 0"
  ARGS plan --map ${_m}/2d/arena.map --start 1,11 --goal 1,12 --c-h -1)
riskplan_cli_test(plan_nan_lambda_names_the_flag_and_field
  EXPECT 2 REGEX "--lambda: risk_weight = nan must be finite and >= 0"
  ARGS plan --map ${_m}/2d/arena.map --start 1,11 --goal 1,12 --lambda nan)
riskplan_cli_test(plan_alpha_below_one_names_the_flag
  EXPECT 2 REGEX "--alpha: heuristic_weight \\(alpha\\) = 0.5 must be finite and >= 1"
  ARGS plan --map ${_m}/2d/arena.map --start 1,11 --goal 1,12 --planner weighted-astar --alpha 0.5)
riskplan_cli_test(plan_malformed_cell_names_the_flag
  EXPECT failure REGEX "--start: '1,a' is not a cell: expected x,y,z"
  ARGS plan --map ${_m}/2d/arena.map --start 1,a --goal 1,12)
riskplan_cli_test(plan_unknown_graph_is_rejected
  EXPECT failure REGEX "--graph: .*hex"
  ARGS plan --map ${_m}/2d/arena.map --start 1,11 --goal 1,12 --graph hex)

# --- help ------------------------------------------------------------------------------------
riskplan_cli_test(help_lists_the_subcommands
  EXPECT success REGEX "scenarios.*plan"
  ARGS --help)
riskplan_cli_test(scenarios_help_lists_planners_and_defaults
  EXPECT success REGEX "--planner TEXT:\\{${_valid_planners}\\}.*astar.*--connectivity.*--limit"
  ARGS scenarios --help)
riskplan_cli_test(plan_help_lists_units_and_presets
  EXPECT success REGEX "--c-h.*metre.*--lambda.*--height-prior.*thesis"
  ARGS plan --help)

# --- experiment ------------------------------------------------------------------------------
riskplan_cli_test(experiment_list_names_every_experiment_with_a_line
  EXPECT success REGEX "selftest +the framework's own check"
  ARGS experiment list)
riskplan_cli_test(experiment_help_lists_the_parameters_with_defaults
  EXPECT success REGEX "--shard.*--samples INT=1000 +uniform samples per run"
  ARGS experiment selftest --help)
riskplan_cli_test(experiment_quick_run_writes_tables_and_summary
  EXPECT success REGEX "wrote [^\n]*samples.csv.*wrote [^\n]*summary.md"
  OUT ${_w}/experiment_selftest/summary.md OUT_STATE created
  ARGS experiment selftest --quick --seed 3 --overwrite --no-progress --out ${_w}/experiment_selftest)
riskplan_cli_test(experiment_shard_out_of_range_is_refused
  EXPECT 2 REGEX "--shard i/N needs 0 <= i < N \\(got 3/2\\)"
  OUT ${_w}/experiment_bad_shard/samples.csv OUT_STATE absent
  ARGS experiment selftest --quick --shard 3/2 --out ${_w}/experiment_bad_shard)
riskplan_cli_test(experiment_bad_parameter_names_it
  EXPECT 2 REGEX "--samples: 'many' is not an integer"
  ARGS experiment selftest --quick --samples many --out ${_w}/experiment_bad_parameter)
file(MAKE_DIRECTORY ${_w}/experiment_keep)
# A result folder riskplan wrote (it holds the marker): replaced only with --overwrite.
file(WRITE ${_w}/experiment_keep/.riskplan-results "riskplan result folder\n")
riskplan_cli_test(experiment_refuses_to_replace_saved_results
  EXPECT 2 REGEX "already holds results.*--overwrite"
  OUT ${_w}/experiment_keep/samples.csv OUT_STATE unchanged
  ARGS experiment selftest --quick --out ${_w}/experiment_keep)
riskplan_cli_test(experiment_merge_of_a_lone_shard_says_which_are_missing
  EXPECT 2 REGEX "shards 1 of 2 are missing"
  ARGS experiment merge ${_d}/experiment_shard0 --out ${_w}/experiment_merge_incomplete)

# --- product voice ---------------------------------------------------------------------------
add_test(NAME cli.help_and_experiment_list_speak_of_the_product
         COMMAND ${CMAKE_COMMAND} "-DCLI=$<TARGET_FILE:riskplan>" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 -P ${CMAKE_CURRENT_LIST_DIR}/product_voice.cmake)
set_tests_properties(cli.help_and_experiment_list_speak_of_the_product PROPERTIES LABELS cli
                     TIMEOUT 120)

# plan on OctoMap files and worlds, in metres.
include(${CMAKE_CURRENT_LIST_DIR}/plan_octomap_tests.cmake)
# --- never destroy, never half-write (tests/cli/reliability.sh, one case per test) --------------
foreach(case
    overwrite_refuses_the_working_folder
    overwrite_refuses_root_and_home
    overwrite_keeps_a_folder_riskplan_did_not_write
    overwrite_refuses_a_plain_file_and_a_symlink
    overwrite_replaces_a_result_folder_whole
    fly_keeps_an_unrelated_tmp_folder
    writers_never_replace_a_fifo_device_or_symlink
    outputs_that_are_inputs_are_refused
    a_killed_run_leaves_the_old_set_and_no_temporary
    a_killed_flight_leaves_no_temporary_log
    flag_errors_leave_no_output_folder
    a_failed_write_to_standard_output_is_an_error
    calibrate_quotes_paths_with_a_quote_for_the_plot
    merge_refuses_shards_that_do_not_hold_their_own_runs
    experiment_names_an_unknown_experiment
    calibrate_malformed_lines_are_errors_unless_skipped
    sizes_from_files_and_flags_are_checked_against_the_memory_budget
    unbounded_values_are_refused_with_their_bound
    a_flight_blown_out_of_the_world_ends_as_left_world
    numeric_input_errors_name_the_field_and_never_print_309_digits
    binary_input_is_not_echoed_to_the_terminal)
  add_test(NAME cli.reliability.${case}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/reliability.sh ${case} $<TARGET_FILE:riskplan>
                   ${RISKPLAN_CLI_WORK}/reliability/${case} ${RISKPLAN_CLI_DATA})
  set_tests_properties(cli.reliability.${case} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()
