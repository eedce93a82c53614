// A dense voxel map for planning with known occupancy: per cell an occupancy probability and a
// known/unknown flag, over a GridGeometry (world bounds and resolution).
#pragma once

#include <cstdint>
#include <vector>

#include "riskplan/core/types.h"

namespace riskplan {

class VoxelGrid {
 public:
  VoxelGrid() = default;
  // Every cell starts unknown (occupancy 0, not known).
  explicit VoxelGrid(const GridGeometry& geometry);

  const GridGeometry& geometry() const { return geometry_; }

  bool IsKnown(CellId c) const { return known_[static_cast<std::size_t>(c)] != 0; }
  // Occupancy probability in [0, 1]; meaningful only where IsKnown.
  float Occupancy(CellId c) const { return occupancy_[static_cast<std::size_t>(c)]; }
  // A cell is blocked when it is known and its occupancy is at least `threshold`.
  bool IsOccupied(CellId c, float threshold = 0.5f) const {
    return IsKnown(c) && Occupancy(c) >= threshold;
  }

  void SetKnown(CellId c, float occupancy) {
    occupancy_[static_cast<std::size_t>(c)] = occupancy;
    known_[static_cast<std::size_t>(c)] = 1;
  }
  void SetUnknown(CellId c) {
    occupancy_[static_cast<std::size_t>(c)] = 0.0f;
    known_[static_cast<std::size_t>(c)] = 0;
  }
  // Marks every cell known with the given occupancy.
  void FillKnown(float occupancy);

  friend bool operator==(const VoxelGrid& a, const VoxelGrid& b) = default;

 private:
  GridGeometry geometry_;
  std::vector<float> occupancy_;
  std::vector<std::uint8_t> known_;
};

}  // namespace riskplan
