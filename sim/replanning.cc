#include "riskplan/sim/replanning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <unordered_set>

#include "riskplan/core/option_checks.h"
#include "riskplan/planners/moves.h"
#include "riskplan/planners/planner_factory.h"

namespace riskplan::sim {

int HeadingOfVelocity(const Eigen::Vector3d& v) {
  const double h = std::hypot(v.x(), v.y());
  if (std::max(h, std::abs(v.z())) < 0.5) return kAnyHeading;
  if (std::abs(v.z()) > 2.0 * h) return v.z() > 0 ? kHeadingUp : kHeadingDown;
  const int k = static_cast<int>(std::lround(std::atan2(v.y(), v.x()) / (std::numbers::pi / 4)));
  return ((k % 8) + 8) % 8;
}

namespace {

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

std::string Number(double v);

// The search stopped on its budget (or time) without reaching the goal.
bool Truncated(const SearchSummary& s) {
  return s.status == SearchStatus::kBudgetExhausted || s.status == SearchStatus::kTimeLimit;
}

// A forward A* with no memory across calls that, stopped by its budget, returns the partial path
// to its best open vertex (planners/warm_start_astar.h, re-initialised on every call): what a
// budget-stopped one-shot A* flies (file comment of sim/replanning.h).
class PartialPathSearch {
 public:
  virtual ~PartialPathSearch() = default;
  virtual SearchSummary Solve(const SearchQuery& q) = 0;
};

template <class Graph>
class MemorylessAStar final : public PartialPathSearch {
 public:
  MemorylessAStar(std::unique_ptr<Graph> graph, const WarmStartOptions& options)
      : graph_(std::move(graph)), search_(*graph_), options_(options) {}
  SearchSummary Solve(const SearchQuery& q) override {
    search_.Initialize(q, options_);
    return search_.Solve();
  }

 private:
  std::unique_ptr<Graph> graph_;
  WarmStartAStar<Graph> search_;
  WarmStartOptions options_;
};

// What every policy does with its map view: legality, the vehicle's cell, endpoint repair, and
// turning a solved search into waypoints.
template <PlanningMap Map>
class ViewTools {
 public:
  ViewTools(const Map& view, int layer_offset, double max_cell_risk, int repair_radius)
      : view_(&view),
        layer_offset_(layer_offset),
        max_cell_risk_(max_cell_risk),
        repair_radius_(repair_radius) {}

  const Map& view() const { return *view_; }

  // A changed cell on `path` (view cells) ahead of the vehicle (from the path cell nearest to it)
  // is now above the risk ceiling.
  bool PathAheadBlocked(const std::vector<Cell>& path, const ReplanInput& in) const {
    if (path.empty() || in.changed_cells.empty()) return false;
    const GridGeometry& g = view_->geometry();
    std::size_t from = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Point3 q = g.Center(path[i]);
      const double d = (Eigen::Vector3d(q.x, q.y, q.z) - in.position_in_meters).squaredNorm();
      if (d < best) {
        best = d;
        from = i;
      }
    }
    std::unordered_set<CellId> ahead;
    for (std::size_t i = from; i < path.size(); ++i) ahead.insert(g.Id(path[i]));
    for (CellId c : ToView(in.changed_cells)) {
      if (ahead.count(c) && !WithinRiskCeiling(view_->Risk(c), max_cell_risk_)) return true;
    }
    return false;
  }

  // Every cell of `path` (view cells) from the one nearest to the vehicle on is legal now.
  bool PathAheadLegal(const std::vector<Cell>& path, const Eigen::Vector3d& position) const {
    if (path.empty()) return false;
    const GridGeometry& g = view_->geometry();
    std::size_t from = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Point3 q = g.Center(path[i]);
      const double d = (Eigen::Vector3d(q.x, q.y, q.z) - position).squaredNorm();
      if (d < best) {
        best = d;
        from = i;
      }
    }
    for (std::size_t i = from; i < path.size(); ++i) {
      if (!Legal(path[i])) return false;
    }
    return true;
  }

