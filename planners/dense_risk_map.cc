#include "riskplan/planners/dense_risk_map.h"

#include <algorithm>
#include <numeric>

#include "riskplan/core/check.h"

namespace riskplan {

DenseRiskMap::DenseRiskMap(VoxelGrid grid, const RiskModelOptions& options)
    : grid_(std::move(grid)), formula_(options, grid_.geometry()) {
  std::string error;
  RISKPLAN_CHECK(options.IsValid(&error), "risk model options: " + error);
  by_code_ = grid_.geometry().NumCells() >= kMinCellsForCodeCache &&
             formula_.DependsOnOwnEvidenceOnly() && !grid_.wide();
  if (by_code_) {
    FillCodeRisk();
    return;
  }
  const GridGeometry& g = grid_.geometry();
  risk_.resize(static_cast<std::size_t>(g.NumCells()));
  for (CellId c = 0; c < g.NumCells(); ++c) risk_[static_cast<std::size_t>(c)] = ComputeRisk(c);
}

float DenseRiskMap::ComputeRisk(CellId id) const {
  return formula_.Risk(grid_.geometry().CellOf(id), [this](CellId n) { return Evidence(n); });
}

// The risk of every code, as the formula gives it for a cell of layer 0 (any layer would do).
void DenseRiskMap::FillCodeRisk() {
  code_risk_ = {};
  const auto& palette = grid_.palette();
  for (int k = 0; k < grid_.num_codes(); ++k) {
    const CellEvidence e =
        k == 0 ? CellEvidence{} : CellEvidence{true, palette[static_cast<std::size_t>(k)], false};
    code_risk_[static_cast<std::size_t>(k)] = formula_.Combine(e, formula_.OwnTerm(e, 0), 0.0);
  }
  palette_version_ = grid_.palette_version();
}

void DenseRiskMap::CacheEveryCell() {
  const GridGeometry& g = grid_.geometry();
  risk_.resize(static_cast<std::size_t>(g.NumCells()));
  for (CellId c = 0; c < g.NumCells(); ++c) risk_[static_cast<std::size_t>(c)] = ComputeRisk(c);
  // The dirty cells keep their risk from before the change, for Finalize to compare; the first
  // record of a cell is the oldest.
  for (std::size_t i = dirty_.size(); i-- > 0;) {
    risk_[static_cast<std::size_t>(dirty_[i])] = dirty_old_risk_[i];
  }
  dirty_old_risk_.clear();
  by_code_ = false;
}

void DenseRiskMap::RememberBeforeChange(CellId c) {
  if (by_code_) dirty_old_risk_.push_back(Risk(c));
  dirty_.push_back(c);
}

void DenseRiskMap::AfterChange() {
  if (!by_code_) return;
  if (grid_.wide()) {
    CacheEveryCell();
  } else if (grid_.palette_version() != palette_version_) {
    FillCodeRisk();
  }
}

void DenseRiskMap::SetKnown(CellId c, float occupancy) {
  RememberBeforeChange(c);
  grid_.SetKnown(c, occupancy);
  AfterChange();
}

void DenseRiskMap::SetUnknown(CellId c) {
  RememberBeforeChange(c);
  grid_.SetUnknown(c);
  AfterChange();
}

std::vector<CellId> DenseRiskMap::Finalize() {
  std::vector<CellId> changed;
  if (by_code_) {
    // Only the dirty cells themselves can change (no neighbourhood term): compare each with its
    // oldest recorded risk.
    std::vector<std::size_t> order(dirty_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return dirty_[a] < dirty_[b]; });
    for (std::size_t k = 0; k < order.size(); ++k) {
      const CellId c = dirty_[order[k]];
      if (k > 0 && dirty_[order[k - 1]] == c) continue;
      if (Risk(c) != dirty_old_risk_[order[k]]) changed.push_back(c);
    }
    dirty_.clear();
    dirty_old_risk_.clear();
    return changed;
  }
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
