add_library(riskplan_planners
  cost_model.cc
  dense_risk_map.cc
  heuristics.cc
  moves.cc
  pipeline_options.cc
  planner_options.cc
  planner_registry.cc
  risk_model.cc
  search_summary.cc
)
add_library(riskplan::planners ALIAS riskplan_planners)
set_target_properties(riskplan_planners PROPERTIES EXPORT_NAME planners OUTPUT_NAME riskplan_planners)
riskplan_module_includes(riskplan_planners planners)
target_link_libraries(riskplan_planners PUBLIC riskplan::core)
