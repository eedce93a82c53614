// A* on the OctoMap-backed planning map (RiskOcTree) against the dense grid (DenseRiskMap) with
// the same risks, on the default world voxelised at 0.5 m with 1 m planning cells, for the same
// seeded queries in the same run (alternating which map goes first). Counters: expansions per
// second on each (thread CPU time) and their ratio (target: >= 0.5).
//
//   build/bin/maps_astar_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <random>

#include "riskplan/core/cpu_clock.h"
#include "riskplan/maps/voxelise.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/pose_graph.h"
#include "tests/benchmarks/maps_bench_support.h"

namespace riskplan::maps {
namespace {

double CpuSeconds() { return ThreadCpuSeconds(); }

struct Maps {
  std::unique_ptr<RiskOcTree> tree;
  std::unique_ptr<DenseRiskMap> dense;
  CostModelOptions cost;
};

const Maps& TheMaps() {
  static const Maps m = [] {
    Maps out;
    VoxeliseOptions vo;
    vo.resolution_in_meters = 0.5;
    std::string error;
    const auto voxels = VoxeliseWorld(bench::DefaultWorld(), vo, &error);
    RiskOcTreeOptions o;
    o.planning_grid = WorldGrid(bench::DefaultWorld(), 1.0);
    o.risk.neighbour_risk = 0.05;
    o.risk.ground_is_occupied = true;
    o.risk.height_prior = HeightPrior::ThesisFigure51();
    o.sensor = vo.sensor;
    out.tree = RiskOcTree::Create(*voxels, o, &error);
    if (out.tree == nullptr) std::abort();
    out.dense = std::make_unique<DenseRiskMap>(out.tree->PlanningGrid(), o.risk);
    out.cost.risk_weight = 50.0;
    out.cost.up_cost_per_meter = 3.0;
    out.cost.max_cell_risk = 0.5;
    out.cost.turn = TurnCosts::Quadratic(0.5);
    return out;
  }();
  return m;
}

// Seeded start/goal pairs, enterable, at 1-8 m, at least 30 m apart.
std::vector<SearchQuery> Queries(const CellGraph3D<DenseRiskMap>& g) {
  std::mt19937_64 rng(2024);
  const GridGeometry& geo = g.map().geometry();
  auto cell = [&] {
    for (;;) {
      const Cell c{static_cast<int>(rng() % geo.nx()), static_cast<int>(rng() % geo.ny()),
                   1 + static_cast<int>(rng() % 8)};
      if (g.IsEnterable(geo.Id(c))) return c;
    }
  };
  std::vector<SearchQuery> out;
  while (out.size() < 12) {
    SearchQuery q;
    q.start = cell();
    q.goal = cell();
    if (std::hypot(q.start.x - q.goal.x, q.start.y - q.goal.y) >= 30.0) out.push_back(q);
  }
  return out;
}

template <class TreeGraph, class DenseGraph>
void RunAStar(benchmark::State& state, const TreeGraph& on_tree, const DenseGraph& on_dense) {
  const Maps& m = TheMaps();
  const std::vector<SearchQuery> queries =
      Queries(CellGraph3D<DenseRiskMap>(*m.dense, m.cost, Connectivity::k10));
  BestFirstSearch tree_search(on_tree);
  BestFirstSearch dense_search(on_dense);
  double tree_seconds = 0.0, dense_seconds = 0.0, tree_expansions = 0.0, dense_expansions = 0.0;
  auto run = [&](auto& search, double* seconds, double* expansions) {
    const double t0 = CpuSeconds();
    for (const SearchQuery& q : queries)
      *expansions += static_cast<double>(search.Solve(q, SearchOptions{}).expansions);
    const double t = CpuSeconds() - t0;
    *seconds += t;
    return t;
  };
  bool tree_first = true;
  for (auto _ : state) {
    double t = 0.0;
    if (tree_first) {
      t = run(tree_search, &tree_seconds, &tree_expansions);
      run(dense_search, &dense_seconds, &dense_expansions);
    } else {
      run(dense_search, &dense_seconds, &dense_expansions);
      t = run(tree_search, &tree_seconds, &tree_expansions);
    }
    tree_first = !tree_first;
    state.SetIterationTime(t);
  }
  state.counters["octree_expansions_per_s"] = tree_expansions / tree_seconds;
  state.counters["dense_expansions_per_s"] = dense_expansions / dense_seconds;
  state.counters["ratio"] = (tree_expansions / tree_seconds) / (dense_expansions / dense_seconds);
  state.counters["expansions_per_query"] =
      tree_expansions / static_cast<double>(state.iterations() * queries.size());
}

// The thesis's 10-connected cell graph ("search3D").
void BM_AStarCellGraph10(benchmark::State& state) {
  const Maps& m = TheMaps();
  RunAStar(state, CellGraph3D<RiskOcTree>(*m.tree, m.cost, Connectivity::k10),
           CellGraph3D<DenseRiskMap>(*m.dense, m.cost, Connectivity::k10));
}
// The pose-lifted graph with turn costs ("search4D").
void BM_AStarPoseGraph(benchmark::State& state) {
  const Maps& m = TheMaps();
  RunAStar(state, PoseGraph<RiskOcTree>(*m.tree, m.cost),
           PoseGraph<DenseRiskMap>(*m.dense, m.cost));
}
BENCHMARK(BM_AStarCellGraph10)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_AStarPoseGraph)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace riskplan::maps

BENCHMARK_MAIN();
