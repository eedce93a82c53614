// The dense planning map: a VoxelGrid plus the risk model, with the risk of every cell cached.
// It is one implementation of the PlanningMap concept (planners/planning_map.h); the OctoMap-backed
// map in maps/ is another.
#pragma once

#include <vector>

#include "planners/risk_model.h"
#include "planners/voxel_grid.h"

namespace riskplan {

class DenseRiskMap {
 public:
  DenseRiskMap() = default;
  // `options` must be valid (RiskModelOptions::IsValid).
  DenseRiskMap(VoxelGrid grid, const RiskModelOptions& options);

  // --- PlanningMap concept ---
  const GridGeometry& geometry() const { return grid_.geometry(); }
  float Risk(CellId c) const { return risk_[static_cast<std::size_t>(c)]; }
  bool IsKnown(CellId c) const { return grid_.IsKnown(c); }
  // p_prior at the centre altitude of layer z.
  double PriorRisk(int z) const { return prior_by_layer_[static_cast<std::size_t>(z)]; }

  const VoxelGrid& grid() const { return grid_; }
  const RiskModelOptions& options() const { return options_; }

  // Batch update: change cells, then Finalize() recomputes the risk where it can have changed and
  // returns the cells whose risk did change (sorted, unique).
  void SetKnown(CellId c, float occupancy);
  void SetUnknown(CellId c);
  std::vector<CellId> Finalize();

  // The risk of a cell computed from the grid, bypassing the cache (the oracle for tests).
  float ComputeRisk(CellId c) const;

 private:
  VoxelGrid grid_;
  RiskModelOptions options_;
  std::vector<Cell> offsets_;
  std::vector<double> prior_by_layer_;
  std::vector<float> risk_;
  std::vector<CellId> dirty_;
};

}  // namespace riskplan
