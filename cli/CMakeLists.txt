# The `riskplan` executable (build/bin/riskplan; CMAKE_RUNTIME_OUTPUT_DIRECTORY is set at the top
# level): one <name>_command.cc per subcommand, picked up by glob, plus one Register line in
# main.cc. It parses the command line (CLI11) and calls the modules; the work is done there.
file(GLOB riskplan_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(riskplan ${riskplan_cli_sources})
riskplan_module_includes(riskplan cli)
target_link_libraries(riskplan PRIVATE riskplan::experiments riskplan::framework
                                       riskplan::planners CLI11::CLI11)
# riskplan map, fly, navigate, calibrate (map_command.cc, fly_command.cc, navigate_3d.cc,
# calibrate_command.cc).
foreach(dependency maps sim navigation calibration)
  if(TARGET riskplan::${dependency})
    target_link_libraries(riskplan PRIVATE riskplan::${dependency})
  endif()
endforeach()
