// Independent oracles for the OctoMap-backed risk map: the planning-cell occupancy by brute force
// (one OcTree::search per covered voxel, voxel centres from metric coordinates) and the risk
// formula of planners/risk_model.h written out again. They share no code with maps/risk_octree.cc.
#pragma once

#include <octomap/OcTree.h>

#include <algorithm>
#include <vector>

#include "riskplan/maps/risk_octree.h"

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

// The risk formula of planners/risk_model.h written out again, for both presets' terms, from
// per-cell evidence: known, occupancy, and whether a return ever hit the cell (`hit`, read from the
// tree's own record of its scans: the oracle checks the arithmetic, not the bookkeeping of hits).
struct OracleEvidence {
  std::vector<char> known, hit;
  std::vector<float> occ;
};

inline double OraclePrior(const GridGeometry& g, const RiskModelOptions& o, int z) {
  return o.height_prior.At(g.origin().z + (z + o.prior_layer_shift + 0.5) * g.resolution());
}
inline bool OracleGround(const GridGeometry& g, const RiskModelOptions& o, int z) {
  return z < 0 || g.origin().z + (z + 0.5) * g.resolution() < o.ground_clearance_in_meters;
}
inline bool OracleObstacle(const RiskModelOptions& o, bool known, float occ, bool hit) {
  return known && (occ > 0.5f || (o.hits_are_obstacles && hit));
}
// own(c) of a cell of layer z with the given evidence.
inline double OracleOwn(const GridGeometry& g, const RiskModelOptions& o, int z, bool known,
                        float occ, bool hit) {
  if (OracleGround(g, o, z) && o.ground_clearance_in_meters > 0.0) return 1.0;
  const double prior = OraclePrior(g, o, z);
  const double e = o.explore_penalty;
  if (!known) return e == 1.0 ? prior : e * prior;
  double v = occ;
  if (o.prior_as_evidence) v = prior * v / (prior * v + (1 - prior) * (1 - v) + 1e-4);
  return OracleObstacle(o, known, occ, hit) || e == 1.0 ? v : e * v;
}

inline float OracleRiskFrom(const GridGeometry& g, const RiskModelOptions& o,
                            const OracleEvidence& ev, const Cell& c) {
  auto at = [&](const Cell& n) { return static_cast<std::size_t>(g.Id(n)); };
  const std::size_t i = at(c);
  double r = OracleOwn(g, o, c.z, ev.known[i], ev.occ[i], ev.hit[i]);
  if (o.neighbour_risk > 0.0) {
    double sum = 0.0;
    for (const Cell& d : NeighbourhoodOffsets(o, g.resolution())) {
      const Cell n{c.x + d.x, c.y + d.y, c.z + d.z};
      const bool column_inside = n.x >= 0 && n.y >= 0 && n.x < g.nx() && n.y < g.ny();
      const bool single = o.neighbour_term == NeighbourTerm::kSingleRisk;
      if (n.z < 0 && o.ground_is_occupied && column_inside) {
        sum += 1.0;
      } else if (g.Contains(n)) {
        const std::size_t k = at(n);
        sum += single ? static_cast<float>(OracleOwn(g, o, n.z, ev.known[k], ev.occ[k], ev.hit[k]))
                      : (ev.known[k] ? ev.occ[k] : 0.0f);
      } else if (single) {
        sum += OracleGround(g, o, n.z)
                   ? 1.0
                   : static_cast<float>(o.explore_penalty * OraclePrior(g, o, n.z));
      }
    }
    r += o.neighbour_risk * sum;
  }
  if (o.obstacle_floor && OracleObstacle(o, ev.known[i], ev.occ[i], ev.hit[i])) {
    r = std::max(r, 1.0);
  }
  if (o.obstacle_clearance) {
    // Any in-grid neighbour an obstacle, whatever p_n.
    for (const Cell& d : NeighbourhoodOffsets(o, g.resolution())) {
      const Cell n{c.x + d.x, c.y + d.y, c.z + d.z};
      if (!g.Contains(n)) continue;
      const std::size_t k = at(n);
      if (OracleObstacle(o, ev.known[k], ev.occ[k], ev.hit[k])) r = std::max(r, 1.0);
    }
  }
  return static_cast<float>(r);
}

inline OracleEvidence OracleEvidenceOf(const maps::RiskOcTree& tree, const GridGeometry& g) {
  const std::size_t n = static_cast<std::size_t>(g.NumCells());
  OracleEvidence ev{std::vector<char>(n, 0), std::vector<char>(n, 0), std::vector<float>(n, 0)};
  for (CellId id = 0; id < g.NumCells(); ++id) {
    const std::size_t i = static_cast<std::size_t>(id);
    ev.known[i] = OracleCellOccupancy(tree, g, g.CellOf(id), &ev.occ[i]);
    ev.hit[i] = tree.EverHit(id);
  }
  return ev;
}

// A plain OcTree has no record of hits.
inline OracleEvidence OracleEvidenceOf(const octomap::OcTree& tree, const GridGeometry& g) {
  const std::size_t n = static_cast<std::size_t>(g.NumCells());
  OracleEvidence ev{std::vector<char>(n, 0), std::vector<char>(n, 0), std::vector<float>(n, 0)};
  for (CellId id = 0; id < g.NumCells(); ++id) {
    const std::size_t i = static_cast<std::size_t>(id);
    ev.known[i] = OracleCellOccupancy(tree, g, g.CellOf(id), &ev.occ[i]);
  }
  return ev;
}

template <class Tree>
float OracleRisk(const Tree& tree, const GridGeometry& g, const RiskModelOptions& o,
                 const Cell& c) {
  return OracleRiskFrom(g, o, OracleEvidenceOf(tree, g), c);
}

// Every cell's oracle risk (the evidence computed once per cell, then the formula).
inline std::vector<float> OracleRisks(const maps::RiskOcTree& tree, const GridGeometry& g,
                                      const RiskModelOptions& o) {
  const OracleEvidence ev = OracleEvidenceOf(tree, g);
  std::vector<float> out(static_cast<std::size_t>(g.NumCells()));
  for (CellId id = 0; id < g.NumCells(); ++id) {
    out[static_cast<std::size_t>(id)] = OracleRiskFrom(g, o, ev, g.CellOf(id));
  }
  return out;
}

}  // namespace riskplan::testing
