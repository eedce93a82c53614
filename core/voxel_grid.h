// A dense voxel map for planning with known occupancy: per cell an occupancy probability and a
// known/unknown flag, over a GridGeometry (world bounds and resolution).
//
// Storage: one byte per cell, a code into a palette of the occupancy values the grid holds
// (code 0: unknown; codes 1-255: known, with palette[code] the occupancy, bit-exact). Maps
// with few distinct values (MovingAI maps have two; voxelised worlds and OctoMap conversions a
// few dozen) thus take one byte per voxel. When the palette is full, entries no cell uses any more
// are dropped; if that frees too few, the grid widens once to a float per cell next to a known
// flag, and stays wide until FillKnown.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "riskplan/core/types.h"

namespace riskplan {

class VoxelGrid {
 public:
  // The palette's capacity: codes 1..kMaxCodes are known values, 0 is unknown.
  static constexpr int kMaxCodes = 255;

  VoxelGrid() = default;
  // Every cell starts unknown (occupancy 0, not known).
  explicit VoxelGrid(const GridGeometry& geometry);

  const GridGeometry& geometry() const { return geometry_; }

  bool IsKnown(CellId c) const { return code_[static_cast<std::size_t>(c)] != 0; }
  // Occupancy probability in [0, 1]; meaningful only where IsKnown (0 where unknown).
  float Occupancy(CellId c) const {
    const std::size_t i = static_cast<std::size_t>(c);
    return wide_ ? occupancy_[i] : palette_[code_[i]];
  }
  // A cell is blocked when it is known and its occupancy is at least `threshold`.
  bool IsOccupied(CellId c, float threshold = 0.5f) const {
    return IsKnown(c) && Occupancy(c) >= threshold;
  }

  void SetKnown(CellId c, float occupancy);
  void SetUnknown(CellId c) {
    const std::size_t i = static_cast<std::size_t>(c);
    code_[i] = 0;
    if (wide_) occupancy_[i] = 0.0f;
  }
  // Marks every cell known with the given occupancy (and returns to one byte per cell).
  void FillKnown(float occupancy);

  // --- storage, for maps that derive per-cell data from the palette (DenseRiskMap) ---
  // True once the grid holds more distinct values than the palette can: Code() is then only a
  // known flag (0 or 1) and Occupancy() reads a float per cell.
  bool wide() const { return wide_; }
  // The cell's code: 0 unknown, else its palette index (or 1 when wide()).
  std::uint8_t Code(CellId c) const { return code_[static_cast<std::size_t>(c)]; }
  // The occupancy of each code in use; entries past num_codes() are 0.
  const std::array<float, kMaxCodes + 1>& palette() const { return palette_; }
  // Codes in use, counting 0 (unknown): 1 + the number of distinct known values seen.
  int num_codes() const { return num_codes_; }
  // Changes whenever a code's meaning does (a value added, the palette compacted or reset).
  std::uint64_t palette_version() const { return palette_version_; }
  // Bytes the cells take (the palette and geometry aside).
  std::size_t CellBytes() const { return code_.size() + occupancy_.size() * sizeof(float); }

  // Equal when the geometry, every cell's known flag and every known cell's occupancy agree
  // (bit for bit), however the values are stored.
  friend bool operator==(const VoxelGrid& a, const VoxelGrid& b);

 private:
  std::uint8_t CodeOf(float occupancy);  // adds a palette entry if new; 0 when the palette is full
  // Drops palette entries no cell uses; false (nothing changed) if that frees too few.
  bool Compact();
  void Widen();

  GridGeometry geometry_;
  std::vector<std::uint8_t> code_;
  std::array<float, kMaxCodes + 1> palette_{};  // palette_[0] = 0: the occupancy of unknown
  int num_codes_ = 1;
  std::uint8_t last_code_ = 0;  // the code SetKnown found last: runs of equal values skip the scan
  bool wide_ = false;
  std::uint64_t palette_version_ = 0;
  std::vector<float> occupancy_;  // only when wide_
};

}  // namespace riskplan
