# riskplan::experiments: the programs behind the command line (experiments/README.md), and the
# `riskplan` executable itself (experiments/cli/). Library sources are the experiments/*.cc files
# and the executable's are experiments/cli/*.cc, both picked up by glob, so adding an experiment
# or a subcommand (cli/<name>_command.cc + one Register line in cli/main.cc) touches no CMake file.

file(GLOB riskplan_experiments_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(riskplan_experiments ${riskplan_experiments_sources})
add_library(riskplan::experiments ALIAS riskplan_experiments)
set_target_properties(riskplan_experiments PROPERTIES
  EXPORT_NAME experiments OUTPUT_NAME riskplan_experiments)
riskplan_module_includes(riskplan_experiments experiments)
# The experiments use every module below them (experiment_list.h); CLI11 stays in the CLI.
target_link_libraries(riskplan_experiments PUBLIC riskplan::planners)
foreach(dependency maps sim calibration)
  if(TARGET riskplan::${dependency})
    target_link_libraries(riskplan_experiments PUBLIC riskplan::${dependency})
  endif()
endforeach()
# Where a riskplan run from the build tree finds the plot scripts and the bundled data
# (plot_runner.cc); an installed one finds them in <prefix>/share/riskplan.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/plot_runner.cc APPEND PROPERTY
  COMPILE_DEFINITIONS RISKPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The version and git revision for the self-describing headers of every record
# (experiments/run_info.h); the revision is refreshed at every build (cmake/RiskplanRevision.cmake).
riskplan_uses_revision(riskplan_experiments)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/run_info.cc APPEND PROPERTY COMPILE_DEFINITIONS
  RISKPLAN_VERSION="${PROJECT_VERSION}")

# build/bin/riskplan (CMAKE_RUNTIME_OUTPUT_DIRECTORY is set at the top level).
file(GLOB riskplan_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(riskplan ${riskplan_cli_sources})
target_link_libraries(riskplan PRIVATE riskplan::experiments riskplan::planners CLI11::CLI11)
if(TARGET riskplan::maps)
  target_link_libraries(riskplan PRIVATE riskplan::maps)
endif()
# riskplan fly (cli/fly_command.cc).
if(TARGET riskplan::sim)
  target_link_libraries(riskplan PRIVATE riskplan::sim)
endif()
# riskplan calibrate (cli/calibrate_command.cc).
if(TARGET riskplan::calibration)
  target_link_libraries(riskplan PRIVATE riskplan::calibration)
endif()
