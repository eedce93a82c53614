#include "planners/dense_risk_map.h"

#include <algorithm>
#include "planners/check.h"

namespace riskplan {

DenseRiskMap::DenseRiskMap(VoxelGrid grid, const RiskModelOptions& options)
    : grid_(std::move(grid)), options_(options) {
  std::string error;
  RISKPLAN_CHECK(options.IsValid(&error), "risk model options: " + error);
  const GridGeometry& g = grid_.geometry();
  offsets_ = NeighbourhoodOffsets(options_, g.resolution());
  prior_by_layer_.resize(static_cast<std::size_t>(g.nz()));
  for (int z = 0; z < g.nz(); ++z) {
    prior_by_layer_[static_cast<std::size_t>(z)] =
        options_.height_prior.At(g.origin().z + (z + 0.5) * g.resolution());
  }
  risk_.resize(static_cast<std::size_t>(g.NumCells()));
  for (CellId c = 0; c < g.NumCells(); ++c) risk_[static_cast<std::size_t>(c)] = ComputeRisk(c);
}

float DenseRiskMap::ComputeRisk(CellId id) const {
  const GridGeometry& g = grid_.geometry();
  const Cell c = g.CellOf(id);
  double r = grid_.IsKnown(id) ? grid_.Occupancy(id) : prior_by_layer_[static_cast<std::size_t>(c.z)];
  if (options_.neighbour_risk > 0.0) {
    double sum = 0.0;
    for (const Cell& d : offsets_) {
      const Cell n{c.x + d.x, c.y + d.y, c.z + d.z};
      if (n.z < 0 && options_.ground_is_occupied && n.x >= 0 && n.y >= 0 && n.x < g.nx() &&
          n.y < g.ny()) {
        sum += 1.0;
      } else if (g.Contains(n)) {
        const CellId nid = g.Id(n);
        if (grid_.IsKnown(nid)) sum += grid_.Occupancy(nid);
      }
    }
    r += options_.neighbour_risk * sum;
  }
  return static_cast<float>(r);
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
    if (options_.neighbour_risk <= 0.0) continue;
    const Cell c = g.CellOf(d);
    for (const Cell& o : offsets_) {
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
