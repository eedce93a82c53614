// Independent oracles for the OctoMap-backed risk map: the planning-cell occupancy by brute force
// (one OcTree::search per covered voxel, voxel centres from metric coordinates) and the risk
// formula of planners/risk_model.h written out again. They share no code with maps/risk_octree.cc.
#pragma once

#include <octomap/OcTree.h>

#include <algorithm>
#include <vector>

#include "maps/risk_octree.h"

namespace riskplan::testing {

// occ(c) = max over the observed voxels covered by planning cell c; false when none is observed.
inline bool OracleCellOccupancy(const octomap::OcTree& tree, const GridGeometry& g, const Cell& c,
                                float* occupancy) {
  const double res = tree.getResolution();
  const int m = static_cast<int>(std::lround(g.resolution() / res));
  bool any = false;
  double best = 0.0;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const double x = g.origin().x + c.x * g.resolution() + (i + 0.5) * res;
        const double y = g.origin().y + c.y * g.resolution() + (j + 0.5) * res;
        const double z = g.origin().z + c.z * g.resolution() + (k + 0.5) * res;
        const octomap::OcTreeNode* n = tree.search(x, y, z);
        if (n == nullptr) continue;
        best = any ? std::max(best, n->getOccupancy()) : n->getOccupancy();
        any = true;
      }
  if (any) *occupancy = static_cast<float>(best);
  return any;
}

// r(c) of planners/risk_model.h from the oracle occupancies: own term (occupancy or height prior
// at the cell's centre altitude) + p_n * sum over the neighbourhood of known occupancies, the
// ground counting as occupied below layer 0 when asked.
inline float OracleRisk(const octomap::OcTree& tree, const GridGeometry& g,
                        const RiskModelOptions& o, const Cell& c) {
  float occ = 0.0f;
  double r = OracleCellOccupancy(tree, g, c, &occ) ? occ : o.height_prior.At(g.Center(c).z);
  if (o.neighbour_risk > 0.0) {
    double sum = 0.0;
    for (const Cell& d : NeighbourhoodOffsets(o, g.resolution())) {
      const Cell n{c.x + d.x, c.y + d.y, c.z + d.z};
      const bool column_inside = n.x >= 0 && n.y >= 0 && n.x < g.nx() && n.y < g.ny();
      if (n.z < 0 && o.ground_is_occupied && column_inside) {
        sum += 1.0;
      } else if (g.Contains(n)) {
        float on = 0.0f;
        if (OracleCellOccupancy(tree, g, n, &on)) sum += on;
      }
    }
    r += o.neighbour_risk * sum;
  }
  return static_cast<float>(r);
}

// Every cell's oracle risk (the occupancies computed once per cell, then the same formula).
inline std::vector<float> OracleRisks(const octomap::OcTree& tree, const GridGeometry& g,
                                      const RiskModelOptions& o) {
  const std::size_t n = static_cast<std::size_t>(g.NumCells());
  std::vector<float> occ(n, 0.0f);
  std::vector<char> known(n, 0);
  for (CellId id = 0; id < g.NumCells(); ++id) {
    known[static_cast<std::size_t>(id)] =
        OracleCellOccupancy(tree, g, g.CellOf(id), &occ[static_cast<std::size_t>(id)]);
  }
  const std::vector<Cell> offsets = NeighbourhoodOffsets(o, g.resolution());
  std::vector<float> out(n);
  for (CellId id = 0; id < g.NumCells(); ++id) {
    const Cell c = g.CellOf(id);
    const std::size_t i = static_cast<std::size_t>(id);
    double r = known[i] ? occ[i] : o.height_prior.At(g.Center(c).z);
    if (o.neighbour_risk > 0.0) {
      double sum = 0.0;
      for (const Cell& d : offsets) {
        const Cell nb{c.x + d.x, c.y + d.y, c.z + d.z};
        const bool column_inside = nb.x >= 0 && nb.y >= 0 && nb.x < g.nx() && nb.y < g.ny();
        if (nb.z < 0 && o.ground_is_occupied && column_inside) {
          sum += 1.0;
        } else if (g.Contains(nb) && known[static_cast<std::size_t>(g.Id(nb))]) {
          sum += occ[static_cast<std::size_t>(g.Id(nb))];
        }
      }
      r += o.neighbour_risk * sum;
    }
    out[i] = static_cast<float>(r);
  }
  return out;
}

}  // namespace riskplan::testing
