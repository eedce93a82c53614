# Google Benchmark programs: every tests/benchmarks/<module>_*_benchmark.cc is one executable,
# linked against that module. Build them in Release and run them by hand or from the README.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cc)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^[a-z]+" module ${name})
  if(NOT TARGET riskplan::${module})
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE riskplan::${module} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/*.h
  target_compile_definitions(${name} PRIVATE
    RISKPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    RISKPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
