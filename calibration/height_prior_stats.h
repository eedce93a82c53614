// The empirical height prior of a map (thesis fig. 5.1): per altitude band, the fraction of the
// observed cells that are occupied. It is the baseline the fitted prior is compared with: the
// thesis sets p_prior(z) to "the fraction of occupied space at that altitude".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan::calibration {

struct MapBandStatistics {
  double min_altitude_in_meters = 0.0;
  std::int64_t known_cells = 0;
  std::int64_t occupied_cells = 0;  // known with occupancy >= the threshold
  std::int64_t unknown_cells = 0;
  // occupied / known; NaN for a band without known cells (not identifiable from this map).
  double occupied_fraction = 0.0;
};

struct EmpiricalHeightPriorOptions {
  // Lower edges of the bands, metres above the grid origin, increasing.
  std::vector<double> band_min_altitude_in_meters{0.0, 10.0};
  // A known cell counts as occupied at or above this occupancy probability.
  float occupied_threshold = 0.5f;
  bool IsValid(std::string* error) const;
};

// A cell belongs to the band of its centre's altitude ((z + 0.5) * resolution).
bool ComputeMapBandStatistics(const VoxelGrid& grid, const EmpiricalHeightPriorOptions& options,
                              std::vector<MapBandStatistics>* bands, std::string* error);

// The statistics as a HeightPrior; a band without known cells is an error (named), since setting
// it would be a guess.
bool EmpiricalHeightPrior(const std::vector<MapBandStatistics>& bands, HeightPrior* prior,
                          std::string* error);

std::string MapBandStatisticsTable(const std::vector<MapBandStatistics>& bands);

}  // namespace riskplan::calibration
