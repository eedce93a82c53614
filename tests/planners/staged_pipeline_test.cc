// The staged pipeline of thesis Algorithm 3.
#include "riskplan/planners/staged_pipeline.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/support/graph_cases.h"
#include "tests/support/reference_dijkstra.h"

namespace riskplan {
namespace {

// A random risky map, a random query between enterable cells, and its optimum on the pose graph
// (the oracle: reference Dijkstra from every start heading), for the cost model `cost`.
struct RandomCase {
  DenseRiskMap map;
  SearchQuery query;
  double oracle = 0.0;
};
RandomCase MakeRandomCase(std::uint64_t seed, const CostModelOptions& cost) {
  RandomCase c{testing::RandomMap(testing::RiskyMapOptions(10, 10, 5), seed), {}, 0.0};
  PoseGraph<DenseRiskMap> pose(c.map, cost);
  std::mt19937_64 rng(seed);
  c.query = {testing::RandomEnterableCell(pose, rng), kAnyHeading,
             testing::RandomEnterableCell(pose, rng)};
  std::vector<VertexId> sources;
  pose.ForEachVertexAt(c.query.start, kAnyHeading, [&](VertexId v) { sources.push_back(v); });
  c.oracle = testing::ReferenceDijkstra(pose, sources, c.map.geometry().Id(c.query.goal));
  return c;
}

TEST(StagedPipeline, UnlimitedBudgetEndsWithTheExactPoseGraphOptimum) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CostModelOptions cost = testing::FullCostModel();
    const RandomCase c = MakeRandomCase(seed, cost);
    const double oracle = c.oracle;
    StagedPipeline pipeline(c.map, cost);
    const SearchSummary s = pipeline.Solve(c.query, PipelineOptions::Thesis());
    if (std::isinf(oracle)) {
      EXPECT_FALSE(s.solved());
      continue;
    }
    ASSERT_EQ(s.status, SearchStatus::kSolved) << s.message;
    ASSERT_EQ(s.stages.size(), 4u);
    EXPECT_EQ(s.stages[0].graph, "cell");
    EXPECT_EQ(s.stages[1].graph, "cell");
    EXPECT_EQ(s.stages[2].graph, "pose");
    EXPECT_EQ(s.stages[3].graph, "pose");
    EXPECT_EQ(s.quality, ResultQuality::kExact);
    EXPECT_NEAR(s.cost, oracle, 1e-9 * std::max(1.0, oracle));
    EXPECT_NEAR(s.breakdown.total, oracle, 1e-9 * std::max(1.0, oracle));
    std::int64_t sum = 0;
    for (const StageSummary& st : s.stages) sum += st.expansions;
    EXPECT_EQ(sum, s.expansions);
  }
}

TEST(StagedPipeline, WithoutTurnCostsEveryStageStaysOnTheCellGraphWithThePoseGraphsOptimum) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    CostModelOptions cost = testing::FullCostModel();
    cost.turn = TurnCosts{};
    // The oracle is the pose graph's: without turn costs it prices what the cell graph prices.
    const RandomCase c = MakeRandomCase(seed, cost);
    const double oracle = c.oracle;
    StagedPipeline pipeline(c.map, cost);
    const SearchSummary s = pipeline.Solve(c.query, PipelineOptions::Thesis());
    PipelineOptions lifted = PipelineOptions::Thesis();
    lifted.lift_without_turn_costs = true;
    const SearchSummary l = pipeline.Solve(c.query, lifted);
    if (std::isinf(oracle)) {
      EXPECT_FALSE(s.solved());
      EXPECT_FALSE(l.solved());
      continue;
    }
    ASSERT_EQ(s.status, SearchStatus::kSolved) << s.message;
    ASSERT_EQ(l.status, SearchStatus::kSolved) << l.message;
    ASSERT_EQ(s.stages.size(), 4u);
    for (const StageSummary& st : s.stages) EXPECT_EQ(st.graph, "cell");
    EXPECT_EQ(l.stages.back().graph, "pose");
    EXPECT_EQ(s.quality, ResultQuality::kExact);
    EXPECT_NEAR(s.cost, oracle, 1e-9 * std::max(1.0, oracle));
    EXPECT_NEAR(l.cost, oracle, 1e-9 * std::max(1.0, oracle));
  }
}

TEST(StagedPipeline, SharedBudgetIsRespectedAndTheFallbackClimbsCrossesAndDescends) {
  // Open space: the 2-D fallback at the top layer always exists.
  VoxelGrid grid(GridGeometry(30, 30, 4, 1.0));
  grid.FillKnown(0.0f);
  const DenseRiskMap map(grid, RiskModelOptions{});
  const CostModelOptions cost = testing::FullCostModel();
  StagedPipeline pipeline(map, cost);
  PipelineOptions o = PipelineOptions::Reference();
  o.max_total_expansions = 5;  // far too few for any stage
  const SearchQuery q{{0, 0, 0}, kAnyHeading, {29, 29, 1}};
  const SearchSummary s = pipeline.Solve(q, o);
  ASSERT_EQ(s.status, SearchStatus::kSolved) << s.message;
  EXPECT_EQ(s.quality, ResultQuality::kHeuristic);
  ASSERT_FALSE(s.stages.empty());
  EXPECT_EQ(s.stages.back().graph, "2d");
  std::int64_t staged = 0;
  for (std::size_t i = 0; i + 1 < s.stages.size(); ++i) staged += s.stages[i].expansions;
  EXPECT_LE(staged, 5);
  // The path climbs to the top layer, crosses it, descends to the goal; every step is one of the
  // ten moves into an enterable cell.
  EXPECT_EQ(s.path.front(), q.start);
  EXPECT_EQ(s.path.back(), q.goal);
  int max_z = 0;
  for (std::size_t i = 1; i < s.path.size(); ++i) {
    const Cell a = s.path[i - 1], b = s.path[i];
    EXPECT_LE(std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z), 2);
    EXPECT_TRUE(a.z == b.z || (a.x == b.x && a.y == b.y));
    max_z = std::max(max_z, b.z);
  }
  EXPECT_EQ(max_z, 3);
  EXPECT_NEAR(s.breakdown.up_meters, 3.0, 1e-12);
  EXPECT_NEAR(s.breakdown.down_meters, 2.0, 1e-12);
  EXPECT_NEAR(s.cost, s.breakdown.total, 1e-12);
}

TEST(StagedPipeline, InvalidScheduleIsRejectedNamingTheField) {
  PipelineOptions o;
  o.alpha_schedule = {2.0, 3.0};
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("alpha_schedule[1]"), std::string::npos) << error;
  o.alpha_schedule = {0.5};
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("alpha_schedule[0]"), std::string::npos) << error;
}

}  // namespace
}  // namespace riskplan
