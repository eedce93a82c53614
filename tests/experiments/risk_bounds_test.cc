// Thesis ch. 3.3.2 (eq. 3.7, 3.12, 3.26; fig. 3.6, 3.7): the R_P / R_E helpers against formula
// and search oracles, and the `risk-bounds` experiment's quick run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <queue>
#include <random>
#include <set>

#include "experiments/risk_paths.h"
#include "tests/experiments/thesis_experiment_support.h"

namespace riskplan::experiments {
namespace {

TEST(RiskPaths, FailureProbabilityMatchesTheProductFormulaAndLiesWithinTheBounds) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + static_cast<int>(unit(rng) * 40);
    const double scale = std::pow(10.0, -3.0 + 3.0 * unit(rng));
    std::vector<double> r(static_cast<std::size_t>(n));
    double survival = 1.0, sum = 0.0;
    for (double& x : r) {
      x = scale * unit(rng);
      survival *= 1.0 - x;
      sum += x;
    }
    const double rp = FailureProbability(r);
    EXPECT_NEAR(rp, 1.0 - survival, 1e-12);  // eq. 3.7 directly
    EXPECT_DOUBLE_EQ(ExpectedFailures(r), sum);
    EXPECT_LE(rp, sum + 1e-15);                                // eq. 3.16
    EXPECT_GE(rp, FailureProbabilityLowerBound(sum) - 1e-15);  // eq. 3.26
  }
}

TEST(RiskPaths, BoundsAreTightAtTheirExtremes) {
  // One edge: R_P = R_E. Many equal tiny edges: R_P -> 1 - exp(-R_E) (eq. 3.25).
  const std::vector<double> one{0.3};
  EXPECT_DOUBLE_EQ(FailureProbability(one), 0.3);
  const std::vector<double> many(100000, 0.3 / 100000);
  EXPECT_NEAR(FailureProbability(many), 1.0 - std::exp(-0.3), 1e-6);
  // The thesis's figure: below R_E = 0.1 the gap stays under 0.005.
  EXPECT_LT(0.1 - FailureProbabilityLowerBound(0.1), 0.005);
  EXPECT_GT(0.1 - FailureProbabilityLowerBound(0.1), 0.0048);
}

// Decodes an edge id of the n x n grid into its two vertices (risk_paths.h layout).
std::pair<int, int> EdgeVertices(int n, int e) {
  const int horizontal = n * (n - 1);
  if (e < horizontal) {
    const int y = e / (n - 1), x = e % (n - 1);
    return {y * n + x, y * n + x + 1};
  }
  e -= horizontal;
  const int x = e / (n - 1), y = e % (n - 1);
  return {y * n + x, (y + 1) * n + x};
}

TEST(RiskPaths, SimplePathCountsMatchTheKnownSequenceAndEveryPathIsSimple) {
  // Self-avoiding corner-to-corner paths in an n x n grid graph: 2, 12, 184, 8512 (OEIS A007764).
  const int expected[] = {0, 0, 2, 12, 184, 8512};
  for (int n = 2; n <= 5; ++n) {
    const auto paths = CornerToCornerSimplePaths(n);
    EXPECT_EQ(static_cast<int>(paths.size()), expected[n]) << n;
    std::set<std::vector<int>> distinct(paths.begin(), paths.end());
    EXPECT_EQ(distinct.size(), paths.size());
    for (const auto& p : paths) {
      int at = 0;
      std::set<int> seen{0};
      for (int e : p) {
        ASSERT_GE(e, 0);
        ASSERT_LT(e, GridEdgeCount(n));
        const auto [a, b] = EdgeVertices(n, e);
        ASSERT_TRUE(a == at || b == at);
        at = a == at ? b : a;
        ASSERT_TRUE(seen.insert(at).second) << "vertex visited twice";
      }
      EXPECT_EQ(at, n * n - 1);
    }
  }
  EXPECT_THROW(CornerToCornerSimplePaths(6), std::invalid_argument);
}

// Dijkstra over the grid with edge weight w(r): the oracle for the exhaustive minima.
double GridDijkstra(int n, const std::vector<double>& risk, double (*w)(double, double),
                    double lambda) {
  std::vector<std::vector<std::pair<int, double>>> adj(static_cast<std::size_t>(n * n));
  for (int e = 0; e < GridEdgeCount(n); ++e) {
    const auto [a, b] = EdgeVertices(n, e);
    const double c = w(risk[static_cast<std::size_t>(e)], lambda);
    adj[static_cast<std::size_t>(a)].push_back({b, c});
    adj[static_cast<std::size_t>(b)].push_back({a, c});
  }
  std::vector<double> d(adj.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d[0] = 0.0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [g, u] = open.top();
    open.pop();
    if (g > d[static_cast<std::size_t>(u)]) continue;
    for (const auto& [v, c] : adj[static_cast<std::size_t>(u)]) {
      if (g + c < d[static_cast<std::size_t>(v)]) {
        d[static_cast<std::size_t>(v)] = g + c;
        open.push({g + c, v});
      }
    }
  }
  return d.back();
}

