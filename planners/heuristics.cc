#include "riskplan/planners/heuristics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace riskplan {
namespace {

// Solves the 3x3 system rows . w = rhs by Cramer's rule; false if singular.
bool Solve3(const std::array<std::array<double, 3>, 3>& a, const std::array<double, 3>& rhs,
            std::array<double, 3>* w) {
  auto det = [](const std::array<std::array<double, 3>, 3>& m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  if (std::abs(d) < 1e-12) return false;
  for (int col = 0; col < 3; ++col) {
    auto m = a;
    for (int r = 0; r < 3; ++r) m[r][col] = rhs[r];
    (*w)[col] = det(m) / d;
  }
  return true;
}

}  // namespace

DistanceBound::DistanceBound(const CostModelOptions& cost, Connectivity connectivity,
                             double resolution) {
  // Canonical move types in the non-negative orthant; the displacement is sorted so that
  // a = max(|dx|, |dy|) >= b = min(|dx|, |dy|), and c = |dz|.
  for (int dir = 0; dir < 2; ++dir) {
    const int sign = dir == 0 ? 1 : -1;
    std::vector<std::array<double, 3>> moves;
    std::vector<double> costs;
    for (const Move& m : MovesOf(connectivity)) {
      if (m.dx < 0 || m.dy < 0 || m.dz * sign < 0) continue;
      moves.push_back({double(m.dx), double(m.dy), double(std::abs(m.dz))});
      costs.push_back(cost.MoveDistanceCost(Move{m.dx, m.dy, m.dz}, resolution));
    }
    const std::size_t n = moves.size();
    auto& out = vertices_[static_cast<std::size_t>(dir)];
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        for (std::size_t k = j + 1; k < n; ++k) {
          std::array<double, 3> w;
          if (!Solve3({moves[i], moves[j], moves[k]}, {costs[i], costs[j], costs[k]}, &w)) {
            continue;
          }
          bool feasible = true;
          for (std::size_t m = 0; m < n && feasible; ++m) {
            const double lhs = w[0] * moves[m][0] + w[1] * moves[m][1] + w[2] * moves[m][2];
            feasible = lhs <= costs[m] * (1.0 + 1e-12) + 1e-12;
          }
          if (feasible) out.push_back(w);
        }
  }
}

double DistanceBound::operator()(int dx, int dy, int dz) const {
  const double ax = std::abs(dx), ay = std::abs(dy);
  const double a = std::max(ax, ay), b = std::min(ax, ay), c = std::abs(dz);
  const auto& verts = vertices_[dz >= 0 ? 0 : 1];
  double best = 0.0;
  // The displacement (a, b, c) lies in the cone a >= b >= 0 where the horizontal x/y symmetry
  // holds; the maximum over dual vertices is the LP optimum.
  for (const auto& w : verts) best = std::max(best, w[0] * a + w[1] * b + w[2] * c);
  return best;
}

double OctileCells(int dx, int dy, int dz) {
  const int ax = std::abs(dx), ay = std::abs(dy);
  return ax + ay + std::abs(dz) - (2.0 - std::numbers::sqrt2) * std::min(ax, ay);
}

SmoothnessBound::SmoothnessBound(const TurnCosts& turn)
    : vertical_switch_(turn.vertical_switch),
      reverse_(std::min(turn.deg180, 2 * turn.vertical_switch)) {
  // min_rotation_cost_[k]: cheapest multiset of turns whose steps add up to at least k.
  min_rotation_cost_[0] = 0.0;
  for (int k = 1; k <= 4; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (int s = 1; s <= 4; ++s) {
      best = std::min(best, turn.ByHorizontalSteps(s) + min_rotation_cost_[std::max(0, k - s)]);
    }
    min_rotation_cost_[static_cast<std::size_t>(k)] = best;
  }
}

double SmoothnessBound::operator()(int heading, int dx, int dy, int dz) const {
  if (heading == kAnyHeading) return 0.0;
  const bool horizontal_offset = dx != 0 || dy != 0;
  if (IsVerticalHeading(heading)) {
    if (horizontal_offset) return vertical_switch_;
    if (dz == 0) return 0.0;
    const bool same = (dz > 0) == (heading == kHeadingUp);
    return same ? 0.0 : reverse_;
  }
  if (!horizontal_offset) return dz != 0 ? vertical_switch_ : 0.0;
  // Angle between the heading and the goal's horizontal direction, in 45 degree steps, rounded up.
  const double target = std::atan2(static_cast<double>(dy), static_cast<double>(dx));
  // |remainder| folds the difference into [0, pi].
  const double phi =
      std::abs(std::remainder(target - heading * (std::numbers::pi / 4.0), 2.0 * std::numbers::pi));
  const int k =
      std::clamp(static_cast<int>(std::ceil(phi / (std::numbers::pi / 4.0) - 1e-9)), 0, 4);
  const double rot = min_rotation_cost_[static_cast<std::size_t>(k)];
  if (dz == 0) return std::min(rot, 2.0 * vertical_switch_);
  return vertical_switch_ + std::min(rot, vertical_switch_);
}

}  // namespace riskplan
