# Tests of the scale-out scripts in scripts/ (included by tests/CMakeLists.txt). `ctest -L scripts`
# runs them.
if(NOT TARGET riskplan)
  return()
endif()

set(RISKPLAN_SCRIPTS_WORK ${CMAKE_CURRENT_BINARY_DIR}/scripts)
file(MAKE_DIRECTORY ${RISKPLAN_SCRIPTS_WORK})

# Three shards through GNU parallel, merged, against one unsharded run with the same seed.
add_test(NAME scripts.experiments_parallel_three_shards_merge_to_the_unsharded_tables
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/experiments_parallel_test.sh $<TARGET_FILE:riskplan>
                 ${RISKPLAN_SCRIPTS_WORK}/parallel risk-bounds --runs 6 --seed 3)
set_tests_properties(scripts.experiments_parallel_three_shards_merge_to_the_unsharded_tables
                     PROPERTIES LABELS scripts TIMEOUT 300)
