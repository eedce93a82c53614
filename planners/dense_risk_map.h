// The dense planning map: a VoxelGrid plus the risk model, with the risk of every cell cached.
// It is one implementation of the PlanningMap concept (planners/planning_map.h); the OctoMap-backed
// map in maps/ is another.
//
// On a large grid (kMinCellsForCodeCache cells or more) where a cell's risk is a function of its
// own occupancy alone (no neighbourhood term, the same prior in every layer:
// CellRiskFormula::DependsOnOwnEvidenceOnly, e.g. the MovingAI benchmarks' distance setting), the
// cache is one risk per palette code of the grid (VoxelGrid), and the map takes the grid's one
// byte per cell; otherwise it is a float per cell. The per-code lookup costs an extra load per
// Risk() (about 5 % more instructions per A* expansion on a 2-D map), which a small grid's float
// cache, still cheap in memory, avoids.
#pragma once

#include <array>
#include <vector>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan {

class DenseRiskMap {
 public:
  // 2^21 cells: 8 MiB of float risks.
  static constexpr CellId kMinCellsForCodeCache = CellId{1} << 21;

  DenseRiskMap() = default;
  // `options` must be valid (RiskModelOptions::IsValid).
  DenseRiskMap(VoxelGrid grid, const RiskModelOptions& options);

  // --- PlanningMap concept ---
  const GridGeometry& geometry() const { return grid_.geometry(); }
  float Risk(CellId c) const {
    return by_code_ ? code_risk_[grid_.Code(c)] : risk_[static_cast<std::size_t>(c)];
  }
  bool IsKnown(CellId c) const { return grid_.IsKnown(c); }
  // The risk of a never-observed cell of layer z among never-observed cells (CellRiskFormula).
  double PriorRisk(int z) const { return formula_.UnknownRisk(z); }

  const VoxelGrid& grid() const { return grid_; }
  const RiskModelOptions& options() const { return formula_.options(); }
  const CellRiskFormula& formula() const { return formula_; }

  // Batch update: change cells, then Finalize() recomputes the risk where it can have changed and
  // returns the cells whose risk did change (sorted, unique). Between the two, Risk() of a changed
  // cell may read either its old or its new value.
  void SetKnown(CellId c, float occupancy);
  void SetUnknown(CellId c);
  std::vector<CellId> Finalize();

  // The risk of a cell computed from the grid, bypassing the cache (the oracle for tests).
  float ComputeRisk(CellId c) const;
  // True when the cache holds one risk per palette code rather than one per cell.
  bool caches_by_code() const { return by_code_; }

 private:
  CellEvidence Evidence(CellId c) const {
    return grid_.IsKnown(c) ? CellEvidence{true, grid_.Occupancy(c), false} : CellEvidence{};
  }
  void RememberBeforeChange(CellId c);
  void AfterChange();
  void FillCodeRisk();
  void CacheEveryCell();  // leaves the code cache for the per-cell one (the grid widened)

  VoxelGrid grid_;
  CellRiskFormula formula_;
  bool by_code_ = false;
  std::array<float, VoxelGrid::kMaxCodes + 1> code_risk_{};
  std::uint64_t palette_version_ = 0;  // grid_.palette_version() that code_risk_ was filled for
  std::vector<float> risk_;
  std::vector<CellId> dirty_;
  std::vector<float> dirty_old_risk_;  // by_code_ only: Risk() of dirty_[i] before its change
};

}  // namespace riskplan
