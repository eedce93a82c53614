// Move sets of the grid graphs and the ten headings of the pose-lifted graph (thesis ch. 3.5).
#pragma once

#include <array>
#include <span>
#include <string>
#include <utility>

#include "riskplan/core/enum_names.h"

namespace riskplan {

struct Move {
  int dx = 0;
  int dy = 0;
  int dz = 0;
};

// The ten headings: 8 horizontal at 45 degree steps counter-clockwise from +x, then up and down.
// Diagonal moves exist only in the horizontal plane (thesis ch. 3.5).
inline constexpr int kNumHeadings = 10;
inline constexpr int kHeadingUp = 8;
inline constexpr int kHeadingDown = 9;
// A start pose whose heading is unknown: the first move pays no turn cost.
inline constexpr int kAnyHeading = -1;

inline constexpr std::array<Move, kNumHeadings> kHeadingMoves{{{1, 0, 0},
                                                               {1, 1, 0},
                                                               {0, 1, 0},
                                                               {-1, 1, 0},
                                                               {-1, 0, 0},
                                                               {-1, -1, 0},
                                                               {0, -1, 0},
                                                               {1, -1, 0},
                                                               {0, 0, 1},
                                                               {0, 0, -1}}};

inline constexpr bool IsVerticalHeading(int h) { return h >= kHeadingUp; }

// Horizontal turn between two horizontal headings in 45 degree steps, 0..4.
inline constexpr int TurnSteps(int from, int to) {
  const int d = from > to ? from - to : to - from;
  return d > 4 ? 8 - d : d;
}

// 3-D cell-graph connectivity. 10 is the thesis's: 8 horizontal + up/down.
enum class Connectivity { k6 = 6, k10 = 10, k18 = 18, k26 = 26 };
template <>
struct EnumNames<Connectivity> {
  static constexpr std::array<std::pair<Connectivity, std::string_view>, 4> kNames{
      {{Connectivity::k6, "6"},
       {Connectivity::k10, "10"},
       {Connectivity::k18, "18"},
       {Connectivity::k26, "26"}}};
};

// The moves of a connectivity, in a fixed order.
std::span<const Move> MovesOf(Connectivity connectivity);

}  // namespace riskplan