  bool Legal(const Cell& c) const {
    const GridGeometry& g = view_->geometry();
    return g.Contains(c) && WithinRiskCeiling(view_->Risk(g.Id(c)), max_cell_risk_);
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
    const int r = repair_radius_;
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

  // The query from the vehicle's state to the goal, endpoints repaired (recorded in *r).
  SearchQuery Query(const ReplanInput& in, const Eigen::Vector3d& goal, PlanResult* r) const {
    SearchQuery q;
    q.start = ClampedCell(in.position_in_meters);
    q.goal = ClampedCell(goal);
    q.start_heading = HeadingOfVelocity(in.velocity_in_meters_per_second);
    if (!Legal(q.start) && NearestLegal(q.start, in.position_in_meters, &q.start)) {
      r->start_repaired = true;
      q.start_heading = kAnyHeading;
    }
    if (!Legal(q.goal) && NearestLegal(q.goal, goal, &q.goal)) r->goal_repaired = true;
    r->start_cell = FullCell(q.start);
    r->goal_cell = FullCell(q.goal);
    return q;
  }

  // Waypoints and full-grid cells of a solved summary, or of a partial path (PlanResult's
  // contract).
  void FillPath(const ReplanInput& in, const SearchQuery& /*query*/, PlanResult* r) const {
    if (!r->summary.solved() && !r->partial) return;
    const GridGeometry& g = view_->geometry();
    // The polyline through the cells' centres, so that a replanned path that keeps the cells
    // keeps the line (the follower's corridor); a repaired start is flown to from where the
    // vehicle is.
    std::vector<Eigen::Vector3d> points;
    if (r->start_repaired) points.push_back(in.position_in_meters);
    for (std::size_t i = 0; i < r->summary.path.size(); ++i) {
      const Point3 c = g.Center(r->summary.path[i]);
      points.emplace_back(c.x, c.y, c.z);
    }
    if (points.size() == 1) {  // already in the goal cell: fly to its centre from here
      points.insert(points.begin(), in.position_in_meters);
    }
    r->waypoints = DropCollinear(points);
    for (const Cell& c : r->summary.path) r->cells.push_back(FullCell(c));
  }

  Cell FullCell(const Cell& c) const { return {c.x, c.y, c.z + layer_offset_}; }
  // The changed cells of the full map that lie in the view, as view ids.
  std::vector<CellId> ToView(std::span<const CellId> full) const {
    const GridGeometry& g = view_->geometry();
    const CellId offset = static_cast<CellId>(g.nx()) * g.ny() * layer_offset_;
    std::vector<CellId> out;
    out.reserve(full.size());
    for (CellId c : full) {
      if (c - offset >= 0 && c - offset < g.NumCells()) out.push_back(c - offset);
    }
    return out;
  }

 private:
  const Map* view_;
  int layer_offset_;
  double max_cell_risk_;
  int repair_radius_;
};

template <PlanningMap Map>
class FixedRateReplanner final : public ReplanningPolicy {
 public:
  // `layer_offset`: the view's layer 0 is layer `layer_offset` of the full map (0 unless 2d).
  // `fallback`: the memoryless A* of a budget-stopped astar (nullptr for other planners).
  FixedRateReplanner(const Map& view, int layer_offset, const PlannerOptions& planner,
                     const PlannerChoice& choice, std::unique_ptr<PartialPathSearch> fallback)
      : tools_(view, layer_offset, planner.cost.max_cell_risk, choice.repair_radius_in_cells),
        options_(planner),
        choice_(choice),
        planner_(view, planner),
        fallback_(std::move(fallback)) {}

  std::string Name() const override {
    return std::string(EnumToString(options_.planner)) + "@" + Number(choice_.rate_in_hertz) + "Hz";
  }

  void SetGoal(const Eigen::Vector3d& goal) override {
    goal_ = goal;
    goal_pending_ = true;
    path_cells_.clear();
    path_complete_ = false;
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
    const auto wall_start = std::chrono::steady_clock::now();
    PlanResult r;
    r.trigger = trigger;
    const SearchQuery q = tools_.Query(in, goal_, &r);
    r.summary = planner_.Solve(q);
    if (fallback_ && Truncated(r.summary)) {
      FlyWhenTruncated(in, q, trigger, &r);
    } else {
      tools_.FillPath(in, q, &r);
      path_cells_ = r.summary.solved() ? r.summary.path : std::vector<Cell>{};
      path_complete_ = r.summary.solved();
    }
    r.wall_time_in_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return r;
  }

