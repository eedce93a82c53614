// A* expansions per second (CPU time) of the static search core on the MovingAI benchmarks and
// on the pose-lifted graph with the full cost model. Each benchmark builds its map and query list
// once, then every iteration runs all queries with one reused BestFirstSearch (state reset
// lazily by generation stamps, as in `riskplan scenarios`).
//
//   build-io/bin/planners_astar_benchmark --benchmark_counters_tabular=true
//
// (a) 2-D: GridGraph2D, 8-connected, CostModelOptions::Distance(), one benchmark per shipped map.
//     Every scenario of arena and lak303d; the large files by stride (`every<k>`: scenarios
//     0, k, 2k, ...), since all of maze512-4-0 is ~10^9 expansions (minutes per iteration).
// (b) 3-D: CellGraph3D, 26-connected, Distance(): all of Simple, every 100th scenario of DA1.
// (c) Pose-lifted graph (cell x 10 headings) with tests/support/graph_cases.h FullCostModel
//     (c_u 3, c_d 0.7, lambda 20, quadratic-ish turn costs, ceiling 0.5) and a risk model with
//     p_n = 0.02 (6-neighbourhood) and a height prior (0.2 below 2 m, 0.05 above), on
//     * lak303d extruded to 8 layers of 1 m: obstacles fill every layer, layers 0-4 are observed
//       (known free / occupied), layers 5-7 never observed (the prior applies), queries are the
//       lak303d scenarios (every 20th) from layer 1 to layer 2;
//     * Simple.3dmap (all cells observed), every 10th scenario.
// (d) Tie-breaking among equal f (SearchOptions::tie_breaking, DStarLiteOptions::tie_breaking):
//     A* and D* Lite's first search on arena (all scenarios) and lak303d (every 5th scenario),
//     A* on Simple (every 5th), under each rule; the counters add re-openings (0 with these
//     consistent heuristics).
// Counters: expansions_per_s (expansions / CPU second, the figure the speed targets are for),
// expansions and solved per iteration, and the number of queries.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "riskplan/core/io/movingai.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/dstar_lite.h"
#include "riskplan/planners/grid_graph_2d.h"
#include "riskplan/planners/pose_graph.h"
#include "tests/support/graph_cases.h"

