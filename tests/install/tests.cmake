# The installed package works for an outside project: `cmake --install` this build tree into a
# prefix inside the build folder, then configure, build and run tests/install/consumer against it
# (find_package(riskplan) only through CMAKE_PREFIX_PATH = that prefix).
#
# Under RISKPLAN_SANITIZE the installed static libraries are instrumented, so the consumer is
# compiled and linked with the same sanitizer flags (and runs under the same ASAN_OPTIONS);
# skipping it there would leave the sanitized CI build without a check that the package links.
if(RISKPLAN_SANITIZE)
  string(JOIN " " _riskplan_consumer_cxx_flags ${RISKPLAN_SANITIZER_COMPILE_FLAGS})
  string(JOIN " " _riskplan_consumer_link_flags ${RISKPLAN_SANITIZER_LINK_FLAGS})
else()
  set(_riskplan_consumer_cxx_flags "")
  set(_riskplan_consumer_link_flags "")
endif()
add_test(NAME install.ConsumerFindsPackageAndPlans
  COMMAND ${CMAKE_COMMAND}
    -DRISKPLAN_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_LIST_DIR}/consumer
    -DCONFIG=$<CONFIG>
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    "-DCXX_FLAGS=${_riskplan_consumer_cxx_flags}"
    "-DLINK_FLAGS=${_riskplan_consumer_link_flags}"
    -P ${CMAKE_CURRENT_LIST_DIR}/run_consumer.cmake)
set_tests_properties(install.ConsumerFindsPackageAndPlans PROPERTIES LABELS install TIMEOUT 600)
unset(_riskplan_consumer_cxx_flags)
unset(_riskplan_consumer_link_flags)

# The installed CLI runs from a folder outside the source tree and finds its plot scripts and
# bundled data under <prefix>/share/riskplan (tests/install/run_installed_cli.cmake).
if(TARGET riskplan)
  execute_process(COMMAND /usr/bin/python3 -c "import matplotlib"
                  RESULT_VARIABLE _riskplan_no_matplotlib OUTPUT_QUIET ERROR_QUIET)
  if(_riskplan_no_matplotlib)
    set(_riskplan_plots OFF)
  else()
    set(_riskplan_plots ON)
  endif()
  string(MD5 _riskplan_build_hash "${PROJECT_BINARY_DIR}")
  add_test(NAME install.InstalledCliRunsOutsideTheSourceTree
    COMMAND ${CMAKE_COMMAND}
      -DRISKPLAN_BINARY_DIR=${PROJECT_BINARY_DIR}
      -DWORK_DIR=/tmp/riskplan-installed-cli-${_riskplan_build_hash}
      -DCONFIG=$<CONFIG>
      -DPLOTS=${_riskplan_plots}
      -P ${CMAKE_CURRENT_LIST_DIR}/run_installed_cli.cmake)
  set_tests_properties(install.InstalledCliRunsOutsideTheSourceTree PROPERTIES
    LABELS install TIMEOUT 900)
  unset(_riskplan_plots)
  unset(_riskplan_no_matplotlib)
  unset(_riskplan_build_hash)
endif()
