# riskplan::framework — the machinery every experiment runs on (framework/experiment.h): the
# experiment registry, parameters, self-describing CSV tables, shards and their merge, the
# summary report, claim statistics and verdicts, run information, the plot runner, shell words and
# repeated messages. Knows no experiment; depends on riskplan::core only.
add_library(riskplan_framework
  claim_statistics.cc
  experiment.cc
  experiment_merge.cc
  experiment_output.cc
  experiment_report.cc
  experiment_table.cc
  plot_runner.cc
  repeated_messages.cc
  run_info.cc
  shell_word.cc
  verdict.cc
)
add_library(riskplan::framework ALIAS riskplan_framework)
set_target_properties(riskplan_framework PROPERTIES
  EXPORT_NAME framework OUTPUT_NAME riskplan_framework)
riskplan_module_includes(riskplan_framework framework)
target_link_libraries(riskplan_framework PUBLIC riskplan::core)
# Where a riskplan run from the build tree finds the plot scripts and the bundled data
# (plot_runner.cc); an installed one finds them in <prefix>/share/riskplan.
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/plot_runner.cc APPEND PROPERTY
  COMPILE_DEFINITIONS RISKPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The version and git revision for the self-describing headers of every record (run_info.h); the
# revision is refreshed at every build (cmake/RiskplanRevision.cmake).
riskplan_uses_revision(riskplan_framework)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/run_info.cc APPEND PROPERTY COMPILE_DEFINITIONS
  RISKPLAN_VERSION="${PROJECT_VERSION}")
