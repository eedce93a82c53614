# cmake -P script behind install.InstalledCliRunsOutsideTheSourceTree (tests/install/tests.cmake).
# Installs the build tree into WORK_DIR/prefix (WORK_DIR is outside the source tree), then runs
# the installed riskplan from WORK_DIR/run: a fly with plots, `map render` and an experiment with
# plots, each of which needs the plot scripts installed under share/riskplan. Finally it removes
# one installed script and checks that `map render` names the installed path: the CLI finds its
# scripts next to itself, not in the source tree it was built from.
# Inputs: RISKPLAN_BINARY_DIR, WORK_DIR, CONFIG, PLOTS (ON when python3-matplotlib is there).
cmake_minimum_required(VERSION 3.22)

set(prefix ${WORK_DIR}/prefix)
set(run ${WORK_DIR}/run)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${run})
if(NOT CONFIG)
  set(CONFIG Release)
endif()

function(step name)
  message(STATUS "installed CLI: ${name}: ${ARGN}")
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${run} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed CLI: ${name} failed (${rc}):\n${out}\n${err}")
  endif()
  if(err MATCHES "plot[^\n]*(failed|not found)")
    message(FATAL_ERROR "installed CLI: ${name} drew no plot:\n${err}")
  endif()
endfunction()
function(expect_file path)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "installed CLI: ${path} was not written")
  endif()
endfunction()

execute_process(COMMAND ${CMAKE_COMMAND} --install ${RISKPLAN_BINARY_DIR} --prefix ${prefix}
                        --config ${CONFIG}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed CLI: cmake --install failed (${rc})")
endif()
set(cli ${prefix}/bin/riskplan)
foreach(f bin/riskplan share/riskplan/plots/plot_flight.py share/riskplan/plots/render_map.py
          share/riskplan/data/movingai/2d/arena.map share/riskplan/data/movingai/SOURCE.md)
  expect_file(${prefix}/${f})
endforeach()

# `navigate` on the bundled map, named relative to the installed data folder.
step("navigate" ${cli} navigate --map ${prefix}/share/riskplan/data/movingai/2d/arena.map
     --count 1 --out nav.csv)
expect_file(${run}/nav.csv)

if(PLOTS)
  step("fly with plots" ${cli} fly --world two-houses --goals 1 --seed 1 --camera-width 32
       --camera-height 24 --no-progress --out flight)
  expect_file(${run}/flight/trajectory.png)
  step("map render" ${cli} map render --map two-houses --out view.png)
  expect_file(${run}/view.png)
  step("experiment with plots" ${cli} experiment risk-bounds --quick --no-progress --out exp)
  expect_file(${run}/exp/summary.md)
  file(GLOB pngs ${run}/exp/*.png)
  if(NOT pngs)
    message(FATAL_ERROR "installed CLI: the experiment drew no plot in ${run}/exp")
  endif()
endif()

# Without its installed script, `map render` names the path it looked in.
file(REMOVE ${prefix}/share/riskplan/plots/render_map.py)
execute_process(COMMAND ${cli} map render --map two-houses --out view2.png WORKING_DIRECTORY ${run}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "share/riskplan/plots/render_map.py not found")
  message(FATAL_ERROR "installed CLI: map render without its script: exit ${rc}, '${err}'")
endif()
message(STATUS "installed CLI: ok")
