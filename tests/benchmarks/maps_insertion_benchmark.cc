// Point-cloud insertion with the risk layer and change reporting on (RiskOcTree::InsertScan +
// Finalize per frame) against bare octomap::OcTree::insertPointCloud on the same 40 depth frames
// (64 x 48 rays, 10 m range, maps_bench_support.h), in the same run. Each iteration builds both
// maps from empty over the whole flight; times are thread CPU seconds (the reported "Time" too).
// Counters: milliseconds per frame for each, their ratio (target: at most 1.1 at 0.2 m), and
// planning cells reported changed per frame.
//
//   build/bin/maps_insertion_benchmark --benchmark_counters_tabular=true
//
// Arguments: OctoMap resolution and planning-cell edge, in millimetres.
#include <benchmark/benchmark.h>

#include "riskplan/core/cpu_clock.h"
#include "riskplan/maps/voxelise.h"
#include "tests/benchmarks/maps_bench_support.h"

namespace riskplan::maps {
namespace {

// Thread CPU time: the machine is shared, and both maps run on this one thread.
double CpuSeconds() { return ThreadCpuSeconds(); }

void BM_InsertFrames(benchmark::State& state) {
  const double res = state.range(0) * 1e-3, cell = state.range(1) * 1e-3;
  const std::vector<Scan>& frames = bench::FlightFrames();
  std::vector<octomap::Pointcloud> clouds;
  for (const Scan& s : frames) clouds.push_back(bench::ToPointcloud(s, res));
  RiskOcTreeOptions o;
  // The world's footprint up to 10 m (the frames see at most ~9 m high): the dense layer is
  // 10 bytes per planning cell.
  World low = bench::DefaultWorld();
  low.bounds.max.z = 10.0;
  o.planning_grid = WorldGrid(low, cell);
  o.risk.neighbour_risk = 0.05;
  o.risk.neighbourhood = Neighbourhood::k26;
  o.risk.ground_is_occupied = true;
  o.risk.height_prior = HeightPrior::ThesisFigure51();
  double bare_seconds = 0.0, risk_seconds = 0.0, changed = 0.0;
  auto run_bare = [&] {
    octomap::OcTree bare(res);
    const double t0 = CpuSeconds();
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const Point3& p = frames[i].origin;
      bare.insertPointCloud(clouds[i], octomap::point3d(p.x, p.y, p.z),
                            frames[i].max_range_in_meters);
    }
    bare_seconds += CpuSeconds() - t0;
    benchmark::DoNotOptimize(bare.size());
  };
  auto run_risk = [&] {
    RiskOcTree tree(res, o);
    const double t0 = CpuSeconds();
    for (const Scan& s : frames) {
      tree.InsertScan(s);
      changed += static_cast<double>(tree.Finalize().size());
    }
    const double t = CpuSeconds() - t0;
    risk_seconds += t;
    benchmark::DoNotOptimize(tree.size());
    return t;
  };
  // Alternate which map goes first: the second one runs on a heap the first has just freed.
  bool bare_first = true;
  for (auto _ : state) {
    double t = 0.0;
    if (bare_first) {
      run_bare();
      t = run_risk();
    } else {
      t = run_risk();
      run_bare();
    }
    bare_first = !bare_first;
    state.SetIterationTime(t);
  }
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(frames.size());
  state.counters["bare_ms_per_frame"] = 1e3 * bare_seconds / n;
  state.counters["risk_ms_per_frame"] = 1e3 * risk_seconds / n;
  state.counters["ratio"] = risk_seconds / bare_seconds;
  state.counters["changed_cells_per_frame"] = changed / n;
  state.counters["voxels_per_cell_edge"] = std::round(cell / res);
}

BENCHMARK(BM_InsertFrames)
    ->ArgNames({"res_mm", "cell_mm"})
    ->Args({200, 200})
    ->Args({200, 1000})
    ->Args({100, 200})
    ->Args({100, 1000})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4);

}  // namespace
}  // namespace riskplan::maps

BENCHMARK_MAIN();