 private:
  bool PathBlocked(const ReplanInput& in) const { return tools_.PathAheadBlocked(path_cells_, in); }

  // A budget-stopped A* (file comment of sim/replanning.h): keep a complete path that is still
  // legal ahead (at the rate the mission keeps flying it when the plan has no waypoints), or fly
  // the memoryless A*'s partial path.
  void FlyWhenTruncated(const ReplanInput& in, const SearchQuery& q, PlanTrigger trigger,
                        PlanResult* r) {
    if (trigger == PlanTrigger::kRate && path_complete_ &&
        tools_.PathAheadLegal(path_cells_, in.position_in_meters)) {
      return;
    }
    SearchSummary p = fallback_->Solve(q);
    p.expansions += r->summary.expansions;
    p.heap_pushes += r->summary.heap_pushes;
    p.heap_pops += r->summary.heap_pops;
    p.time_in_seconds += r->summary.time_in_seconds;
    if (p.solved() || (Truncated(p) && !p.path.empty())) {
      r->partial = !p.solved();
      r->summary = std::move(p);
      tools_.FillPath(in, q, r);
      path_cells_ = r->summary.path;
      path_complete_ = r->summary.solved();
    } else {
      r->summary.expansions = p.expansions;
      path_cells_.clear();
      path_complete_ = false;
    }
  }

  ViewTools<Map> tools_;
  PlannerOptions options_;
  PlannerChoice choice_;
  Planner<Map> planner_;
  std::unique_ptr<PartialPathSearch> fallback_;
  bool path_complete_ = false;  // path_cells_ reach the goal (a solved plan)
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  bool goal_pending_ = false;
  double last_plan_time_ = -std::numeric_limits<double>::infinity();
  std::vector<Cell> path_cells_;
};

// An incremental (or warm-started, or anytime) search from planners/planner_registry.h, repaired on
// every map update: a new goal (or a goal cell moved by the repair) starts a new search; otherwise
// the start moves to the vehicle's cell, the changed cells are fed in, and Solve continues the
// previous search. An interrupted Solve (budget) continues at the next update.
template <PlanningMap Map, class Graph>
class IncrementalReplanner final : public ReplanningPolicy {
 public:
  IncrementalReplanner(const Map& view, int layer_offset, std::unique_ptr<Graph> graph,
                       PlannerKind kind, const ReplannerOptions& options, double max_cell_risk,
                       const PlannerChoice& choice)
      : tools_(view, layer_offset, max_cell_risk, choice.repair_radius_in_cells),
        graph_(std::move(graph)),
        kind_(kind),
        options_(options),
        rate_in_hertz_(choice.incremental_rate_in_hertz),
        replan_when_path_blocked_(choice.replan_when_path_blocked),
        learns_when_truncated_(kind == PlannerKind::kAdaptiveAStar ||
                               kind == PlannerKind::kMultipathAStar) {}

  std::string Name() const override {
    return std::string(EnumToString(kind_)) + " on the " + Graph::kName + " graph, " +
           (rate_in_hertz_ > 0 ? "at " + Number(rate_in_hertz_) + " Hz" : "every map update");
  }

  void SetGoal(const Eigen::Vector3d& goal) override {
    goal_ = goal;
    goal_pending_ = true;
  }

