// `riskplan experiment heuristics` and `bidirectional` (thesis fig. 6.7-6.11), and the summary
// statistics they share (experiments/planning_setup.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "experiments/planning_setup.h"
#include "tests/experiments/thesis_experiment_support.h"

namespace riskplan::experiments {
namespace {

TEST(PlanningSetup, SpearmanMatchesHandComputedRanks) {
  EXPECT_DOUBLE_EQ(SpearmanCorrelation({1, 2, 3, 4}, {10, 20, 25, 100}), 1.0);
  EXPECT_DOUBLE_EQ(SpearmanCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  // y ranks with a tie: {1, 2.5, 2.5, 4} against x ranks {1, 2, 3, 4}: Pearson of the ranks is
  // 4.5 / sqrt(5 * 4.5) = 0.9486833.
  EXPECT_NEAR(SpearmanCorrelation({1, 2, 3, 4}, {1, 5, 5, 9}), 4.5 / std::sqrt(5.0 * 4.5), 1e-12);
  EXPECT_TRUE(std::isnan(SpearmanCorrelation({1, 2, 3}, {2, 2, 2})));
}

TEST(PlanningSetup, ChordKneeFindsTheFarthestPointFromTheNormalisedChord) {
  // An L-shaped curve: the corner is the knee.
  const Knee k = ChordKnee({100, 10, 5, 1}, {1.0, 1.01, 1.2, 3.0});
  EXPECT_EQ(k.index, 1);
  // Normalised: (0,1)->(1,0) chord; the corner point (0.1, 0.0)... distance from x + y = 1.
  const double nx = (10.0 - 1.0) / 99.0, ny = 0.01 / 2.0;
  EXPECT_NEAR(k.distance, std::abs(nx + ny - 1.0) / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(ChordKnee({1, 2}, {2, 1}).index, -1);
}

TEST(PlanningSetup, DoubleListsRejectJunkNamingTheParameter) {
  EXPECT_EQ(ParseDoubleList("alphas", "1, 2,4"), (std::vector<double>{1, 2, 4}));
  try {
    ParseDoubleList("alphas", "1,x");
    FAIL();
  } catch (const ExperimentError& e) {
    EXPECT_NE(std::string(e.what()).find("--alphas: 'x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseDoubleList("alphas", "1,inf"), ExperimentError);
  EXPECT_THROW(ParseDoubleList("alphas", ""), ExperimentError);
}

TEST(HeuristicsExperiment, RatiosRespectTheWeightedAStarBoundAndRepeatForTheSameSeed) {
  const std::map<std::string, std::string> p{{"alphas", "1,2,8"}};
  const auto a = testing::RunInMemory("heuristics", 2, 2, p);
  const auto b = testing::RunInMemory("heuristics", 2, 2, p);
  const Table& t = a.at("searches");
  ASSERT_EQ(t.rows().size(), 8u);  // 2 runs x (3 alphas + risk)
  for (const auto& [name, table] : a) testing::ExpectSameNonTimingColumns(table, b.at(name));
  const auto alpha = testing::Numbers(t, "alpha");
  const auto risk = testing::Numbers(t, "risk_heuristic");
  const auto cost = testing::Numbers(t, "cost_ratio");
  const auto expansions = testing::Numbers(t, "expansion_ratio");
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    ASSERT_TRUE(std::isfinite(cost[i])) << "row " << i << " unsolved";
    // Exact A* is optimal, so nothing is cheaper; weighted A* stays within alpha (eq. 5.9).
    EXPECT_GE(cost[i], 1.0 - 1e-9) << "row " << i;
    if (risk[i] == 0.0) {
      EXPECT_LE(cost[i], alpha[i] + 1e-9) << "row " << i;
    }
    if (alpha[i] == 1.0 && risk[i] == 0.0) {
      EXPECT_EQ(expansions[i], 1.0);
    }
  }
  // Only run 0 is pictured, with obstacles, expansions and paths.
  std::set<std::string> kinds;
  for (const auto& row : a.at("picture").rows()) {
    EXPECT_EQ(row[0], "0");
    kinds.insert(row[2]);
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"expanded", "obstacle", "path"}));
}

TEST(HeuristicsExperiment, BadAlphasAreRejected) {
  EXPECT_THROW(testing::RunInMemory("heuristics", 1, 1, {{"alphas", "2,4"}}), ExperimentError);
  EXPECT_THROW(testing::RunInMemory("heuristics", 1, 1, {{"alphas", "1,0.5"}}), ExperimentError);
  EXPECT_THROW(testing::RunInMemory("heuristics", 1, 1, {{"world", "moon"}}), ExperimentError);
}

TEST(BidirectionalExperiment, ExactSearchesAgreeOnTheCostAndRunsRepeat) {
  const std::map<std::string, std::string> p{{"alphas", "1,2"}};
  const auto a = testing::RunInMemory("bidirectional", 9, 2, p);
  const auto b = testing::RunInMemory("bidirectional", 9, 2, p);
  const Table& t = a.at("searches");
  ASSERT_EQ(t.rows().size(), 8u);  // 2 runs x 2 alphas x 2 searches
  for (const auto& [name, table] : a) testing::ExpectSameNonTimingColumns(table, b.at(name));
  const auto alpha = testing::Numbers(t, "alpha");
  const auto cost = testing::Numbers(t, "cost");
  // Rows come in (one-way, bidirectional) pairs; with alpha 1 both are exact.
  for (std::size_t i = 0; i + 1 < alpha.size(); i += 2) {
    ASSERT_TRUE(std::isfinite(cost[i]) && std::isfinite(cost[i + 1]));
    if (alpha[i] == 1.0) {
      EXPECT_NEAR(cost[i], cost[i + 1], 1e-9 * cost[i]);
    }
  }
  EXPECT_FALSE(a.at("picture").rows().empty());
}

}  // namespace
}  // namespace riskplan::experiments
