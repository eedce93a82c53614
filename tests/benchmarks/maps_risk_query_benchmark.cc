// Risk queries on the OctoMap-backed map: the cached value (RiskOcTree::Risk, what the graphs
// call) against recomputing it from the tree (RiskOcTree::ComputeRisk: the cell's and its
// neighbours' occupancies by tree descent), and the dense map's cached value for reference. The
// default world voxelised at 0.25 m, 1 m planning cells (4^3 voxels each), 4096 seeded cells.
//
//   build/bin/maps_risk_query_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <map>
#include <random>

#include "riskplan/maps/voxelise.h"
#include "riskplan/planners/dense_risk_map.h"
#include "tests/benchmarks/maps_bench_support.h"

namespace riskplan::maps {
namespace {

struct Setup {
  std::unique_ptr<RiskOcTree> tree;
  std::unique_ptr<DenseRiskMap> dense;
  std::vector<CellId> cells;
};

const Setup& TheSetup(Neighbourhood nb) {
  static std::map<Neighbourhood, Setup> cache;
  Setup& s = cache[nb];
  if (s.tree != nullptr) return s;
  VoxeliseOptions vo;
  vo.resolution_in_meters = 0.25;
  std::string error;
  const auto voxels = VoxeliseWorld(bench::DefaultWorld(), vo, &error);
  RiskOcTreeOptions o;
  o.planning_grid = WorldGrid(bench::DefaultWorld(), 1.0);
  o.risk.neighbour_risk = 0.05;
  o.risk.neighbourhood = nb;
  o.risk.ground_is_occupied = true;
  o.sensor = vo.sensor;
  s.tree = RiskOcTree::Create(*voxels, o, &error);
  if (s.tree == nullptr) std::abort();
  s.dense = std::make_unique<DenseRiskMap>(s.tree->PlanningGrid(), o.risk);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 4096; ++i) {
    s.cells.push_back(
        static_cast<CellId>(rng() % static_cast<std::uint64_t>(s.tree->geometry().NumCells())));
  }
  return s;
}

template <class Query>
void Run(benchmark::State& state, Query&& query) {
  const Setup& s = TheSetup(static_cast<Neighbourhood>(state.range(0)));
  double sum = 0.0;
  for (auto _ : state) {
    for (CellId c : s.cells) sum += query(s, c);
  }
  benchmark::DoNotOptimize(sum);
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(s.cells.size());
  state.counters["queries_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["seconds_per_query"] =
      benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_RiskCached(benchmark::State& state) {
  Run(state, [](const Setup& s, CellId c) { return s.tree->Risk(c); });
}
void BM_RiskUncached(benchmark::State& state) {
  Run(state, [](const Setup& s, CellId c) { return s.tree->ComputeRisk(c); });
}
void BM_RiskDense(benchmark::State& state) {
  Run(state, [](const Setup& s, CellId c) { return s.dense->Risk(c); });
}

// Argument: the neighbourhood (0: 6, 1: 26).
BENCHMARK(BM_RiskCached)->ArgName("n26")->Arg(0)->Arg(1);
BENCHMARK(BM_RiskUncached)->ArgName("n26")->Arg(0)->Arg(1);
BENCHMARK(BM_RiskDense)->ArgName("n26")->Arg(0)->Arg(1);

}  // namespace
}  // namespace riskplan::maps

BENCHMARK_MAIN();
