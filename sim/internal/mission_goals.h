// The start and the goals of a mission (file comment of sim/mission.h, "Goals"), chosen or checked
// on the goal layer of the planning grid against the ground truth.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/sim/collision_scene.h"
#include "riskplan/sim/internal/mission_support.h"
#include "riskplan/sim/mission.h"
#include "riskplan/sim/obstacles.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::sim::internal {

// The goal layer of the planning grid: nx x ny cells of layer `layer`, their centres and the
// exact clearance of a point in the ground truth.
struct GoalLayer {
  const GridGeometry* grid = nullptr;
  const CollisionScene* scene = nullptr;
  int nx = 0;
  int ny = 0;
  int layer = 0;

  Eigen::Vector3d Centre(int x, int y) const { return E(grid->Center(Cell{x, y, layer})); }
  double Clearance(const Eigen::Vector3d& p) const { return scene->SignedDistance(p); }
};

// The default start: the centre of the goal-layer cell nearest (in x-y) the middle of the world's
// bounds [lo, hi] with goal_clearance. False if no cell has it (message in *error).
bool ChooseStart(const GoalLayer& layer, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                 const MissionOptions& o, const std::string& world_name, Eigen::Vector3d* start,
                 std::string* error);

// Checks o.goals (inside the planning grid `g` with origin `origin` and cells of `res` metres, on
// the strategy's layer if it flies one, goal_clearance from every solid) and appends them to
// *goals. False and a message naming the goal at the first that fails.
bool CheckExplicitGoals(const MissionOptions& o, const GridGeometry& g, const Point3& origin,
                        double res, const StrategyConfig& strategy, const Obstacles& obstacles,
                        std::vector<Eigen::Vector3d>* goals, std::string* error);

// Draws o.num_goals random goals reachable from `start` (in cell `start_cell`) on the goal layer,
// from o.seed's goal stream, and appends them to *goals. False if a goal has no candidate.
bool DrawRandomGoals(const GoalLayer& layer, const MissionOptions& o, const std::string& world_name,
                     const Eigen::Vector3d& start, const Cell& start_cell,
                     std::vector<Eigen::Vector3d>* goals, std::string* error);

}  // namespace riskplan::sim::internal
