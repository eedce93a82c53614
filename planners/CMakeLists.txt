add_library(riskplan_planners
  check.cc
  cost_model.cc
  dense_risk_map.cc
  heuristics.cc
  memory_budget.cc
  io/atomic_file.cc io/input_file.cc io/result_folder.cc io/temporaries.cc io/internal/text_file.cc io/map_file.cc io/movingai.cc io/voxel_map_file.cc
  moves.cc
  pipeline_options.cc
  planner_options.cc
  planner_registry.cc
  risk_model.cc
  search_summary.cc
  statistics.cc
  types.cc
  voxel_grid.cc
)
add_library(riskplan::planners ALIAS riskplan_planners)
set_target_properties(riskplan_planners PROPERTIES EXPORT_NAME planners OUTPUT_NAME riskplan_planners)
riskplan_module_includes(riskplan_planners planners)
