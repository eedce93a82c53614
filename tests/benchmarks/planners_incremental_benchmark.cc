// One repair after one simulated sensor update, per replanning search, against A* from scratch on
// the same problems.
//
// A track is a navigation recorded once with D* Lite (navigation/navigation_2d.h): an agent with
// the free-space assumption walks from start to goal, sensing the true map within a radius after
// every move. Every benchmark replays the same track: per iteration the agent moves to the next
// recorded pose, the map senses there (not timed: the map's cost, the same for every planner),
// and the planner under test gets MoveStart + NotifyCellsChanged + Solve (timed). So all planners
// answer exactly the same sequence of problems; at the end of the track the replay starts over
// (not timed). Counters are per repair: expansions, heap operations, key updates, changed cells,
// and the median and 95th percentile of the repairs' thread CPU times.
//
//   2-D: MovingAI random512-20-0, its last scenario (the longest bucket), sensor radius 10.
//   pose: a seeded 48 x 48 x 10 city of box buildings, pose-lifted graph with asymmetric vertical
//         costs, risk and turn costs, sensor ball radius 6.
//
// Run: build-dstar/bin/planners_incremental_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>

#include "riskplan/core/cpu_clock.h"
#include "riskplan/core/io/movingai.h"
#include "riskplan/navigation/navigation_2d.h"
#include "riskplan/planners/grid_graph_2d.h"
#include "riskplan/planners/pose_graph.h"

