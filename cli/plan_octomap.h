// The parts of `riskplan plan` for maps in metres: OctoMap .bt / .ot files and worlds besides the
// grid map files (maps/planning_input.h), start and goal in metres, the planning cell size, the
// risk preset, and the path written as waypoints in metres.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/maps/planning_input.h"
#include "riskplan/planners/risk_model.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::cli {

struct PlanInputArgs {
  std::string start_cell;  // --start / --goal: cells "x,y,z"
  std::string goal_cell;
  std::string start_m;  // --start-m / --goal-m: metres "x,y,z" in the map's frame
  std::string goal_m;
  double cell_size = 0.0;  // --cell-size, metres; 0: the map's own
  std::string sensor = "ground-truth";
  std::string risk_preset = "occupancy";
  std::string waypoints;  // --waypoints FILE
};

// Registers --start, --goal, --start-m, --goal-m, --cell-size, --sensor, --risk-preset and
// --waypoints on `plan`.
void AddPlanInputOptions(CLI::App* sub, PlanInputArgs* a);

// The risk model of --risk-preset (planners/presets.h); exits with status 2 on an unknown name.
RiskModelOptions RiskPresetOrFail(const std::string& command, const PlanInputArgs& a);

struct PlanEndpoints {
  Cell start;
  Cell goal;
};

// Loads --map and resolves the start and goal (exactly one of cells or metres each); exits with
// status 2 and a message naming the option or the file on bad input.
maps::PlanningInput LoadPlanInput(const std::string& command, const std::string& map,
                                  const PlanInputArgs& a, PlanEndpoints* endpoints);

// The path's turning points in metres (the first and last cell centre, and every cell centre
// where the direction of motion changes), the waypoints a flight controller follows.
std::vector<Point3> Waypoints(const GridGeometry& geometry, const std::vector<Cell>& path);

// Writes --waypoints atomically: `header` (comment lines), then "waypoint,x_m,y_m,z_m".
void WriteWaypoints(const std::string& command, const PlanInputArgs& a, const std::string& header,
                    const GridGeometry& geometry, const std::vector<Cell>& path);

}  // namespace riskplan::cli
