# riskplan::experiments: the experiments behind `riskplan experiment` (experiments/README.md),
# one <name>_experiment.cc each, on the framework in framework/. Sources are picked up by glob, so
# adding an experiment touches no CMake file.
file(GLOB riskplan_experiments_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(riskplan_experiments ${riskplan_experiments_sources})
add_library(riskplan::experiments ALIAS riskplan_experiments)
set_target_properties(riskplan_experiments PROPERTIES
  EXPORT_NAME experiments OUTPUT_NAME riskplan_experiments)
riskplan_module_includes(riskplan_experiments experiments)
# The experiments use every module below them (experiment_list.h); CLI11 stays in the CLI.
target_link_libraries(riskplan_experiments PUBLIC riskplan::framework riskplan::planners)
foreach(dependency maps sim navigation calibration)
  if(TARGET riskplan::${dependency})
    target_link_libraries(riskplan_experiments PUBLIC riskplan::${dependency})
  endif()
endforeach()