  std::optional<PlanResult> OnMapUpdate(const ReplanInput& in) override {
    // With a rate: collect the changed cells until a repair is due (file comment of
    // PlannerChoice::incremental_rate_in_hertz).
    PlanTrigger waited = PlanTrigger::kMapUpdate;
    if (rate_in_hertz_ > 0 && !goal_pending_ && planner_) {
      pending_.insert(pending_.end(), in.changed_cells.begin(), in.changed_cells.end());
      if (in.time_in_seconds - last_plan_time_ >= 1.0 / rate_in_hertz_ - 1e-9) {
        waited = PlanTrigger::kRate;
      } else if (replan_when_path_blocked_ && tools_.PathAheadBlocked(path_cells_, in)) {
        waited = PlanTrigger::kPathBlocked;
      } else {
        return std::nullopt;
      }
    }
    const auto wall_start = std::chrono::steady_clock::now();
    PlanResult r;
    const SearchQuery q = tools_.Query(in, goal_, &r);
    if (goal_pending_ || !planner_ || !(planner_->query().goal == q.goal)) {
      r.trigger = PlanTrigger::kNewGoal;
      planner_ = MakeReplanningPlanner(kind_, *graph_, q, options_);
      goal_pending_ = false;
    } else {
      r.trigger = waited;
      planner_->MoveStart(q.start, q.start_heading);
      std::vector<CellId> changed;
      if (rate_in_hertz_ > 0) {
        std::sort(pending_.begin(), pending_.end());
        pending_.erase(std::unique(pending_.begin(), pending_.end()), pending_.end());
        changed = tools_.ToView(pending_);
      } else {
        changed = tools_.ToView(in.changed_cells);
      }
      planner_->NotifyCellsChanged(changed);
    }
    pending_.clear();
    last_plan_time_ = in.time_in_seconds;
    r.summary = planner_->Solve();
    // Adaptive A* and MPGAA* return the partial path of a budget-stopped search (file comment).
    r.partial = learns_when_truncated_ && Truncated(r.summary) && !r.summary.path.empty();
    tools_.FillPath(in, q, &r);
    if (rate_in_hertz_ > 0) {
      path_cells_ = r.summary.solved() || r.partial ? r.summary.path : std::vector<Cell>{};
    }
    r.wall_time_in_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return r;
  }

 private:
  ViewTools<Map> tools_;
  std::unique_ptr<Graph> graph_;
  PlannerKind kind_;
  ReplannerOptions options_;
  std::unique_ptr<ReplanningPlanner> planner_;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  bool goal_pending_ = false;
  double rate_in_hertz_ = 0.0;  // 0: every map update
  bool replan_when_path_blocked_ = true;
  bool learns_when_truncated_ = false;
  double last_plan_time_ = -std::numeric_limits<double>::infinity();
  std::vector<CellId> pending_;  // full-map cells changed since the last repair
  std::vector<Cell> path_cells_;
};

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Owns the one-layer view the 2d strategy's planner searches, and the policy on it.
class SlicedPolicy final : public ReplanningPolicy {
 public:
  SlicedPolicy(const maps::RiskOcTree& map, int layer)
      : slice_(std::make_unique<LayerSlice<maps::RiskOcTree>>(map, layer)) {}
  const LayerSlice<maps::RiskOcTree>& slice() const { return *slice_; }
  void SetInner(std::unique_ptr<ReplanningPolicy> inner) { inner_ = std::move(inner); }
  std::string Name() const override {
    return inner_->Name() + " (on layer " + std::to_string(slice_->layer()) + ")";
  }
  void SetGoal(const Eigen::Vector3d& goal) override { inner_->SetGoal(goal); }
  std::optional<PlanResult> OnMapUpdate(const ReplanInput& in) override {
    return inner_->OnMapUpdate(in);
  }

