# The fuzz corpus replay (fuzz/README.md): every fuzz target's entry point, built with
# fuzz/replay_main.cc instead of libFuzzer, runs each input of its checked-in corpus
# fuzz/corpus/NAME/ once. Any compiler builds it, so the sanitized CI build replays the corpora
# under ASan and UBSan as ordinary tests; a crash, report or trap fails the test.
include(${PROJECT_SOURCE_DIR}/fuzz/targets.cmake)
foreach(entry ${riskplan_fuzzers})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 module)
  if(NOT TARGET riskplan::${module})
    continue()
  endif()
  add_executable(${name}_replay ${PROJECT_SOURCE_DIR}/fuzz/${name}_fuzzer.cc
                                ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cc)
  # fuzz/fuzz_input.h sets the memory budget (riskplan::core).
  target_link_libraries(${name}_replay PRIVATE riskplan::${module} riskplan::core)
  target_include_directories(${name}_replay PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${name}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                  ${PROJECT_BINARY_DIR}/fuzz-replay)
  add_test(NAME fuzz.${name}_corpus_replays_cleanly
           COMMAND ${name}_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/${name})
  set_tests_properties(fuzz.${name}_corpus_replays_cleanly PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
