// Seeded random planning maps for tests.
#pragma once

#include <cstdint>
#include <random>

#include "riskplan/planners/dense_risk_map.h"

namespace riskplan::testing {

struct RandomMapOptions {
  int nx = 16, ny = 16, nz = 1;
  double resolution = 1.0;
  double blocked_fraction = 0.25;
  // Known free cells get a random occupancy in [0, max_free_occupancy).
  double max_free_occupancy = 0.0;
  double unknown_fraction = 0.0;
  RiskModelOptions risk;
};

inline VoxelGrid RandomGrid(const RandomMapOptions& o, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VoxelGrid grid(GridGeometry(o.nx, o.ny, o.nz, o.resolution));
  for (CellId c = 0; c < grid.geometry().NumCells(); ++c) {
    const double roll = u(rng);
    if (roll < o.blocked_fraction) {
      grid.SetKnown(c, 1.0f);
    } else if (roll < o.blocked_fraction + o.unknown_fraction) {
      grid.SetUnknown(c);
    } else {
      grid.SetKnown(c, static_cast<float>(u(rng) * o.max_free_occupancy));
    }
  }
  return grid;
}

inline DenseRiskMap RandomMap(const RandomMapOptions& o, std::uint64_t seed) {
  return DenseRiskMap(RandomGrid(o, seed), o.risk);
}

}  // namespace riskplan::testing