TEST(RiskPaths, ExhaustiveMinimaMatchDijkstraOnTheTransformedWeights) {
  // min R_P = 1 - exp(-min sum -log(1 - r)) (eq. 3.3, the safest path); min R_E = min sum r;
  // min L + lambda R_E = Dijkstra on 1 + lambda r. Positive weights, so the optima are simple.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 2; n <= 4; ++n) {
    const auto paths = CornerToCornerSimplePaths(n);
    for (int trial = 0; trial < 100; ++trial) {
      const double level = std::pow(10.0, -3.0 + 3.0 * unit(rng));
      std::vector<double> r(static_cast<std::size_t>(GridEdgeCount(n)));
      for (double& x : r) x = level * unit(rng);
      const ObjectiveComparison risk = CompareObjectives(paths, r, GridObjective::kRisk, 1.0);
      const double safest = GridDijkstra(
          n, r, [](double x, double) { return -std::log1p(-x); }, 0);
      EXPECT_NEAR(risk.probability_path_rp, -std::expm1(-safest), 1e-12);
      EXPECT_NEAR(risk.expected_path_re,
                  GridDijkstra(
                      n, r, [](double x, double) { return x; }, 0),
                  1e-12);
      EXPECT_GE(risk.probability_difference, 0.0);
      EXPECT_DOUBLE_EQ(risk.probability_difference, risk.objective_regret);
      const ObjectiveComparison lin =
          CompareObjectives(paths, r, GridObjective::kDistanceAndRisk, 20.0);
      const double best = GridDijkstra(
          n, r, [](double x, double l) { return 1.0 + l * x; }, 20.0);
      const int length =
          static_cast<int>(paths[static_cast<std::size_t>(lin.expected_path)].size());
      EXPECT_NEAR(length + 20.0 * lin.expected_path_re, best, 1e-9);
      EXPECT_GE(lin.objective_regret, 0.0);
    }
  }
}

TEST(RiskBoundsExperiment, QuickRunWritesEveryRowAndRepeatsItsNonTimingColumns) {
  const std::map<std::string, std::string> p{
      {"levels", "0.01,0.1"}, {"grids", "4"}, {"paths", "7"}};
  const auto a = testing::RunInMemory("risk-bounds", 3, 2, p);
  const auto b = testing::RunInMemory("risk-bounds", 3, 2, p);
  ASSERT_TRUE(a.count("paths") && a.count("grids") && a.count("timing"));
  // 2 runs x 7 paths; 2 runs x 2 levels x 4 grids x 2 objectives; one timing row per run.
  EXPECT_EQ(a.at("paths").rows().size(), 14u);
  EXPECT_EQ(a.at("grids").rows().size(), 32u);
  EXPECT_EQ(a.at("timing").rows().size(), 2u);
  for (const auto& [name, table] : a) testing::ExpectSameNonTimingColumns(table, b.at(name));
  for (double w : testing::Numbers(a.at("paths"), "within_bounds")) EXPECT_EQ(w, 1.0);
  for (double n : testing::Numbers(a.at("grids"), "simple_paths")) EXPECT_EQ(n, 12.0);
  const auto c = testing::RunInMemory("risk-bounds", 4, 2, p);
  EXPECT_NE(testing::Numbers(a.at("paths"), "expected_failures"),
            testing::Numbers(c.at("paths"), "expected_failures"));
}

TEST(RiskBoundsExperiment, SummaryOfAWrittenRunHasBothClaims) {
  std::string dir;
  const auto tables = testing::RunQuick("risk-bounds", 3, 1, {{"levels", "0.001,0.01"}}, &dir);
  ASSERT_EQ(tables.count("grids"), 1u);
  std::ifstream in(dir + "/summary.md");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("< 0.005 when R_E < 0.1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("below 1e-6"), std::string::npos) << summary;
  std::filesystem::remove_all(dir);
}

TEST(RiskBoundsExperiment, RejectsABadLevelList) {
  EXPECT_THROW(testing::RunInMemory("risk-bounds", 1, 1, {{"levels", "0.1,abc"}}), ExperimentError);
  EXPECT_THROW(testing::RunInMemory("risk-bounds", 1, 1, {{"levels", "0,0.1"}}), ExperimentError);
}

}  // namespace
}  // namespace riskplan::experiments
