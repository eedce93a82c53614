#include "riskplan/sim/internal/mission_goals.h"

#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>

#include "riskplan/sim/random.h"

namespace riskplan::sim::internal {

bool ChooseStart(const GoalLayer& layer, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                 const MissionOptions& o, const std::string& world_name, Eigen::Vector3d* start,
                 std::string* error) {
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  double best = std::numeric_limits<double>::infinity();
  for (int y = 0; y < layer.ny; ++y) {
    for (int x = 0; x < layer.nx; ++x) {
      const Eigen::Vector3d c = layer.Centre(x, y);
      if (layer.Clearance(c) < o.goal_clearance_in_meters) continue;
      const double d = (c - mid).head<2>().squaredNorm();
      if (d < best) {
        best = d;
        *start = c;
      }
    }
  }
  if (!std::isfinite(best)) {
    if (error) {
      *error = "world '" + world_name + "' has no cell on the goal layer with " +
               Num(o.goal_clearance_in_meters) + " m clearance to start from";
    }
    return false;
  }
  return true;
}

bool CheckExplicitGoals(const MissionOptions& o, const GridGeometry& g, const Point3& origin,
                        double res, const StrategyConfig& strategy, const Obstacles& obstacles,
                        std::vector<Eigen::Vector3d>* goals, std::string* error) {
  for (std::size_t i = 0; i < o.goals.size(); ++i) {
    const Eigen::Vector3d& p = o.goals[i];
    Cell c;
    if (!g.CellAt({p.x(), p.y(), p.z()}, &c)) {
      if (error)
        *error = "goal " + std::to_string(i) + " (" + Vec(p) + ") is outside the planning grid";
      return false;
    }
    if (strategy.single_layer && c.z != strategy.layer) {
      if (error) {
        *error = "goal " + std::to_string(i) + " (" + Vec(p) + ") is not on the layer the " +
                 std::string(EnumToString(o.strategy)) + " strategy flies (" +
                 Num(origin.z + strategy.layer * res) + " to " +
                 Num(origin.z + (strategy.layer + 1) * res) + " m)";
      }
      return false;
    }
    const NearestObstacle n = Nearest(obstacles, p);
    if (n.signed_distance_in_meters < o.goal_clearance_in_meters) {
      if (error) {
        *error = "goal " + std::to_string(i) + " (" + Vec(p) + ") is " +
                 (n.signed_distance_in_meters < 0 ? std::string("inside ") : "too close to ") +
                 n.what + " (distance " + Num(n.signed_distance_in_meters) +
                 " m, goal_clearance_in_meters " + Num(o.goal_clearance_in_meters) + ")";
      }
      return false;
    }
    goals->push_back(p);
  }
  return true;
}

bool DrawRandomGoals(const GoalLayer& layer, const MissionOptions& o, const std::string& world_name,
                     const Eigen::Vector3d& start, const Cell& start_cell,
                     std::vector<Eigen::Vector3d>* goals, std::string* error) {
  const int nx = layer.nx, ny = layer.ny;
  // Cells whose centres have traverse_clearance, and those reached from the start's cell by
  // 8-connected moves that cut no corner (breadth first).
  std::vector<std::uint8_t> free(static_cast<std::size_t>(nx) * ny, 0);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      free[static_cast<std::size_t>(x + nx * y)] =
          layer.Clearance(layer.Centre(x, y)) >= o.traverse_clearance_in_meters;
    }
  }
  std::vector<std::uint8_t> reached(free.size(), 0);
  std::deque<int> queue;
  const int s = start_cell.x + nx * start_cell.y;
  if (free[static_cast<std::size_t>(s)]) {
    reached[static_cast<std::size_t>(s)] = 1;
    queue.push_back(s);
  }
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    const int x = v % nx, y = v / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int ux = x + dx, uy = y + dy;
        if ((dx == 0 && dy == 0) || ux < 0 || uy < 0 || ux >= nx || uy >= ny) continue;
        const auto at = [&](int ax, int ay) {
          return free[static_cast<std::size_t>(ax + nx * ay)];
        };
        if (!at(ux, uy) || (dx != 0 && dy != 0 && (!at(x + dx, y) || !at(x, y + dy)))) continue;
        const std::size_t u = static_cast<std::size_t>(ux + nx * uy);
        if (!reached[u]) {
          reached[u] = 1;
          queue.push_back(static_cast<int>(u));
        }
      }
    }
  }
  std::vector<Eigen::Vector3d> candidates;
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const Eigen::Vector3d c = layer.Centre(x, y);
      if (reached[static_cast<std::size_t>(x + nx * y)] &&
          layer.Clearance(c) >= o.goal_clearance_in_meters) {
        candidates.push_back(c);
      }
    }
  }
  Rng rng(Rng::DeriveSeed(o.seed, kGoalStream));
  Eigen::Vector3d previous = start;
  for (int i = 0; i < o.num_goals; ++i) {
    std::vector<const Eigen::Vector3d*> far;
    for (const Eigen::Vector3d& c : candidates) {
      if ((c - previous).norm() >= o.min_goal_separation_in_meters) far.push_back(&c);
    }
    if (far.empty()) {
      if (error) {
        *error = "world '" + world_name + "': no goal cell reachable from the start (" +
                 Vec(start) + ") at least " + Num(o.min_goal_separation_in_meters) +
                 " m from goal " + std::to_string(i - 1) + " (" +
                 std::to_string(candidates.size()) + " reachable cells with " +
                 Num(o.goal_clearance_in_meters) + " m clearance)";
      }
      return false;
    }
    previous = *far[rng.UniformInt(far.size())];
    goals->push_back(previous);
  }
  return true;
}

}  // namespace riskplan::sim::internal