namespace riskplan {
namespace {

struct Track {
  VoxelGrid truth;
  RiskModelOptions risk;
  CostModelOptions cost;
  SearchQuery query;
  int sensor_radius = 10;
  bool layer_only = true;
  std::vector<std::pair<Cell, int>> poses;  // recorded trajectory, start first
};

template <class Graph>
std::unique_ptr<Graph> MakeGraph(const DenseRiskMap& map, const CostModelOptions& cost) {
  if constexpr (Graph::kHasHeadings) {
    return std::make_unique<Graph>(map, cost);
  } else {
    return std::make_unique<Graph>(map, cost, 0);
  }
}

template <class Graph>
void Record(Track* t) {
  DenseRiskMap believed(VoxelGrid(t->truth.geometry()), t->risk);
  auto graph = MakeGraph<Graph>(believed, t->cost);
  NavigationOptions no;
  no.sensor_radius_in_cells = t->sensor_radius;
  const NavigationResult r = Navigate(
      t->truth, believed, *graph, t->query,
      [&](const SearchQuery& q) {
        return MakeReplanningPlanner(PlannerKind::kDStarLite, *graph, q, {});
      },
      no);
  t->poses = r.trajectory;
}

const Track& Track2D() {
  static const Track track = [] {
    Track t;
    const std::string map = std::string(RISKPLAN_TEST_DATA_DIR) + "/movingai/2d/random512-20-0.map";
    std::string error;
    if (!LoadMovingAiMap(map, &t.truth, &error)) throw std::runtime_error(error);
    MovingAiScenarioFile scen;
    if (!LoadMovingAiScenarios(map + ".scen", &scen, &error)) throw std::runtime_error(error);
    t.query = SearchQuery{scen.scenarios.back().start, kAnyHeading, scen.scenarios.back().goal};
    t.cost = CostModelOptions::Distance();
    t.sensor_radius = 10;
    Record<GridGraph2D<DenseRiskMap>>(&t);
    return t;
  }();
  return track;
}

const Track& TrackPose() {
  static const Track track = [] {
    Track t;
    const int nx = 48, ny = 48, nz = 10;
    t.truth = VoxelGrid(GridGeometry(nx, ny, nz, 1.0));
    t.truth.FillKnown(0.0f);
    std::mt19937_64 rng(2026);
    for (int b = 0; b < 40; ++b) {  // box buildings
      const int x0 = static_cast<int>(rng() % (nx - 6)) + 3,
                y0 = static_cast<int>(rng() % (ny - 6)) + 3;
      const int w = 2 + static_cast<int>(rng() % 5), d = 2 + static_cast<int>(rng() % 5);
      const int h = 3 + static_cast<int>(rng() % (nz - 2));
      for (int z = 0; z < h; ++z)
        for (int y = y0; y < std::min(ny, y0 + d); ++y)
          for (int x = x0; x < std::min(nx, x0 + w); ++x)
            t.truth.SetKnown(t.truth.geometry().Id(x, y, z), 1.0f);
    }
    const Cell start{1, 1, 1}, goal{nx - 2, ny - 2, 2};
    t.truth.SetKnown(t.truth.geometry().Id(start), 0.0f);
    t.truth.SetKnown(t.truth.geometry().Id(goal), 0.0f);
    t.risk.neighbour_risk = 0.02;
    t.risk.ground_is_occupied = true;
    t.cost.horizontal_cost_per_meter = 1.0;
    t.cost.up_cost_per_meter = 3.0;
    t.cost.down_cost_per_meter = 0.7;
    t.cost.risk_weight = 20.0;
    t.cost.max_cell_risk = 0.5;
    t.cost.turn = TurnCosts{0.3, 1.1, 2.5, 4.0, 0.8};
    t.query = SearchQuery{start, 0, goal};
    t.sensor_radius = 6;
    t.layer_only = false;
    Record<PoseGraph<DenseRiskMap>>(&t);
    return t;
  }();
  return track;
}

template <class Graph>
void BM_Repair(benchmark::State& state, const Track& (*track_fn)(), PlannerKind kind,
               bool restart_schedule = true, bool binary_heap_dstar = false) {
  const Track& t = track_fn();
  if (t.poses.size() < 3) {
    state.SkipWithError("the recorded track is too short");
    return;
  }
  std::unique_ptr<DenseRiskMap> believed;
  std::unique_ptr<Graph> graph;
  std::unique_ptr<ReplanningPlanner> planner;
  ReplannerOptions ro;
  ro.anytime.restart_schedule_after_changes = restart_schedule;
  ro.anytime.restart_min_changed_cells = 0;  // `restart`: after every change, however small
  std::size_t next = 0;
  auto restart = [&] {
    planner.reset();
    graph.reset();
    believed = std::make_unique<DenseRiskMap>(VoxelGrid(t.truth.geometry()), t.risk);
    graph = MakeGraph<Graph>(*believed, t.cost);
    SenseBall(t.truth, *believed, t.query.start, t.sensor_radius, t.layer_only);
    if (binary_heap_dstar) {
      auto p = std::make_unique<ReplanningAdapter<DStarLite<Graph, 2>>>(*graph);
      p->planner().Initialize(t.query, DStarLiteOptions{});
      planner = std::move(p);
    } else {
      planner = MakeReplanningPlanner(kind, *graph, t.query, ro);
    }
    planner->Solve();
    next = 1;
  };
  restart();
  double expansions = 0, heap = 0, keys = 0, changed = 0, rhs = 0, repairs = 0;
  std::vector<double> repair_cpu;
  for (auto _ : state) {
    state.PauseTiming();
    if (next >= t.poses.size()) restart();
    const auto& [cell, heading] = t.poses[next++];
    const std::vector<CellId> cells =
        SenseBall(t.truth, *believed, cell, t.sensor_radius, t.layer_only);
    state.ResumeTiming();
    const double cpu0 = ThreadCpuSeconds();
    planner->MoveStart(cell, heading);
    planner->NotifyCellsChanged(cells);
    const SearchSummary s = planner->Solve();
    benchmark::DoNotOptimize(s.cost);
    repair_cpu.push_back(ThreadCpuSeconds() - cpu0);
    expansions += static_cast<double>(s.expansions);
    heap += static_cast<double>(s.HeapOperations());
    keys += static_cast<double>(s.key_updates);
    changed += static_cast<double>(s.changed_cells);
    rhs += static_cast<double>(s.rhs_updates);
    repairs += 1;
  }
  state.counters["expansions"] = benchmark::Counter(expansions / repairs);
  state.counters["heap_ops"] = benchmark::Counter(heap / repairs);
  state.counters["key_updates"] = benchmark::Counter(keys / repairs);
  state.counters["rhs_updates"] = benchmark::Counter(rhs / repairs);
  state.counters["changed_cells"] = benchmark::Counter(changed / repairs);
  state.counters["track_moves"] = benchmark::Counter(static_cast<double>(t.poses.size() - 1));
  // Per-repair CPU time of this thread (robust to other processes on the machine), in us.
  std::sort(repair_cpu.begin(), repair_cpu.end());
  if (!repair_cpu.empty()) {
    state.counters["median_cpu_us"] = 1e6 * repair_cpu[repair_cpu.size() / 2];
    state.counters["p95_cpu_us"] = 1e6 * repair_cpu[repair_cpu.size() * 95 / 100];
  }
}

// `restart`: Anytime D* goes back to the first weight after every change (the pipeline's
// behaviour) or, false, keeps the final weight once the schedule has run (then it repairs like
// D* Lite, with the inflated keys' bookkeeping).
// `binary`: D* Lite with a binary instead of a 4-ary heap.
void BM_Repair2D(benchmark::State& state, PlannerKind kind, bool restart = true,
                 bool binary = false) {
  BM_Repair<GridGraph2D<DenseRiskMap>>(state, Track2D, kind, restart, binary);
}
void BM_RepairPose(benchmark::State& state, PlannerKind kind, bool restart = true,
                   bool binary = false) {
  BM_Repair<PoseGraph<DenseRiskMap>>(state, TrackPose, kind, restart, binary);
}

#define RISKPLAN_REPAIR_BENCHMARKS(FN)                                                             \
  BENCHMARK_CAPTURE(FN, astar_from_scratch, PlannerKind::kAStar)->Unit(benchmark::kMicrosecond);   \
  BENCHMARK_CAPTURE(FN, backward_astar_from_scratch, PlannerKind::kBackwardAStar)                  \
      ->Unit(benchmark::kMicrosecond);                                                             \
  BENCHMARK_CAPTURE(FN, dstar_lite, PlannerKind::kDStarLite)->Unit(benchmark::kMicrosecond);       \
  BENCHMARK_CAPTURE(FN, dstar_lite_binary_heap, PlannerKind::kDStarLite, true, true)               \
      ->Unit(benchmark::kMicrosecond);                                                             \
  BENCHMARK_CAPTURE(FN, adaptive_astar, PlannerKind::kAdaptiveAStar)                               \
      ->Unit(benchmark::kMicrosecond);                                                             \
  BENCHMARK_CAPTURE(FN, mpgaa, PlannerKind::kMultipathAStar)->Unit(benchmark::kMicrosecond);       \
  BENCHMARK_CAPTURE(FN, ara_from_scratch, PlannerKind::kAraStar)->Unit(benchmark::kMicrosecond);   \
  BENCHMARK_CAPTURE(FN, anytime_dstar, PlannerKind::kAnytimeDStar)->Unit(benchmark::kMicrosecond); \
  BENCHMARK_CAPTURE(FN, anytime_dstar_keep_weight, PlannerKind::kAnytimeDStar, false)              \
      ->Unit(benchmark::kMicrosecond)

RISKPLAN_REPAIR_BENCHMARKS(BM_Repair2D);
RISKPLAN_REPAIR_BENCHMARKS(BM_RepairPose);

}  // namespace
}  // namespace riskplan

BENCHMARK_MAIN();
