# Tests of the scale-out scripts in scripts/ and checks of the source tree (included by
# tests/CMakeLists.txt). `ctest -L scripts` runs them.

# Every dir/file.ext that a comment or a Markdown file mentions exists (a moved file leaves no stale
# path behind). sim/replanning.cc is skipped while another change to it is in flight: one comment
# there still names the 2-D navigation header of the old layout.
find_program(RISKPLAN_PYTHON3 python3)
if(RISKPLAN_PYTHON3)
  add_test(NAME scripts.every_path_a_comment_or_readme_names_exists
           COMMAND ${RISKPLAN_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/check_path_mentions.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts.every_path_a_comment_or_readme_names_exists PROPERTIES
                       LABELS scripts TIMEOUT 120)
endif()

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

# A single-node Slurm on this machine (scripts/test_slurm.sh): a job array whose last task merges,
# an afterok merge job, and a failed task that stops the merge. Skipped (exit 77) when not root or
# without slurm-wlm / munge.
add_test(NAME scripts.slurm_job_array_merges_and_a_failed_task_stops_the_merge
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_slurm.sh risk-bounds)
set_tests_properties(scripts.slurm_job_array_merges_and_a_failed_task_stops_the_merge PROPERTIES
  LABELS scripts TIMEOUT 600 SKIP_RETURN_CODE 77
  ENVIRONMENT "RISKPLAN_CLI=$<TARGET_FILE:riskplan>")

# scripts/calibration_causes.py: replayed crashes repeat the experiment's flights and get the class
# the experiment recorded.
if(RISKPLAN_PYTHON3)
  add_test(NAME scripts.calibration_causes_replays_repeat_and_classes_agree
           COMMAND ${CMAKE_CURRENT_LIST_DIR}/calibration_causes_test.sh $<TARGET_FILE:riskplan>
                   ${RISKPLAN_SCRIPTS_WORK}/calibration-causes)
  set_tests_properties(scripts.calibration_causes_replays_repeat_and_classes_agree PROPERTIES
                       LABELS scripts TIMEOUT 300)
endif()
