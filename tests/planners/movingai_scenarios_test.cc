// The MovingAI benchmarks as an independent oracle of the search core: A* with unit distance
// costs (CostModelOptions::Distance(), no risk) must reproduce the published optimal cost of every
// sampled scenario, to the precision the file printed plus, for 2-D files, the generator's float
// sqrt(2) (MovingAiScenario::optimal_tolerance, core/io/movingai.h), plus 1e-9 relative for
// our own floating-point sums.
//   2-D: GridGraph2D, 8-connected, no corner cutting (tests/data/movingai/SOURCE.md).
//   3-D: CellGraph3D, 26-connected, a move needs its whole bounding box free.
//
// Sampling keeps the suite fast (the files hold 29 000 scenarios; maze512-4-0 alone needs about
// 10^9 expansions). Every k-th scenario of a file is checked, 0, k, 2k, ..., plus the last one
// (the files are sorted by length, so a stride samples every length and the last is among the
// hardest). Release strides, chosen for a few million expansions per file:
//   arena 1, lak303d 1, 16room_000 10, random512-20-0 10, maze512-4-0 200, Simple 2, DA1 500.
// Slow builds (sanitizers, or no NDEBUG) multiply every stride by 10. The environment variable
// RISKPLAN_MOVINGAI_STRIDE=<k> sets the stride of every file (1: all 29 000 scenarios, minutes).
// The full run is also what `riskplan scenarios ... --check` does for one file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "riskplan/core/io/movingai.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/dstar_lite.h"
#include "riskplan/planners/grid_graph_2d.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RISKPLAN_SLOW_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define RISKPLAN_SLOW_BUILD 1
#endif
#endif
#if !defined(RISKPLAN_SLOW_BUILD) && !defined(NDEBUG)
#define RISKPLAN_SLOW_BUILD 1
#endif

namespace riskplan {
namespace {

const std::string kData = std::string(RISKPLAN_TEST_DATA_DIR) + "/movingai/";

#ifdef RISKPLAN_SLOW_BUILD
constexpr int kSlowFactor = 10;
#else
constexpr int kSlowFactor = 1;
#endif

int Stride(int release_stride) {
  if (const char* env = std::getenv("RISKPLAN_MOVINGAI_STRIDE")) {
    const int k = std::atoi(env);
    if (k >= 1) return k;
  }
  return release_stride * kSlowFactor;
}

std::vector<std::size_t> Sample(std::size_t n, int stride) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < n; i += static_cast<std::size_t>(stride)) out.push_back(i);
  if (n > 0 && out.back() != n - 1) out.push_back(n - 1);
  return out;
}

struct Loaded {
  MovingAiScenarioFile scen;
  std::unique_ptr<DenseRiskMap> map;
};

// Loads map + scenarios, failing the test with the loader's message.
void Load(const std::string& map_file, bool three_d, Loaded* out) {
  VoxelGrid grid;
  std::string error;
  const std::string map_path = kData + map_file;
  const std::string scen_path = map_path + (three_d ? ".3dscen" : ".scen");
  ASSERT_TRUE(three_d ? LoadMovingAi3DMap(map_path, &grid, &error)
                      : LoadMovingAiMap(map_path, &grid, &error))
      << error;
  ASSERT_TRUE(LoadMovingAiScenarios(scen_path, &out->scen, &error)) << error;
  ASSERT_EQ(out->scen.dimensions, three_d ? 3 : 2);
  ASSERT_TRUE(CheckScenariosFitMap(out->scen, scen_path, grid.geometry(), &error)) << error;
  ASSERT_FALSE(out->scen.scenarios.empty());
  out->map = std::make_unique<DenseRiskMap>(std::move(grid), RiskModelOptions{});
}

// Runs the sampled scenarios with one reused search; returns how many were checked. The octile
// and 26-connected heuristics are consistent, so no search may re-open a vertex (rounding noise
// between equal sums of sqrt 2 and sqrt 3 once made most expansions of an open map re-openings).
template <class Graph>
int ExpectPublishedOptima(const Graph& graph, const MovingAiScenarioFile& scen, int stride,
                          TieBreaking tie_breaking = TieBreaking::kLargerG) {
  BestFirstSearch<Graph> search(graph);  // one search, state reset lazily between queries
  SearchOptions options;
  options.algorithm = SearchAlgorithm::kAStar;
  options.tie_breaking = tie_breaking;
  int checked = 0, failures = 0;
  for (std::size_t i : Sample(scen.scenarios.size(), stride)) {
    const MovingAiScenario& s = scen.scenarios[i];
    const SearchSummary r = search.Solve(SearchQuery{s.start, kAnyHeading, s.goal}, options);
    ++checked;
    const double tolerance = s.optimal_tolerance + 1e-9 * s.optimal;
    const bool ok = r.solved() && std::abs(r.cost - s.optimal) <= tolerance;
    EXPECT_TRUE(ok) << "scenario " << i << " (line " << s.line << "): " << ToString(s.start)
                    << " -> " << ToString(s.goal) << ": " << r.BriefReport() << ", cost " << r.cost
                    << " vs published " << s.optimal << " +- " << tolerance;
    EXPECT_EQ(r.reopened, 0) << "scenario " << i << " (line " << s.line << ")";
    if (!ok && ++failures >= 10) {
      ADD_FAILURE() << "stopping after 10 mismatches";
      break;
    }
  }
  return checked;
}