 private:
  std::unique_ptr<LayerSlice<maps::RiskOcTree>> slice_;
  std::unique_ptr<ReplanningPolicy> inner_;
};

// A planner that replans on every map update: one the registry offers for a mission that has no
// one-shot form (one-shot planners, "astar" among them, replan at the fixed rate).
bool IncrementalKind(const std::string& name, PlannerKind* kind) {
  return PlannerFromString(name, PlannerUse::kMission, kind, nullptr) && !TraitsOf(*kind).one_shot;
}

template <PlanningMap Map>
std::unique_ptr<ReplanningPolicy> MakePolicyOn(const Map& view, int layer_offset,
                                               const StrategyConfig& strategy,
                                               const PlannerOptions& po,
                                               const PlannerChoice& choice) {
  PlannerKind kind;
  if (!IncrementalKind(choice.planner, &kind)) {
    std::unique_ptr<PartialPathSearch> fallback;
    if (po.planner == PlannerKind::kAStar) {
      WarmStartOptions wo;
      wo.mode = WarmStart::kAdaptive;
      wo.smoothness_heuristic = po.search.smoothness_heuristic;
      wo.risk_heuristic = po.search.risk_heuristic;
      wo.stop.max_expansions = choice.max_expansions;
      if (strategy.graph == GraphKind::kPose) {
        using G = PoseGraph<Map>;
        fallback =
            std::make_unique<MemorylessAStar<G>>(std::make_unique<G>(view, strategy.cost), wo);
      } else if (strategy.graph == GraphKind::k2D) {
        using G = GridGraph2D<Map>;
        fallback = std::make_unique<MemorylessAStar<G>>(
            std::make_unique<G>(view, strategy.cost, po.layer), wo);
      } else {
        using G = CellGraph3D<Map>;
        fallback = std::make_unique<MemorylessAStar<G>>(
            std::make_unique<G>(view, strategy.cost, Connectivity::k10), wo);
      }
    }
    return std::make_unique<FixedRateReplanner<Map>>(view, layer_offset, po, choice,
                                                     std::move(fallback));
  }
  ReplannerOptions ro;
  ro.stop.max_expansions = choice.max_expansions;
  // The same heuristic as the one-shot A* of a mission (Adaptive A*, MPGAA*; the others ignore
  // it, planners/planner_factory.h).
  ro.risk_heuristic = choice.risk_heuristic;
  if (strategy.graph == GraphKind::kPose) {
    using G = PoseGraph<Map>;
    return std::make_unique<IncrementalReplanner<Map, G>>(
        view, layer_offset, std::make_unique<G>(view, strategy.cost), kind, ro,
        strategy.cost.max_cell_risk, choice);
  }
  using G = CellGraph3D<Map>;
  return std::make_unique<IncrementalReplanner<Map, G>>(
      view, layer_offset, std::make_unique<G>(view, strategy.cost, Connectivity::k10), kind, ro,
      strategy.cost.max_cell_risk, choice);
}

}  // namespace

bool PlannerChoice::IsValid(std::string* error) const {
  std::ostringstream m;
  PlannerKind kind;
  if (!PlannerFromString(planner, PlannerUse::kMission, &kind, nullptr)) {
    m << "planner: unknown planner '" << planner << "' (valid: " << ValidPlannerNames() << ")";
  } else if (max_expansions < 0) {
    m << "max_expansions = " << max_expansions << " must be >= 0 (0: no limit)";
  } else if (!(heuristic_weight >= 1.0) || !std::isfinite(heuristic_weight)) {
    m << "heuristic_weight = " << heuristic_weight << " must be finite and >= 1";
  } else if (!(rate_in_hertz > 0.0) || !std::isfinite(rate_in_hertz)) {
    m << "rate_in_hertz = " << rate_in_hertz << " must be finite and > 0";
  } else if (!(incremental_rate_in_hertz >= 0.0) || !std::isfinite(incremental_rate_in_hertz)) {
    m << "incremental_rate_in_hertz = " << incremental_rate_in_hertz
      << " must be finite and >= 0 (0: every map update)";
  } else if (repair_radius_in_cells < 0 || repair_radius_in_cells > 10) {
    m << "repair_radius_in_cells = " << repair_radius_in_cells << " must be in [0, 10]";
  }
  return FinishOptionChecks(m, error);
}

std::string ValidPlannerNames() { return PlannerNames(PlannerUse::kMission); }

bool IsPlannerName(const std::string& name) {
  PlannerKind kind;
  return PlannerFromString(name, PlannerUse::kMission, &kind, nullptr);
}

std::unique_ptr<ReplanningPolicy> MakeReplanningPolicy(const maps::RiskOcTree& map,
                                                       const StrategyConfig& strategy,
                                                       const PlannerChoice& choice,
                                                       std::string* error) {
  if (!choice.IsValid(error)) return nullptr;
  PlannerOptions po;
  if (!PlannerFromString(choice.planner, PlannerUse::kOneShot, &po.planner, nullptr)) {
    po.planner = PlannerKind::kAStar;
  }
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
    auto sliced = std::make_unique<SlicedPolicy>(map, strategy.layer);
    sliced->SetInner(MakePolicyOn(sliced->slice(), strategy.layer, strategy, po, choice));
    return sliced;
  }
  return MakePolicyOn(map, 0, strategy, po, choice);
}

}  // namespace riskplan::sim
