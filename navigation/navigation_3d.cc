#include "riskplan/navigation/navigation_3d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "riskplan/core/cpu_clock.h"
#include "riskplan/core/statistics.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/pose_graph.h"
#include "riskplan/planners/staged_pipeline.h"

namespace riskplan::experiments {
namespace {

using Map = maps::RiskOcTree;
using Graph = PoseGraph<Map>;

std::unique_ptr<ReplanningPlanner> MakePlanner(PlannerKind p, const Graph& graph,
                                               const SearchQuery& q, const Navigation3DOptions& o) {
  ReplannerOptions ro;
  ro.anytime = o.anytime;
  ro.stop = o.anytime.stop;
  ro.defer_distant_changes = o.defer_distant_changes;
  return MakeReplanningPlanner(p, graph, q, ro);
}

// One camera frame from the centre of `cell`, looking level along `yaw`, into `map`.
void Sense(const NavigationWorld& w, sim::DepthCamera& camera, const Cell& cell, double yaw,
           sim::DepthFrame& frame, Map& map) {
  const Point3 c = w.grid().Center(cell);
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  camera.Capture(w.scene(), Eigen::Vector3d(c.x, c.y, c.z), heading, 0.0, &frame);
  map.InsertScan(frame.ToScan());
}

double YawOfHeading(int heading, double previous) {
  const Move& m = kHeadingMoves[static_cast<std::size_t>(heading)];
  if (m.dx == 0 && m.dy == 0) return previous;
  return std::atan2(static_cast<double>(m.dy), static_cast<double>(m.dx));
}

bool Matches(const SearchSummary& s, const SearchSummary& fresh) {
  if (s.status != fresh.status) return false;
  if (!s.solved()) return true;
  const double tol = 1e-9 * std::max(1.0, fresh.cost);
  if (s.quality == ResultQuality::kExact) return std::abs(s.cost - fresh.cost) <= tol;
  if (s.quality == ResultQuality::kBoundedSuboptimal) {
    return s.cost >= fresh.cost - tol && s.cost <= s.suboptimality_bound * fresh.cost + tol;
  }
  return s.cost >= fresh.cost - tol;  // heuristic: only "not better than optimal"
}

// The shared-belief loop of the file comment of navigation_3d.h, for `planners` (the first
// drives). Appends one track per planner to `result`.
void RunShared(const NavigationWorld& w, const Problem3D& problem,
               const std::vector<PlannerKind>& planners, const Navigation3DOptions& o,
               std::uint64_t seed, Navigation3DResult* result) {
  maps::RiskOcTreeOptions to;
  to.planning_grid = w.grid();
  to.risk = w.strategy().risk;
  to.sensor = o.map_sensor;
  Map map(o.octomap_resolution_in_meters, to);
  const Graph graph(map, w.strategy().cost);
  BestFirstSearch<Graph> fresh(graph);
  sim::DepthCameraOptions co = o.camera;
  co.seed = seed;
  sim::DepthCamera camera(co);
  sim::DepthFrame frame;

  const std::size_t first = result->planners.size();
  double yaw = std::atan2(static_cast<double>(problem.goal.y - problem.start.y),
                          static_cast<double>(problem.goal.x - problem.start.x));
  auto sense = [&](const Cell& c) {
    const double t0 = ThreadCpuSeconds();
    Sense(w, camera, c, yaw, frame, map);
    std::vector<CellId> changed = map.Finalize();
    result->sensing_cpu_seconds += ThreadCpuSeconds() - t0;
    ++result->frames;
    return changed;
  };
  std::vector<CellId> changed = sense(problem.start);
  const SearchQuery q0{problem.start, kAnyHeading, problem.goal};
  std::vector<std::unique_ptr<ReplanningPlanner>> live;
  for (PlannerKind p : planners) {
    live.push_back(MakePlanner(p, graph, q0, o));
    PlannerTrack t;
    t.planner = p;
    result->planners.push_back(std::move(t));
  }
  std::vector<std::pair<Cell, int>> trajectory{{problem.start, kAnyHeading}};
  NavigationOutcome outcome = NavigationOutcome::kFailed;
  std::string message;
  std::int64_t moves = 0;
  double distance = 0.0, cost_travelled = 0.0;
  bool moved = false;
  const double resolution = w.grid().resolution();
  for (;;) {
    SearchSummary driver;
    SearchSummary check;
    if (o.verify) {
      const SearchQuery now{trajectory.back().first, trajectory.back().second, problem.goal};
      check = fresh.Solve(now, SearchOptions{});
    }
    for (std::size_t i = 0; i < live.size(); ++i) {
      ReplanningPlanner& p = *live[i];
      const double t0 = ThreadCpuSeconds();
      if (moved) {
        p.MoveStart(trajectory.back().first, trajectory.back().second);
        p.NotifyCellsChanged(changed);
      }
      SearchSummary s = p.Solve();
      ReplanSample r;
      r.cpu_seconds = ThreadCpuSeconds() - t0;
      r.status = s.status;
      r.wall_seconds = s.time_in_seconds;
      r.expansions = s.expansions;
      r.heap_operations = s.HeapOperations();
      r.key_updates = s.key_updates;
      r.rhs_updates = s.rhs_updates;
      r.weight_changes = s.weight_changes;
      r.rekeyed = s.rekeyed;
      r.changed_cells = static_cast<std::int64_t>(changed.size());
      r.cost = s.cost;
      if (o.verify && !Matches(s, check)) r.mismatch = true;
      PlannerTrack& t = result->planners[first + i];
      t.mismatches += r.mismatch;
      t.replans.push_back(r);
      if (i == 0) driver = std::move(s);
    }
    if (!driver.solved()) {
      outcome = driver.status == SearchStatus::kNoPath         ? NavigationOutcome::kUnreachable
                : driver.status == SearchStatus::kInvalidStart ? NavigationOutcome::kInvalidStart
                                                               : NavigationOutcome::kFailed;
      message = driver.message;
      break;
    }
    if (driver.vertices.size() < 2) {
      outcome = NavigationOutcome::kReachedGoal;
      break;
    }
    if (moves >= o.max_moves) {
      outcome = NavigationOutcome::kMoveLimit;
      message = "gave up after " + std::to_string(o.max_moves) + " moves";
      break;
    }
    const VertexId from = driver.vertices[0], to_vertex = driver.vertices[1];
    double edge = std::numeric_limits<double>::infinity();
    graph.ForEachSuccessor(from, [&](VertexId v, double c) {
      if (v == to_vertex) edge = std::min(edge, c);
    });
    cost_travelled += edge;
    const Cell a = driver.path[0], b = driver.path[1];
    distance +=
        resolution * std::sqrt(double((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                                      (b.z - a.z) * (b.z - a.z)));
    ++moves;
    const int heading = Graph::HeadingOf(to_vertex);
    yaw = YawOfHeading(heading, yaw);
    trajectory.emplace_back(b, heading);
    moved = true;
    changed = sense(b);
  }
  for (std::size_t i = first; i < result->planners.size(); ++i) {
    PlannerTrack& t = result->planners[i];
    t.outcome = outcome;
    t.message = message;
    t.moves = moves;
    t.distance_in_meters = distance;
    t.cost_travelled = cost_travelled;
  }
  if (first == 0) result->trajectory = std::move(trajectory);
}

TimeStats Stats(const PlannerTrack& t, bool cpu) {
  TimeStats s;
  std::vector<double> v;
  for (const ReplanSample& r : t.replans) {
    const double x = cpu ? r.cpu_seconds : r.wall_seconds;
    v.push_back(x);
    s.total += x;
    s.max = std::max(s.max, x);
  }
  s.median = NearestRankPercentile(v, 0.5);
  s.p95 = NearestRankPercentile(v, 0.95);
  return s;
}

}  // namespace

Navigation3DResult RunNavigation3D(const NavigationWorld& world, const Problem3D& problem,
                                   const Navigation3DOptions& options, std::uint64_t seed) {
  Navigation3DResult result;
  if (!options.own_agents) {
    RunShared(world, problem, options.planners, options, seed, &result);
  } else {
    for (PlannerKind p : options.planners) RunShared(world, problem, {p}, options, seed, &result);
  }
  return result;
}

double NearestRankPercentile(std::vector<double> v, double p) {
  return v.empty() ? 0.0 : Percentile(std::move(v), p);
}

TimeStats CpuTimes(const PlannerTrack& track) { return Stats(track, true); }
TimeStats WallTimes(const PlannerTrack& track) { return Stats(track, false); }

PlannerKind BaselineOf(PlannerKind p) {
  return p == PlannerKind::kAnytimeDStar || p == PlannerKind::kAraStar ? PlannerKind::kStaged
                                                                       : PlannerKind::kAStar;
}

}  // namespace riskplan::experiments