struct MapCase {
  const char* name;
  int release_stride;
};
void PrintTo(const MapCase& c, std::ostream* os) {
  *os << c.name << " (stride " << c.release_stride << ")";
}

class MovingAi2D : public ::testing::TestWithParam<MapCase> {};

TEST_P(MovingAi2D, AStarMatchesThePublishedOptimalCostOfTheSampledScenarios) {
  Loaded data;
  ASSERT_NO_FATAL_FAILURE(
      Load("2d/" + std::string(GetParam().name) + ".map", /*three_d=*/false, &data));
  const GridGraph2D<DenseRiskMap> graph(*data.map, CostModelOptions::Distance(), 0);
  const int stride = Stride(GetParam().release_stride);
  const int checked = ExpectPublishedOptima(graph, data.scen, stride);
  RecordProperty("scenarios_checked", checked);
  EXPECT_GE(checked, static_cast<int>(data.scen.scenarios.size()) / stride);
}

INSTANTIATE_TEST_SUITE_P(Maps, MovingAi2D,
                         ::testing::Values(MapCase{"arena", 1}, MapCase{"lak303d", 1},
                                           MapCase{"16room_000", 10}, MapCase{"random512-20-0", 10},
                                           MapCase{"maze512-4-0", 200}),
                         [](const ::testing::TestParamInfo<MapCase>& info) {
                           std::string name = info.param.name;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(MovingAi2D, EveryTieBreakingMatchesThePublishedOptimaOnArenaAndLak303d) {
  for (const char* name : {"arena", "lak303d"}) {
    Loaded data;
    ASSERT_NO_FATAL_FAILURE(Load("2d/" + std::string(name) + ".map", /*three_d=*/false, &data));
    const GridGraph2D<DenseRiskMap> graph(*data.map, CostModelOptions::Distance(), 0);
    for (TieBreaking t : {TieBreaking::kLargerG, TieBreaking::kSmallerG, TieBreaking::kNone}) {
      SCOPED_TRACE(std::string(name) + ", tie-breaking " + std::string(EnumToString(t)));
      ExpectPublishedOptima(graph, data.scen, Stride(5), t);
    }
  }
}

// D* Lite's first (backward) search: the published optimum, no re-opening, under every rule of
// tie-breaking (the larger-g rule lets it stop once the start is consistent).
TEST(MovingAi2D, DStarLiteFirstSearchMatchesThePublishedOptimaWithoutReopening) {
  for (const char* name : {"arena", "lak303d"}) {
    Loaded data;
    ASSERT_NO_FATAL_FAILURE(Load("2d/" + std::string(name) + ".map", /*three_d=*/false, &data));
    const GridGraph2D<DenseRiskMap> graph(*data.map, CostModelOptions::Distance(), 0);
    DStarLite<GridGraph2D<DenseRiskMap>> dstar(graph);
    for (TieBreaking t : {TieBreaking::kLargerG, TieBreaking::kSmallerG, TieBreaking::kNone}) {
      int failures = 0;
      for (std::size_t i : Sample(data.scen.scenarios.size(), Stride(5))) {
        const MovingAiScenario& s = data.scen.scenarios[i];
        DStarLiteOptions o;
        o.tie_breaking = t;
        dstar.Initialize(SearchQuery{s.start, kAnyHeading, s.goal}, o);
        const SearchSummary r = dstar.Solve();
        const double tolerance = s.optimal_tolerance + 1e-9 * s.optimal;
        const bool ok = r.solved() && std::abs(r.cost - s.optimal) <= tolerance && r.reopened == 0;
        EXPECT_TRUE(ok) << name << " scenario " << i << ", tie-breaking " << EnumToString(t) << ": "
                        << r.FullReport() << " vs published " << s.optimal;
        if (!ok && ++failures >= 10) break;
      }
    }
  }
}

TEST(MovingAi3D, SimpleAStar26ConnectedMatchesThePublishedOptimalCostsOfTheSample) {
  Loaded data;
  ASSERT_NO_FATAL_FAILURE(Load("3d/Simple.3dmap", /*three_d=*/true, &data));
  const CellGraph3D<DenseRiskMap> graph(*data.map, CostModelOptions::Distance(), Connectivity::k26);
  const int checked = ExpectPublishedOptima(graph, data.scen, Stride(2));
  RecordProperty("scenarios_checked", checked);
}

TEST(MovingAi3D, DA1SampleAStar26ConnectedMatchesThePublishedOptimalCosts) {
  Loaded data;
  ASSERT_NO_FATAL_FAILURE(Load("3d/DA1.3dmap", /*three_d=*/true, &data));
  const CellGraph3D<DenseRiskMap> graph(*data.map, CostModelOptions::Distance(), Connectivity::k26);
  const int checked = ExpectPublishedOptima(graph, data.scen, Stride(500));
  RecordProperty("scenarios_checked", checked);
}

}  // namespace
}  // namespace riskplan
