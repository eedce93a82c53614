#include "riskplan/core/voxel_grid.h"

#include <algorithm>
#include <bit>

namespace riskplan {
namespace {

bool SameBits(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

}  // namespace

VoxelGrid::VoxelGrid(const GridGeometry& geometry)
    : geometry_(geometry), code_(static_cast<std::size_t>(geometry.NumCells()), 0) {}

std::uint8_t VoxelGrid::CodeOf(float occupancy) {
  if (last_code_ != 0 && SameBits(palette_[last_code_], occupancy)) return last_code_;
  for (int k = 1; k < num_codes_; ++k) {
    if (SameBits(palette_[static_cast<std::size_t>(k)], occupancy)) {
      last_code_ = static_cast<std::uint8_t>(k);
      return last_code_;
    }
  }
  if (num_codes_ > kMaxCodes) return 0;
  palette_[static_cast<std::size_t>(num_codes_)] = occupancy;
  last_code_ = static_cast<std::uint8_t>(num_codes_++);
  ++palette_version_;
  return last_code_;
}

bool VoxelGrid::Compact() {
  std::array<std::uint8_t, kMaxCodes + 1> remap{};
  for (std::uint8_t code : code_) remap[code] = 1;
  std::array<float, kMaxCodes + 1> palette{};
  int n = 1;
  for (int k = 1; k < num_codes_; ++k) {
    if (remap[static_cast<std::size_t>(k)] == 0) continue;
    palette[static_cast<std::size_t>(n)] = palette_[static_cast<std::size_t>(k)];
    remap[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(n++);
  }
  // Worth it only when it frees a good part of the palette; else the next new values would
  // compact again and again.
  if (n > kMaxCodes - kMaxCodes / 8) return false;
  for (std::uint8_t& code : code_) code = remap[code];
  palette_ = palette;
  num_codes_ = n;
  last_code_ = 0;
  ++palette_version_;
  return true;
}

void VoxelGrid::Widen() {
  occupancy_.resize(code_.size());
  for (std::size_t i = 0; i < code_.size(); ++i) {
    occupancy_[i] = palette_[code_[i]];
    code_[i] = code_[i] != 0 ? 1 : 0;
  }
  wide_ = true;
  ++palette_version_;
}

void VoxelGrid::SetKnown(CellId c, float occupancy) {
  const std::size_t i = static_cast<std::size_t>(c);
  if (!wide_) {
    std::uint8_t code = CodeOf(occupancy);
    if (code == 0 && Compact()) code = CodeOf(occupancy);
    if (code != 0) {
      code_[i] = code;
      return;
    }
    Widen();
  }
  occupancy_[i] = occupancy;
  code_[i] = 1;
}

void VoxelGrid::FillKnown(float occupancy) {
  wide_ = false;
  occupancy_.clear();
  occupancy_.shrink_to_fit();
  palette_ = {};
  num_codes_ = 1;
  last_code_ = 0;
  ++palette_version_;
  std::fill(code_.begin(), code_.end(), CodeOf(occupancy));
}

bool operator==(const VoxelGrid& a, const VoxelGrid& b) {
  if (!(a.geometry_ == b.geometry_) || a.code_.size() != b.code_.size()) return false;
  for (std::size_t i = 0; i < a.code_.size(); ++i) {
    const CellId c = static_cast<CellId>(i);
    if (a.IsKnown(c) != b.IsKnown(c)) return false;
    if (a.IsKnown(c) && !SameBits(a.Occupancy(c), b.Occupancy(c))) return false;
  }
  return true;
}

}  // namespace riskplan
