// Numbers from the thesis, checked against the formulas they come from.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/dense_risk_map.h"

namespace riskplan {
namespace {

// Eq. 3.26: 1 - exp(-R_E) <= R_P <= R_E for any path, with R_E = sum r (eq. 3.12) and
// R_P = 1 - prod (1 - r) (eq. 3.7), here accumulated by CostBreakdown edge by edge.
TEST(ThesisBounds, FailureProbabilityLiesBetweenTheBoundsOfEquation326) {
  std::mt19937_64 rng(326);
  const CostModelOptions cost = CostModelOptions::Distance();
  for (int trial = 0; trial < 2000; ++trial) {
    const int edges = 1 + static_cast<int>(rng() % 60);
    const double scale = std::pow(10.0, -3.0 * std::uniform_real_distribution<>(0, 1)(rng));
    CostBreakdown b;
    double prod = 1.0;
    for (int i = 0; i < edges; ++i) {
      const double r = scale * std::uniform_real_distribution<>(0, 1)(rng);
      prod *= 1.0 - r;
      b.AddEdge(cost, Move{1, 0, 0}, 1.0, r, 0.0);
    }
    EXPECT_NEAR(b.failure_probability, 1.0 - prod, 1e-12);
    EXPECT_LE(1.0 - std::exp(-b.expected_failures), b.failure_probability + 1e-15);
    EXPECT_LE(b.failure_probability, b.expected_failures + 1e-15);
  }
  // The thesis's corollary (ch. 3.3.2): R_E < 0.1 implies |R_E - R_P| < 0.005, since the gap is
  // at most R_E - (1 - exp(-R_E)), which is 0.00484 at R_E = 0.1.
  EXPECT_LT(0.1 - (1.0 - std::exp(-0.1)), 0.005);
}

// Ch. 3.3.1: a path of length 100 with risk 0.5 against one of length 102 with risk 0, built as a
// corridor with one risky cell and a 2-cell detour around it (6-connected, unit costs).
class TwoPathsExample : public ::testing::Test {
 protected:
  TwoPathsExample() : map_(MakeGrid(), RiskModelOptions{}) {}

  static VoxelGrid MakeGrid() {
    VoxelGrid grid(GridGeometry(101, 2, 1, 1.0));
    grid.FillKnown(0.0f);
    for (int x = 0; x <= 100; ++x) {
      if (x < 49 || x > 51) grid.SetKnown(grid.geometry().Id(x, 1, 0), 1.0f);
    }
    grid.SetKnown(grid.geometry().Id(50, 0, 0), 0.5f);  // the risky cell on the short path
    return grid;
  }
  // Returns the length of the path the objective chooses.
  double ChosenLength(const CostModelOptions& cost) const {
    CellGraph3D<DenseRiskMap> graph(map_, cost, Connectivity::k6);
    BestFirstSearch search(graph);
    SearchOptions o;
    o.algorithm = SearchAlgorithm::kDijkstra;
    const SearchSummary s = search.Solve(SearchQuery{{0, 0, 0}, kAnyHeading, {100, 0, 0}}, o);
    EXPECT_EQ(s.status, SearchStatus::kSolved) << s.message;
    return s.breakdown.horizontal_meters;
  }
  DenseRiskMap map_;
};

TEST_F(TwoPathsExample, ExponentialCostTakesTheRiskyPathForLargeBase) {
  // Eq. 3.10/3.11: F' = L - log_C(1 - R_P). The risky path wins when log_C 2 < 2, i.e. C > sqrt 2;
  // the thesis's "C > 2" is a sufficient condition.
  CostModelOptions cost = CostModelOptions::Distance();
  cost.objective = Objective::kExponential;
  cost.max_cell_risk = 1.0;
  for (double c : {2.01, 3.0, 10.0, 1.5}) {
    cost.exponential_base = c;
    EXPECT_EQ(ChosenLength(cost), 100.0) << "C = " << c;
  }
  cost.exponential_base = 1.3;
  EXPECT_EQ(ChosenLength(cost), 102.0);
}

TEST_F(TwoPathsExample, ExpectedValueCostTakesTheSafePathForLambdaAboveFour) {
  // Eq. 3.13: F = L + lambda R_E: 100 + 0.5 lambda against 102, so the safe path wins for
  // lambda > 4.
  CostModelOptions cost = CostModelOptions::Distance();
  cost.max_cell_risk = 1.0;
  for (double lambda : {4.1, 5.0, 100.0}) {
    cost.risk_weight = lambda;
    EXPECT_EQ(ChosenLength(cost), 102.0) << "lambda = " << lambda;
  }
  for (double lambda : {0.0, 3.9}) {
    cost.risk_weight = lambda;
    EXPECT_EQ(ChosenLength(cost), 100.0) << "lambda = " << lambda;
  }
}

}  // namespace
}  // namespace riskplan
