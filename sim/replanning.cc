#include "sim/replanning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <unordered_set>

#include "planners/moves.h"

namespace riskplan::sim {
namespace {

// The heading (planners/moves.h) closest to a velocity, or kAnyHeading when nearly hovering.
int HeadingOf(const Eigen::Vector3d& v) {
  const double h = std::hypot(v.x(), v.y());
  if (std::max(h, std::abs(v.z())) < 0.5) return kAnyHeading;
  if (std::abs(v.z()) > 2.0 * h) return v.z() > 0 ? kHeadingUp : kHeadingDown;
  const int k = static_cast<int>(std::lround(std::atan2(v.y(), v.x()) / (std::numbers::pi / 4)));
  return ((k % 8) + 8) % 8;
}

// Drops interior waypoints on a straight continuation of the previous segment.
std::vector<Eigen::Vector3d> DropCollinear(const std::vector<Eigen::Vector3d>& p) {
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector3d> out{p.front()};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Eigen::Vector3d a = p[i] - out.back();
    const Eigen::Vector3d b = p[i + 1] - p[i];
    if (a.norm() < 1e-9) continue;
    if (a.cross(b).norm() > 1e-9 * a.norm() * b.norm() || a.dot(b) < 0.0) out.push_back(p[i]);
  }
  out.push_back(p.back());
  return out;
}

template <PlanningMap Map>
class FixedRateReplanner final : public ReplanningPolicy {
 public:
  // `layer_offset`: the view's layer 0 is layer `layer_offset` of the full map (0 unless 2d).
  FixedRateReplanner(const Map& view, int layer_offset, const PlannerOptions& planner,
                     const PlannerChoice& choice)
      : view_(&view),
        layer_offset_(layer_offset),
        options_(planner),
        choice_(choice),
        planner_(view, planner) {}

  std::string Name() const override {
    return std::string(EnumToString(options_.planner)) + "@" + Number(choice_.rate_in_hertz) +
           "Hz";
  }

  void SetGoal(const Eigen::Vector3d& goal) override {
    goal_ = goal;
    goal_pending_ = true;
    path_cells_.clear();
    path_set_.clear();
  }

  std::optional<PlanResult> OnMapUpdate(const ReplanInput& in) override {
    PlanTrigger trigger;
    if (goal_pending_) {
      trigger = PlanTrigger::kNewGoal;
    } else if (in.time_in_seconds - last_plan_time_ >= 1.0 / choice_.rate_in_hertz - 1e-9) {
      trigger = PlanTrigger::kRate;
    } else if (choice_.replan_when_path_blocked && PathBlocked(in)) {
      trigger = PlanTrigger::kPathBlocked;
    } else {
      return std::nullopt;
    }
    goal_pending_ = false;
    last_plan_time_ = in.time_in_seconds;
    return Plan(in, trigger);
  }

 private:
  static std::string Number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  bool Legal(const Cell& c) const {
    const GridGeometry& g = view_->geometry();
    return g.Contains(c) && view_->Risk(g.Id(c)) <= options_.cost.max_cell_risk;
  }

  // The view's cell containing p, clamped into the grid.
  Cell ClampedCell(const Eigen::Vector3d& p) const {
    const GridGeometry& g = view_->geometry();
    auto axis = [&](double v, double o, int n) {
      const int i = static_cast<int>(std::floor((v - o) / g.resolution()));
      return std::clamp(i, 0, n - 1);
    };
    return {axis(p.x(), g.origin().x, g.nx()), axis(p.y(), g.origin().y, g.ny()),
            axis(p.z(), g.origin().z, g.nz())};
  }

