#include "riskplan/planners/moves.h"

#include <vector>

namespace riskplan {
namespace {

std::vector<Move> Build(int max_nonzero, bool horizontal_diagonals_only) {
  std::vector<Move> out;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nz = (dx != 0) + (dy != 0) + (dz != 0);
        if (nz == 0 || nz > max_nonzero) continue;
        if (horizontal_diagonals_only && nz == 2 && dz != 0) continue;
        out.push_back({dx, dy, dz});
      }
  return out;
}

}  // namespace

std::span<const Move> MovesOf(Connectivity connectivity) {
  static const std::vector<Move> k6 = Build(1, false);
  static const std::vector<Move> k10 = Build(2, true);
  static const std::vector<Move> k18 = Build(2, false);
  static const std::vector<Move> k26 = Build(3, false);
  switch (connectivity) {
    case Connectivity::k6:
      return k6;
    case Connectivity::k10:
      return k10;
    case Connectivity::k18:
      return k18;
    case Connectivity::k26:
      return k26;
  }
  return k26;
}

}  // namespace riskplan
