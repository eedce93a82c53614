# `riskplan plan` on OctoMap files and worlds, in metres (cli/plan_octomap.cc);
# included by tests/cli/tests.cmake, which defines riskplan_cli_test and the folders.

# A flight's map.bt, from the flight's start to the goal it reached (plan_flight_map_test.py, plain
# Python 3: Debian's when there is one).
if(EXISTS /usr/bin/python3)
  set(_riskplan_test_python /usr/bin/python3)
else()
  set(_riskplan_test_python python3)
endif()
add_test(NAME cli.plan_on_a_flights_map_bt_from_its_start_to_a_reached_goal
         COMMAND ${_riskplan_test_python} ${CMAKE_CURRENT_LIST_DIR}/plan_flight_map_test.py
                 $<TARGET_FILE:riskplan> ${RISKPLAN_CLI_WORK}/plan_flight_map)
set_tests_properties(cli.plan_on_a_flights_map_bt_from_its_start_to_a_reached_goal
                     PROPERTIES LABELS cli TIMEOUT 300)

riskplan_cli_test(plan_on_a_world_in_metres_writes_waypoints
  EXPECT success REGEX "world two-houses, [0-9]+ x [0-9]+ x [0-9]+ cells of 0.5 m.*status solved"
  OUT ${_w}/world_waypoints.csv OUT_STATE created
  ARGS plan --map two-houses --cell-size 0.5 --start-m 2,2,1.2 --goal-m 30,25,3
       --waypoints ${_w}/world_waypoints.csv)
riskplan_cli_test(plan_start_in_metres_outside_the_map_names_the_bounds
  EXPECT 2 REGEX "--goal-m 500,2,1 is outside the map \\(x 0 to [0-9.]+, y 0 to [0-9.]+, z 0 to [0-9.]+ m\\)"
  OUT ${_w}/outside_waypoints.csv OUT_STATE absent
  ARGS plan --map two-houses --start-m 2,2,1 --goal-m 500,2,1 --waypoints ${_w}/outside_waypoints.csv)
riskplan_cli_test(plan_start_given_twice_is_refused
  EXPECT 2 REGEX "--start and --start-m both give the start; give one of them"
  ARGS plan --map two-houses --start 1,1,1 --start-m 2,2,1 --goal-m 5,5,1)
riskplan_cli_test(plan_without_a_goal_names_both_forms
  EXPECT 2 REGEX "--goal \\(a cell\\) or --goal-m \\(metres\\) is required"
  ARGS plan --map two-houses --start-m 2,2,1)
riskplan_cli_test(plan_nan_metres_are_refused
  EXPECT 2 REGEX "--start-m 'nan,2,1': 'nan' is not a finite number of metres"
  ARGS plan --map two-houses --start-m nan,2,1 --goal-m 5,5,1)
riskplan_cli_test(plan_cell_size_on_a_movingai_map_is_refused
  EXPECT 2 REGEX "--cell-size: .*arena.map: cell_size_in_meters = 2: a movingai-2d map's cells are the planning cells"
  ARGS plan --map ${_m}/2d/arena.map --start 1,11 --goal 1,12 --cell-size 2)
riskplan_cli_test(plan_unknown_risk_preset_lists_the_valid_ones
  EXPECT 2 REGEX "--risk-preset: unknown risk preset 'safe' \\(valid: occupancy"
  ARGS plan --map ${_m}/2d/arena.map --start 1,11 --goal 1,12 --risk-preset safe)
riskplan_cli_test(plan_unknown_map_name_says_what_is_accepted
  EXPECT 2 REGEX "nowhere: no such map file; unknown built-in world 'nowhere' \\(valid: default, two-houses\\)"
  ARGS plan --map nowhere --start-m 1,1,1 --goal-m 2,2,1)
riskplan_cli_test(plan_not_a_map_file_names_the_accepted_kinds
  EXPECT 2 REGEX "not a map file.*OctoMap files start with '# Octomap OcTree'"
  ARGS plan --map ${CMAKE_CURRENT_LIST_DIR}/plan_octomap_tests.cmake --start 1,1 --goal 2,2)
