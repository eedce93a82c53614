// Statistics and projections of an OcTree, for `riskplan map stats` and `riskplan map render`.
//
// Per altitude band: known and occupied voxels (pruned leaves count for every voxel they cover),
// whose ratio is the empirical height prior p_prior(z) of thesis ch. 5.1.3 / fig. 5.1 -- the
// fraction of observed space at that altitude that is occupied.
#pragma once

#include <octomap/OcTree.h>

#include <cstdint>
#include <string>
#include <vector>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/maps/world.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan::maps {

struct AltitudeBand {
  double min_z = 0.0;  // metres, [min_z, max_z)
  double max_z = 0.0;
  std::int64_t known_voxels = 0;
  std::int64_t occupied_voxels = 0;
  double OccupiedFraction() const {
    return known_voxels > 0 ? static_cast<double>(occupied_voxels) / known_voxels : 0.0;
  }
};

struct MapStatistics {
  double resolution = 0.0;
  Bounds known_bounds;  // the box of every known voxel (metres); all zero when none
  std::size_t nodes = 0;
  std::size_t leaves = 0;
  std::size_t memory_bytes = 0;
  std::int64_t known_voxels = 0;
  std::int64_t occupied_voxels = 0;
  double occupancy_threshold = 0.5;
  std::vector<AltitudeBand> bands;  // consecutive, from the lowest known voxel up

  std::string Report() const;
  // The bands' occupied fractions as a HeightPrior (bands without known voxels are skipped).
  HeightPrior EmpiricalHeightPrior() const;
};

// `band_height_in_meters` > 0; bands are [k h, (k + 1) h) in absolute altitude. A voxel is
// occupied when its occupancy is >= occupancy_threshold.
MapStatistics ComputeStatistics(const octomap::OcTree& tree, double band_height_in_meters,
                                double occupancy_threshold);

// Top and side views on a grid of `cell_in_meters` (a multiple of the tree's resolution) over the
// known voxels' box; cells take the planning-cell rule (max over observed voxels).
struct MapProjections {
  GridGeometry grid;
  // Per column x + nx y: altitude of the top of the highest occupied cell (NaN: none), and the
  // fraction of the column's cells that are known.
  std::vector<float> top_height;
  std::vector<float> top_known_fraction;
  // Per x + nx z: fraction of the row's cells (along y) that are occupied, and that are known.
  std::vector<float> side_occupied_fraction;
  std::vector<float> side_known_fraction;
};
bool ComputeProjections(const octomap::OcTree& tree, double cell_in_meters,
                        double occupancy_threshold, MapProjections* out, std::string* error);

}  // namespace riskplan::maps
