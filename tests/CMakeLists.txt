# One GoogleTest executable per module; a test is any tests/<module>/*_test.cc file, picked up
# without editing this file. Shared helpers live in tests/support/.
include(GoogleTest)

function(riskplan_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  set(target riskplan_${module}_tests)
  add_executable(${target} ${sources})
  # Test programs compile at -O1 in the optimised configurations: they are instantiation-heavy
  # (every planner x every graph), -O1 takes about 0.6x the compile CPU of -O2/-O3 per file, and
  # their run time is a small part of a test run. The libraries and the CLI they test keep the
  # configuration's flags, and benchmarks (tests/benchmarks) are built as configured.
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  # tests/support/*.h, included as "tests/support/...".
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    RISKPLAN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    RISKPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${module})
endfunction()

riskplan_module_tests(planners riskplan::planners)
if(TARGET riskplan::maps)
  riskplan_module_tests(maps riskplan::maps)
endif()
if(TARGET riskplan::sim)
  riskplan_module_tests(sim riskplan::sim)
endif()
if(TARGET riskplan::calibration)
  riskplan_module_tests(calibration riskplan::calibration)
endif()
if(TARGET riskplan::experiments)
  riskplan_module_tests(experiments riskplan::experiments)
endif()

# Extra tests (CLI end-to-end, install consumer) register themselves here.
file(GLOB extra_cmake CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(f ${extra_cmake})
  include(${f})
endforeach()

if(RISKPLAN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
