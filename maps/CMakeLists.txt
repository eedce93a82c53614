# riskplan::maps — occupancy and risk over octomap::OcTree, worlds, map file I/O, changed-cell
# sets. Depends on riskplan::planners, one way: planners never includes maps or OctoMap.
# riskplan::octomap and yaml-cpp come from cmake/RiskplanDependencies.cmake.
add_library(riskplan_maps
  conversions.cc
  internal/octree_blocks.cc
  octree_io.cc
  risk_octree.cc
  sensor_model.cc
)
add_library(riskplan::maps ALIAS riskplan_maps)
set_target_properties(riskplan_maps PROPERTIES EXPORT_NAME maps OUTPUT_NAME riskplan_maps)
target_include_directories(riskplan_maps PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/riskplan>)
target_compile_features(riskplan_maps PUBLIC cxx_std_20)
# OctoMap is public (RiskOcTree derives from octomap::OcTree); yaml-cpp only serves the world
# loader's .cc.
target_link_libraries(riskplan_maps
  PUBLIC riskplan::planners riskplan::octomap
  PRIVATE yaml-cpp)
