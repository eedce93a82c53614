// What a mission reads about the planning grid's cells while it flies: the map's belief about a
// cell (as of the last Finalize), the ground truth, and the facts crash attribution needs
// (sim/crash_attribution.h). Holds references: the map, world and options outlive it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/maps/risk_octree.h"
#include "riskplan/maps/world.h"
#include "riskplan/sim/mission.h"
#include "riskplan/sim/obstacles.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::sim::internal {

class CellProbe {
 public:
  // What the map believes about a cell now.
  struct Belief {
    bool inside = false, known = false;
    double occupancy = 0, neighbourhood = 0, risk = 0;
    int band = 0;  // of the strategy's height prior
  };

  CellProbe(const maps::RiskOcTree& map, const maps::World& world, const StrategyConfig& strategy,
            const MissionOptions& options)
      : map_(map), world_(world), strategy_(strategy), options_(options) {}

  Belief Believed(const Cell& c) const;
  // The planning-grid cell of a point; {-1, -1, -1} outside the grid.
  Cell CellOf(const Eigen::Vector3d& p) const;
  // Ground truth: does a solid overlap the cell (maps' voxel rule, maps/voxelise.h)?
  bool TrulyOccupied(const Cell& c) const;
  // Whether every cell of a path after its first was allowed by the cost model and no obstacle in
  // the map: the path was legal when it was planned.
  bool LegalWhenPlanned(const std::vector<Cell>& cells) const;
  // Whether a solid within reach of the hull at `p` was an obstacle in the map before the crash
  // (`n`: the nearest solid).
  bool ObstacleObserved(const Eigen::Vector3d& p, const NearestObstacle& n) const;

 private:
  const maps::RiskOcTree& map_;
  const maps::World& world_;
  const StrategyConfig& strategy_;
  const MissionOptions& options_;
};

}  // namespace riskplan::sim::internal
