# riskplan::maps — occupancy and risk over octomap::OcTree, worlds, map file I/O, changed-cell
# sets. Depends on riskplan::planners, one way: planners never includes maps or OctoMap.
# riskplan::octomap and yaml-cpp come from cmake/RiskplanDependencies.cmake.

# Built-in worlds: maps/worlds/*.yaml compiled in as string literals, regenerated when they change.
file(GLOB riskplan_world_files ${CMAKE_CURRENT_SOURCE_DIR}/worlds/*.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${riskplan_world_files})
set(RISKPLAN_BUILTIN_WORLDS "")
foreach(world_file ${riskplan_world_files})
  get_filename_component(world_name ${world_file} NAME_WE)
  file(READ ${world_file} world_text)
  string(APPEND RISKPLAN_BUILTIN_WORLDS
    "      {\"${world_name}\", \"maps/worlds/${world_name}.yaml\", R\"riskplan_world(${world_text})riskplan_world\"},\n")
endforeach()
configure_file(internal/builtin_worlds.cc.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_worlds.cc @ONLY)

add_library(riskplan_maps
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_worlds.cc
  conversions.cc
  internal/octree_blocks.cc
  map_statistics.cc
  octree_io.cc
  planning_input.cc
  risk_octree.cc
  sensor_model.cc
  voxelise.cc
  world_file.cc
  world_geometry.cc
)
add_library(riskplan::maps ALIAS riskplan_maps)
set_target_properties(riskplan_maps PROPERTIES EXPORT_NAME maps OUTPUT_NAME riskplan_maps)
riskplan_module_includes(riskplan_maps maps)
# OctoMap is public (RiskOcTree derives from octomap::OcTree); yaml-cpp only serves the world
# loader's .cc.
target_link_libraries(riskplan_maps
  PUBLIC riskplan::planners riskplan::octomap
  PRIVATE yaml-cpp)
