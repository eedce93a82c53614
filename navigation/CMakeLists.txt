# riskplan::navigation — agents that navigate unknown terrain: the 2-D agent on a MovingAI map
# (navigation_2d.h, header only: it runs on any graph of planners/) and the 3-D agent in a world
# with a depth sensor and the maps/ sensor model (navigation_3d.h). Depends on planners, maps and
# sim (one way).
add_library(riskplan_navigation
  navigation_3d.cc
  navigation_3d_world.cc
)
add_library(riskplan::navigation ALIAS riskplan_navigation)
set_target_properties(riskplan_navigation PROPERTIES
  EXPORT_NAME navigation OUTPUT_NAME riskplan_navigation)
riskplan_module_includes(riskplan_navigation navigation)
target_link_libraries(riskplan_navigation PUBLIC riskplan::planners riskplan::maps riskplan::sim)
