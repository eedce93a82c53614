# riskplan::core — the vocabulary every module shares: cells and geometry (types.h), the voxel grid,
# contract checks that stay on in every build (check.h), statistics, the memory budget, and file
# I/O (io/: atomic writes, result folders, input files, MovingAI and .voxmap maps). Depends on the
# C++ standard library only.
add_library(riskplan_core
  check.cc
  memory_budget.cc
  statistics.cc
  types.cc
  voxel_grid.cc
  io/atomic_file.cc io/input_file.cc io/result_folder.cc io/temporaries.cc io/internal/text_file.cc io/map_file.cc io/movingai.cc io/voxel_map_file.cc
)
add_library(riskplan::core ALIAS riskplan_core)
set_target_properties(riskplan_core PROPERTIES EXPORT_NAME core OUTPUT_NAME riskplan_core)
riskplan_module_includes(riskplan_core core)
