# libFuzzer targets, one per input format (fuzz/README.md). Built when RISKPLAN_BUILD_FUZZERS is
# on, which needs clang; scripts/fuzz.sh configures build-fuzz/ with clang-14, the libraries
# instrumented for coverage (-fsanitize=fuzzer-no-link) and ASan + UBSan.
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
foreach(entry ${riskplan_fuzzers})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 module)
  set(library riskplan::${module})
  if(NOT TARGET ${library})
    continue()
  endif()
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  # fuzz_input.h sets the memory budget (riskplan::core).
  target_link_libraries(${name}_fuzzer PRIVATE ${library} riskplan::core)
  target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined
                                                -fno-sanitize-recover=undefined)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(${name}_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
