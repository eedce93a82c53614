# riskplan::maps — occupancy and risk over octomap::OcTree, worlds, map file I/O, changed-cell
# sets. Depends on riskplan::planners (one way: planners never includes maps or OctoMap).
#
# OctoMap: cmake/RiskplanDependencies.cmake provides riskplan::octomap; until it does (or when this
# module is configured on its own) fall back to Debian's liboctomap-dev config package.
if(NOT TARGET riskplan::octomap)
  find_package(octomap QUIET)
  if(NOT octomap_FOUND)
    message(FATAL_ERROR "riskplan::maps needs OctoMap: install the Debian package 'liboctomap-dev'")
  endif()
  add_library(riskplan_maps_octomap INTERFACE)
  target_link_libraries(riskplan_maps_octomap INTERFACE ${OCTOMAP_LIBRARIES})
  target_include_directories(riskplan_maps_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
  set(riskplan_maps_octomap_target riskplan_maps_octomap)
else()
  set(riskplan_maps_octomap_target riskplan::octomap)
endif()

# yaml-cpp (Debian libyaml-cpp-dev, target yaml-cpp): only the world loader uses it, privately.
if(TARGET riskplan::yaml-cpp)
  set(riskplan_maps_yaml_target riskplan::yaml-cpp)
else()
  if(NOT TARGET yaml-cpp)
    find_package(yaml-cpp QUIET)
    if(NOT yaml-cpp_FOUND)
      message(FATAL_ERROR "riskplan::maps needs yaml-cpp: install the Debian package 'libyaml-cpp-dev'")
    endif()
  endif()
  set(riskplan_maps_yaml_target yaml-cpp)
endif()

add_library(riskplan_maps
  risk_octree.cc
  sensor_model.cc
)
add_library(riskplan::maps ALIAS riskplan_maps)
set_target_properties(riskplan_maps PROPERTIES EXPORT_NAME maps OUTPUT_NAME riskplan_maps)
target_include_directories(riskplan_maps PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/riskplan>)
target_compile_features(riskplan_maps PUBLIC cxx_std_20)
target_link_libraries(riskplan_maps
  PUBLIC riskplan::planners ${riskplan_maps_octomap_target}
  PRIVATE ${riskplan_maps_yaml_target})