  // The legal cell nearest to p (by centre distance) within the repair radius of c; false if none.
  bool NearestLegal(const Cell& c, const Eigen::Vector3d& p, Cell* out) const {
    const GridGeometry& g = view_->geometry();
    const int r = choice_.repair_radius_in_cells;
    double best = std::numeric_limits<double>::infinity();
    bool found = false;
    for (int dz = -r; dz <= r; ++dz) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const Cell n{c.x + dx, c.y + dy, c.z + dz};
          if (!Legal(n)) continue;
          const Point3 q = g.Center(n);
          const double d = (Eigen::Vector3d(q.x, q.y, q.z) - p).squaredNorm();
          if (d < best) {
            best = d;
            *out = n;
            found = true;
          }
        }
      }
    }
    return found;
  }

  bool PathBlocked(const ReplanInput& in) const {
    if (path_set_.empty() || in.changed_cells.empty()) return false;
    const CellId offset = LayerOffsetCells();
    const CellId n = view_->geometry().NumCells();
    // Cells behind the vehicle do not matter: look from the path cell nearest to it onwards.
    std::size_t from = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < path_cells_.size(); ++i) {
      const Point3 q = view_->geometry().Center(path_cells_[i]);
      const double d = (Eigen::Vector3d(q.x, q.y, q.z) - in.position_in_meters).squaredNorm();
      if (d < best) {
        best = d;
        from = i;
      }
    }
    std::unordered_set<CellId> ahead;
    for (std::size_t i = from; i < path_cells_.size(); ++i) {
      ahead.insert(view_->geometry().Id(path_cells_[i]));
    }
    for (CellId full : in.changed_cells) {
      const CellId c = full - offset;
      if (c < 0 || c >= n || !ahead.count(c)) continue;
      if (view_->Risk(c) > options_.cost.max_cell_risk) return true;
    }
    return false;
  }

  CellId LayerOffsetCells() const {
    const GridGeometry& g = view_->geometry();
    return static_cast<CellId>(g.nx()) * g.ny() * layer_offset_;
  }

  PlanResult Plan(const ReplanInput& in, PlanTrigger trigger) {
    const auto wall_start = std::chrono::steady_clock::now();
    PlanResult r;
    r.trigger = trigger;
    const GridGeometry& g = view_->geometry();
    SearchQuery q;
    q.start = ClampedCell(in.position_in_meters);
    q.goal = ClampedCell(goal_);
    q.start_heading = HeadingOf(in.velocity_in_meters_per_second);
    if (!Legal(q.start) && NearestLegal(q.start, in.position_in_meters, &q.start)) {
      r.start_repaired = true;
      q.start_heading = kAnyHeading;
    }
    if (!Legal(q.goal) && NearestLegal(q.goal, goal_, &q.goal)) r.goal_repaired = true;
    r.start_cell = {q.start.x, q.start.y, q.start.z + layer_offset_};
    r.goal_cell = {q.goal.x, q.goal.y, q.goal.z + layer_offset_};
    r.summary = planner_.Solve(q);
    path_cells_.clear();
    path_set_.clear();
    if (r.summary.solved()) {
      std::vector<Eigen::Vector3d> points{in.position_in_meters};
      for (std::size_t i = r.start_repaired ? 0 : 1; i < r.summary.path.size(); ++i) {
        const Point3 c = g.Center(r.summary.path[i]);
        points.emplace_back(c.x, c.y, c.z);
      }
      if (points.size() == 1) {  // already in the goal cell: fly to its centre
        const Point3 c = g.Center(q.goal);
        points.emplace_back(c.x, c.y, c.z);
      }
      r.waypoints = DropCollinear(points);
      path_cells_ = r.summary.path;
      for (const Cell& c : path_cells_) {
        path_set_.insert(g.Id(c));
        r.cells.push_back({c.x, c.y, c.z + layer_offset_});
      }
    }
    r.wall_time_in_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return r;
  }

  const Map* view_;
  int layer_offset_;
  PlannerOptions options_;
  PlannerChoice choice_;
  Planner<Map> planner_;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  bool goal_pending_ = false;
  double last_plan_time_ = -std::numeric_limits<double>::infinity();
  std::vector<Cell> path_cells_;
  std::unordered_set<CellId> path_set_;
};