namespace riskplan {
namespace {

const std::string kData = std::string(RISKPLAN_TEST_DATA_DIR) + "/movingai/";

struct Workload {
  std::unique_ptr<DenseRiskMap> map;
  std::vector<SearchQuery> queries;
  std::string error;  // non-empty: loading failed
};

std::vector<SearchQuery> Queries(const MovingAiScenarioFile& scen, int stride, int start_z,
                                 int goal_z) {
  std::vector<SearchQuery> out;
  for (std::size_t i = 0; i < scen.scenarios.size(); i += static_cast<std::size_t>(stride)) {
    const MovingAiScenario& s = scen.scenarios[i];
    SearchQuery q{s.start, kAnyHeading, s.goal};
    if (start_z >= 0) q.start.z = start_z;
    if (goal_z >= 0) q.goal.z = goal_z;
    out.push_back(q);
  }
  return out;
}

// Loads a MovingAI map and its scenarios; `risk` for the DenseRiskMap. Cached per key, since
// several benchmarks share a map and DA1 takes a second to load.
const Workload& MovingAi(const std::string& file, int stride, const RiskModelOptions& risk,
                         const std::string& key) {
  static std::map<std::string, Workload> cache;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  Workload& w = cache[key];
  const bool three_d = file.find(".3dmap") != std::string::npos;
  VoxelGrid grid;
  MovingAiScenarioFile scen;
  const std::string map_path = kData + file;
  if (!(three_d ? LoadMovingAi3DMap(map_path, &grid, &w.error)
                : LoadMovingAiMap(map_path, &grid, &w.error)) ||
      !LoadMovingAiScenarios(map_path + (three_d ? ".3dscen" : ".scen"), &scen, &w.error)) {
    return w;
  }
  w.queries = Queries(scen, stride, -1, -1);
  w.map = std::make_unique<DenseRiskMap>(std::move(grid), risk);
  return w;
}

RiskModelOptions BenchmarkRisk() {
  RiskModelOptions r;
  r.neighbour_risk = 0.02;
  r.neighbourhood = Neighbourhood::k6;
  r.height_prior = HeightPrior{{0.0, 2.0}, {0.2, 0.05}};
  return r;
}

// lak303d extruded to `layers` layers; layers >= `observed_layers` are never observed.
const Workload& ExtrudedLak303d(int layers, int observed_layers, int stride) {
  static Workload w;
  if (w.map || !w.error.empty()) return w;
  VoxelGrid flat;
  MovingAiScenarioFile scen;
  if (!LoadMovingAiMap(kData + "2d/lak303d.map", &flat, &w.error) ||
      !LoadMovingAiScenarios(kData + "2d/lak303d.map.scen", &scen, &w.error)) {
    return w;
  }
  const GridGeometry& f = flat.geometry();
  VoxelGrid grid(GridGeometry(f.nx(), f.ny(), layers, 1.0));
  const GridGeometry& g = grid.geometry();
  for (int z = 0; z < layers; ++z)
    for (int y = 0; y < f.ny(); ++y)
      for (int x = 0; x < f.nx(); ++x) {
        const bool blocked = flat.IsOccupied(f.Id(x, y, 0));
        if (blocked) {
          grid.SetKnown(g.Id(x, y, z), 1.0f);
        } else if (z < observed_layers) {
          grid.SetKnown(g.Id(x, y, z), 0.0f);
        } else {
          grid.SetUnknown(g.Id(x, y, z));
        }
      }
  w.queries = Queries(scen, stride, /*start_z=*/1, /*goal_z=*/2);
  w.map = std::make_unique<DenseRiskMap>(std::move(grid), BenchmarkRisk());
  return w;
}

// `dstar`: D* Lite's first search (Initialize + Solve) instead of A*.
template <class Graph>
void RunQueries(benchmark::State& state, const Graph& graph,
                const std::vector<SearchQuery>& queries,
                TieBreaking tie_breaking = TieBreaking::kLargerG, bool dstar = false) {
  BestFirstSearch<Graph> search(graph);
  DStarLite<Graph> incremental(graph);
  SearchOptions options;
  options.algorithm = SearchAlgorithm::kAStar;
  options.tie_breaking = tie_breaking;
  DStarLiteOptions dstar_options;
  dstar_options.tie_breaking = tie_breaking;
  std::int64_t expansions = 0, solved = 0, reopened = 0;
  for (auto _ : state) {
    for (const SearchQuery& q : queries) {
      SearchSummary s;
      if (dstar) {
        incremental.Initialize(q, dstar_options);
        s = incremental.Solve();
      } else {
        s = search.Solve(q, options);
      }
      expansions += s.expansions;
      solved += s.solved();
      reopened += s.reopened;
    }
  }
  state.counters["reopened"] =
      benchmark::Counter(static_cast<double>(reopened), benchmark::Counter::kAvgIterations);
  state.counters["expansions_per_s"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions"] =
      benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kAvgIterations);
  state.counters["solved"] =
      benchmark::Counter(static_cast<double>(solved), benchmark::Counter::kAvgIterations);
  state.counters["queries"] = static_cast<double>(queries.size());
}

void BM_AStar2D(benchmark::State& state, const char* map, int stride) {
  const Workload& w = MovingAi(std::string("2d/") + map + ".map", stride, RiskModelOptions{},
                               std::string(map) + "/" + std::to_string(stride));
  if (!w.map) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const GridGraph2D<DenseRiskMap> graph(*w.map, CostModelOptions::Distance(), 0);
  RunQueries(state, graph, w.queries);
}

void BM_AStar3D26(benchmark::State& state, const char* map, int stride) {
  const Workload& w = MovingAi(std::string("3d/") + map + ".3dmap", stride, RiskModelOptions{},
                               std::string(map) + "/" + std::to_string(stride));
  if (!w.map) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const CellGraph3D<DenseRiskMap> graph(*w.map, CostModelOptions::Distance(), Connectivity::k26);
  RunQueries(state, graph, w.queries);
}

void BM_AStarPoseFullCost_Lak303dExtruded(benchmark::State& state) {
  const Workload& w = ExtrudedLak303d(/*layers=*/8, /*observed_layers=*/5, /*stride=*/20);
  if (!w.map) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const PoseGraph<DenseRiskMap> graph(*w.map, testing::FullCostModel());
  RunQueries(state, graph, w.queries);
}

void BM_AStarPoseFullCost_Simple(benchmark::State& state) {
  const Workload& w = MovingAi("3d/Simple.3dmap", 10, BenchmarkRisk(), "Simple/risk/10");
  if (!w.map) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const PoseGraph<DenseRiskMap> graph(*w.map, testing::FullCostModel());
  RunQueries(state, graph, w.queries);
}

// (d): map, scenario stride, rule, D* Lite's first search or A*.
void BM_TieBreaking(benchmark::State& state, const char* map, int stride, TieBreaking rule,
                    bool dstar) {
  const bool three_d = std::string(map) == "Simple";
  const std::string file =
      three_d ? std::string("3d/") + map + ".3dmap" : std::string("2d/") + map + ".map";
  const Workload& w =
      MovingAi(file, stride, RiskModelOptions{}, std::string(map) + "/" + std::to_string(stride));
  if (!w.map) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  if (three_d) {
    const CellGraph3D<DenseRiskMap> graph(*w.map, CostModelOptions::Distance(), Connectivity::k26);
    RunQueries(state, graph, w.queries, rule, dstar);
  } else {
    const GridGraph2D<DenseRiskMap> graph(*w.map, CostModelOptions::Distance(), 0);
    RunQueries(state, graph, w.queries, rule, dstar);
  }
}

#define RISKPLAN_TIE_BENCHMARKS(name, map, stride)                                                 \
  BENCHMARK_CAPTURE(BM_TieBreaking, astar_##name##_larger_g, map, stride, TieBreaking::kLargerG,   \
                    false)                                                                         \
      ->Unit(benchmark::kMillisecond);                                                             \
  BENCHMARK_CAPTURE(BM_TieBreaking, astar_##name##_smaller_g, map, stride, TieBreaking::kSmallerG, \
                    false)                                                                         \
      ->Unit(benchmark::kMillisecond);                                                             \
  BENCHMARK_CAPTURE(BM_TieBreaking, astar_##name##_none, map, stride, TieBreaking::kNone, false)   \
      ->Unit(benchmark::kMillisecond);                                                             \
  BENCHMARK_CAPTURE(BM_TieBreaking, dstar_##name##_larger_g, map, stride, TieBreaking::kLargerG,   \
                    true)                                                                          \
      ->Unit(benchmark::kMillisecond);                                                             \
  BENCHMARK_CAPTURE(BM_TieBreaking, dstar_##name##_smaller_g, map, stride, TieBreaking::kSmallerG, \
                    true)                                                                          \
      ->Unit(benchmark::kMillisecond);                                                             \
  BENCHMARK_CAPTURE(BM_TieBreaking, dstar_##name##_none, map, stride, TieBreaking::kNone, true)    \
      ->Unit(benchmark::kMillisecond)
RISKPLAN_TIE_BENCHMARKS(arena, "arena", 1);
RISKPLAN_TIE_BENCHMARKS(lak303d_every5, "lak303d", 5);
// 3-D: A* only (D* Lite's Initialize snapshots the whole map's risk per query, which would
// dominate a benchmark of 2,000 first searches).
BENCHMARK_CAPTURE(BM_TieBreaking, astar_Simple_every5_larger_g, "Simple", 5, TieBreaking::kLargerG,
                  false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TieBreaking, astar_Simple_every5_smaller_g, "Simple", 5,
                  TieBreaking::kSmallerG, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TieBreaking, astar_Simple_every5_none, "Simple", 5, TieBreaking::kNone, false)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_AStar2D, arena, "arena", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStar2D, lak303d, "lak303d", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStar2D, 16room_000_every5, "16room_000", 5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStar2D, random512_20_0_every4, "random512-20-0", 4)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStar2D, maze512_4_0_every100, "maze512-4-0", 100)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStar3D26, Simple, "Simple", 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStar3D26, DA1_every100, "DA1", 100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AStarPoseFullCost_Lak303dExtruded)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AStarPoseFullCost_Simple)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace riskplan

BENCHMARK_MAIN();
