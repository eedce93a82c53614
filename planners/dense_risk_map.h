// The dense planning map: a VoxelGrid plus the risk model, with the risk of every cell cached.
// It is one implementation of the PlanningMap concept (planners/planning_map.h); the OctoMap-backed
// map in maps/ is another.
#pragma once

#include <vector>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/planners/risk_model.h"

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
  // The risk of a never-observed cell of layer z among never-observed cells (CellRiskFormula).
  double PriorRisk(int z) const { return formula_.UnknownRisk(z); }

  const VoxelGrid& grid() const { return grid_; }
  const RiskModelOptions& options() const { return formula_.options(); }
  const CellRiskFormula& formula() const { return formula_; }

  // Batch update: change cells, then Finalize() recomputes the risk where it can have changed and
  // returns the cells whose risk did change (sorted, unique).
  void SetKnown(CellId c, float occupancy);
  void SetUnknown(CellId c);
  std::vector<CellId> Finalize();

  // The risk of a cell computed from the grid, bypassing the cache (the oracle for tests).
  float ComputeRisk(CellId c) const;

 private:
  CellEvidence Evidence(CellId c) const {
    return grid_.IsKnown(c) ? CellEvidence{true, grid_.Occupancy(c), false} : CellEvidence{};
  }

  VoxelGrid grid_;
  CellRiskFormula formula_;
  std::vector<float> risk_;
  std::vector<CellId> dirty_;
};

}  // namespace riskplan