// Owns the one-layer view the 2d strategy's planner searches.
class SlicedReplanner final : public ReplanningPolicy {
 public:
  SlicedReplanner(const maps::RiskOcTree& map, int layer, const PlannerOptions& planner,
                  const PlannerChoice& choice)
      : slice_(map, layer), inner_(slice_, layer, planner, choice) {}
  std::string Name() const override { return inner_.Name() + " on layer " +
                                             std::to_string(slice_.layer()); }
  void SetGoal(const Eigen::Vector3d& goal) override { inner_.SetGoal(goal); }
  std::optional<PlanResult> OnMapUpdate(const ReplanInput& in) override {
    return inner_.OnMapUpdate(in);
  }

 private:
  LayerSlice<maps::RiskOcTree> slice_;
  FixedRateReplanner<LayerSlice<maps::RiskOcTree>> inner_;
};

}  // namespace

bool PlannerChoice::IsValid(std::string* error) const {
  std::ostringstream m;
  PlannerKind kind;
  std::string parse_error;
  if (!EnumFromString(planner, &kind, &parse_error, "planner")) {
    m << "planner: unknown planner '" << planner << "' (valid: " << ValidPlannerNames() << ")";
  } else if (max_expansions < 0) {
    m << "max_expansions = " << max_expansions << " must be >= 0 (0: no limit)";
  } else if (!(heuristic_weight >= 1.0) || !std::isfinite(heuristic_weight)) {
    m << "heuristic_weight = " << heuristic_weight << " must be finite and >= 1";
  } else if (!(rate_in_hertz > 0.0) || !std::isfinite(rate_in_hertz)) {
    m << "rate_in_hertz = " << rate_in_hertz << " must be finite and > 0";
  } else if (repair_radius_in_cells < 0 || repair_radius_in_cells > 10) {
    m << "repair_radius_in_cells = " << repair_radius_in_cells << " must be in [0, 10]";
  }
  if (m.str().empty()) return true;
  if (error) *error = m.str();
  return false;
}

std::string ValidPlannerNames() { return EnumValidValues<PlannerKind>(); }

std::unique_ptr<ReplanningPolicy> MakeReplanningPolicy(const maps::RiskOcTree& map,
                                                       const StrategyConfig& strategy,
                                                       const PlannerChoice& choice,
                                                       std::string* error) {
  if (!choice.IsValid(error)) return nullptr;
  PlannerOptions po;
  EnumFromString(choice.planner, &po.planner, nullptr);
  po.graph = strategy.graph;
  po.connectivity = Connectivity::k10;
  po.cost = strategy.cost;
  po.search.heuristic_weight =
      po.planner == PlannerKind::kWeightedAStar ? choice.heuristic_weight : 1.0;
  po.search.stop.max_expansions = choice.max_expansions;
  po.pipeline = PipelineOptions::Reference();
  po.pipeline.max_total_expansions = choice.max_expansions;
  po.pipeline.risk_heuristic = choice.risk_heuristic;
  po.search.risk_heuristic = choice.risk_heuristic;
  std::string planner_error;
  if (!po.IsValid(&planner_error)) {
    if (error) *error = "planner options: " + planner_error;
    return nullptr;
  }
  if (strategy.single_layer) {
    if (strategy.layer < 0 || strategy.layer >= map.geometry().nz()) {
      if (error) {
        *error = "strategy layer " + std::to_string(strategy.layer) + " is outside the map's " +
                 std::to_string(map.geometry().nz()) + " layers";
      }
      return nullptr;
    }
    return std::make_unique<SlicedReplanner>(map, strategy.layer, po, choice);
  }
  return std::make_unique<FixedRateReplanner<maps::RiskOcTree>>(map, 0, po, choice);
}

}  // namespace riskplan::sim
