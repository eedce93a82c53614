// riskplan navigate --world: the 3-D half of navigate_command.cc (navigation/navigation_3d.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace riskplan::cli {

struct Navigate3DArgs {
  std::string world;                  // built-in name or .yaml
  std::vector<std::string> planners;  // empty: astar, dstar-lite, staged, anytime-dstar
  int problems = 3;
  std::uint64_t seed = 1;
  std::string start, goal;          // "x,y,z" metres; both or neither (then seeded random problems)
  double altitude_in_meters = 2.0;  // the mission's goal layer (see navigate_command.cc)
  double min_distance_in_meters = 40.0;
  std::int64_t max_moves = 1000;
  bool verify = false;
  bool own_agents = false;
  bool defer_changes = true;  // --deferred-changes on|off
  double octomap_resolution = 1.0;
  double truth_resolution = 0.25;
  // The flights' camera (sim::DepthCameraOptions): range, pixels, horizontal field of view.
  double sensor_range = 10.0;
  int sensor_width = 64, sensor_height = 48;
  double fov_h = 90.0;
  std::string out;
  std::string command_line;  // for the header
};

void RunNavigate3D(const Navigate3DArgs& args);

}  // namespace riskplan::cli
