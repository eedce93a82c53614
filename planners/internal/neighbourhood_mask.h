// Legality of grid moves through a bit mask of enterable neighbours (planners-internal).
// Bit (dx + 1) + 3 (dy + 1) + 9 (dz + 1) stands for the neighbour at offset (dx, dy, dz).
#pragma once

#include <cstdint>
#include <vector>

#include "riskplan/planners/moves.h"

namespace riskplan::internal {

inline constexpr int NeighbourBit(int dx, int dy, int dz) {
  return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
}

// The cells a move needs enterable besides its source: its target and, for a move along more than
// one axis, every other cell of its bounding box (no corner cutting, the MovingAI convention).
inline std::uint32_t RequiredMask(const Move& m) {
  std::uint32_t mask = 0;
  for (int z = 0; z <= 1; ++z)
    for (int y = 0; y <= 1; ++y)
      for (int x = 0; x <= 1; ++x) {
        const int dx = x * m.dx, dy = y * m.dy, dz = z * m.dz;
        if (dx == 0 && dy == 0 && dz == 0) continue;
        mask |= 1u << NeighbourBit(dx, dy, dz);
      }
  return mask;
}

}  // namespace riskplan::internal
