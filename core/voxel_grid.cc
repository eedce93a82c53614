#include "riskplan/core/voxel_grid.h"

#include <algorithm>

namespace riskplan {

VoxelGrid::VoxelGrid(const GridGeometry& geometry)
    : geometry_(geometry),
      occupancy_(static_cast<std::size_t>(geometry.NumCells()), 0.0f),
      known_(static_cast<std::size_t>(geometry.NumCells()), 0) {}

void VoxelGrid::FillKnown(float occupancy) {
  std::fill(occupancy_.begin(), occupancy_.end(), occupancy);
  std::fill(known_.begin(), known_.end(), 1);
}

}  // namespace riskplan
