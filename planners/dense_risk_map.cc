#include "riskplan/planners/dense_risk_map.h"

#include <algorithm>

#include "riskplan/core/check.h"

namespace riskplan {

DenseRiskMap::DenseRiskMap(VoxelGrid grid, const RiskModelOptions& options)
    : grid_(std::move(grid)), formula_(options, grid_.geometry()) {
  std::string error;
  RISKPLAN_CHECK(options.IsValid(&error), "risk model options: " + error);
  const GridGeometry& g = grid_.geometry();
  risk_.resize(static_cast<std::size_t>(g.NumCells()));
  for (CellId c = 0; c < g.NumCells(); ++c) risk_[static_cast<std::size_t>(c)] = ComputeRisk(c);
}

float DenseRiskMap::ComputeRisk(CellId id) const {
  return formula_.Risk(grid_.geometry().CellOf(id), [this](CellId n) { return Evidence(n); });
}

void DenseRiskMap::SetKnown(CellId c, float occupancy) {
  grid_.SetKnown(c, occupancy);
  dirty_.push_back(c);
}

void DenseRiskMap::SetUnknown(CellId c) {
  grid_.SetUnknown(c);
  dirty_.push_back(c);
}

std::vector<CellId> DenseRiskMap::Finalize() {
  const GridGeometry& g = grid_.geometry();
  // A cell's risk depends on itself and, when p_n > 0, on its neighbourhood: the affected set is
  // the dirty cells plus every cell that has a dirty cell in its neighbourhood (the offsets are
  // symmetric, so that is the dirty cells' own neighbourhood).
  std::vector<CellId> affected;
  for (CellId d : dirty_) {
    affected.push_back(d);
    if (!formula_.HasNeighbourhood()) continue;
    const Cell c = g.CellOf(d);
    for (const Cell& o : formula_.offsets()) {
      const Cell n{c.x + o.x, c.y + o.y, c.z + o.z};
      if (g.Contains(n)) affected.push_back(g.Id(n));
    }
  }
  dirty_.clear();
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  std::vector<CellId> changed;
  for (CellId c : affected) {
    const float r = ComputeRisk(c);
    if (r != risk_[static_cast<std::size_t>(c)]) {
      risk_[static_cast<std::size_t>(c)] = r;
      changed.push_back(c);
    }
  }
  return changed;
}

}  // namespace riskplan
