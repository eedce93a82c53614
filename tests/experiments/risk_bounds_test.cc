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

#include "riskplan/experiments/risk_paths.h"
#include "riskplan/framework/internal/experiment_output.h"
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
      {"grid-sizes", "2,3"}, {"grids", "4,3"}, {"paths", "7"}};
  const auto a = testing::RunInMemory("risk-bounds", 3, 2, p);
  const auto b = testing::RunInMemory("risk-bounds", 3, 2, p);
  ASSERT_TRUE(a.count("paths") && a.count("grids") && a.count("timing"));
  // 2 runs x 7 paths; 2 runs x (4 + 3) grids x 2 objectives; one timing row per run.
  EXPECT_EQ(a.at("paths").rows().size(), 14u);
  EXPECT_EQ(a.at("grids").rows().size(), 28u);
  EXPECT_EQ(a.at("timing").rows().size(), 2u);
  for (const auto& [name, table] : a) testing::ExpectSameNonTimingColumns(table, b.at(name));
  for (double w : testing::Numbers(a.at("paths"), "within_bounds")) EXPECT_EQ(w, 1.0);
  const std::vector<double> sizes = testing::Numbers(a.at("grids"), "grid_size");
  const std::vector<double> counts = testing::Numbers(a.at("grids"), "simple_paths");
  const std::vector<double> levels = testing::Numbers(a.at("grids"), "level");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    EXPECT_EQ(counts[i], sizes[i] == 2 ? 2.0 : 12.0);  // simple corner paths of 2x2 and 3x3
    EXPECT_GE(levels[i], 0.01);                        // the default level range [0.01, 0.5]
    EXPECT_LE(levels[i], 0.5);
  }
  const auto c = testing::RunInMemory("risk-bounds", 4, 2, p);
  EXPECT_NE(testing::Numbers(a.at("paths"), "expected_failures"),
            testing::Numbers(c.at("paths"), "expected_failures"));
}

// Tables made by hand, so the binned means and the verdicts are known.
CsvTable Constructed(const std::string& name, std::vector<std::string> header,
                     std::vector<std::vector<std::string>> rows) {
  CsvTable t;
  t.path = name + ".csv";
  t.header = std::move(header);
  t.rows = std::move(rows);
  return t;
}

TEST(RiskBoundsExperiment, SummaryBinsConstructedGridsByTheirExpectedFailures) {
  SummaryInput input;
  input.parameters = {
      {"bins-per-decade", "10"}, {"bootstrap-seed", "3"}, {"bootstrap-resamples", "200"}};
  input.tables.emplace("paths",
                       Constructed("paths", {"run", "expected_failures", "gap", "within_bounds"},
                                   {{"0", "0.05", "0.001", "1"}, {"0", "0.5", "0.1", "1"}}));
  // 3x3: R_E 0.01 with difference 0 (twice); R_E 0.095, 0.1, 0.105 (the bin centred on 0.1)
  // with 2e-6 each. 2x2: the 0.1 bin with difference 0. Distance rows are ignored.
  std::vector<std::vector<std::string>> rows;
  auto add = [&](const std::string& objective, int size, double re, double d) {
    rows.push_back({"0", objective, std::to_string(size), Table::Cell(re), Table::Cell(d),
                    d == 0.0 ? "1" : "0"});
  };
  add("risk", 3, 0.01, 0.0);
  add("risk", 3, 0.0101, 0.0);
  for (double re : {0.095, 0.1, 0.105}) add("risk", 3, re, 2e-6);
  for (double re : {0.095, 0.1}) add("risk", 2, re, 0.0);
  add("distance+risk", 2, 0.1, 0.5);
  input.tables.emplace("grids", Constructed("grids",
                                            {"run", "objective", "grid_size", "expected_path_re",
                                             "probability_difference", "same_path"},
                                            std::move(rows)));
  SetPlotsEnabled(false);
  const SummaryOutput out = FindExperiment("risk-bounds")->summarise(input);
  SetPlotsEnabled(true);
  ASSERT_EQ(out.claims.size(), 3u);
  EXPECT_EQ(out.claims[0].verdict, "holds");  // 0.00484 < 0.005, both paths inside the bounds
  // Mean 2e-6 over 3 grids, every one equal: the interval is [2e-6, 2e-6], above 1e-6.
  EXPECT_EQ(out.claims[1].verdict, "does not hold") << out.claims[1].measured;
  EXPECT_NE(out.claims[1].measured.find("2e-06 [2e-06, 2e-06]"), std::string::npos)
      << out.claims[1].measured;
  EXPECT_EQ(out.claims[1].sample.rfind("3 grids", 0), 0u) << out.claims[1].sample;
  // 3x3 (2e-6) minus 2x2 (0): every resample gives 2e-6 > 0.
  EXPECT_EQ(out.claims[2].verdict, "holds") << out.claims[2].measured;
  // The 3x3 curve: 0 at the bin of 0.01, 2e-6 at 0.1: 1e-6 is half way, at 10^-1.5 = 0.0316.
  EXPECT_NE(out.markdown.find("| 0.0316 |"), std::string::npos) << out.markdown;
}

TEST(RiskBoundsExperiment, SummaryOfAWrittenRunHasEveryClaim) {
  std::string dir;
  const auto tables = testing::RunQuick("risk-bounds", 3, 1,
                                        {{"grid-sizes", "2,3,4"}, {"grids", "50,50,20"}}, &dir);
  ASSERT_EQ(tables.count("grids"), 1u);
  std::ifstream in(dir + "/summary.md");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("< 0.005 when R_E < 0.1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("below 1e-6 at R_E = 0.1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("3x3 grids show the greatest average difference"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("seed 1"), std::string::npos) << summary;  // the bootstrap's
  std::filesystem::remove_all(dir);
}

TEST(RiskBoundsExperiment, RejectsBadGridListsAndLevels) {
  EXPECT_THROW(testing::RunInMemory("risk-bounds", 1, 1, {{"grid-sizes", "3,abc"}}),
               ExperimentError);
  EXPECT_THROW(testing::RunInMemory("risk-bounds", 1, 1, {{"grid-sizes", "6"}, {"grids", "1"}}),
               ExperimentError);
  EXPECT_THROW(testing::RunInMemory("risk-bounds", 1, 1, {{"grid-sizes", "2,3"}, {"grids", "1"}}),
               ExperimentError);
  EXPECT_THROW(testing::RunInMemory("risk-bounds", 1, 1, {{"level-min", "0"}}), ExperimentError);
}

}  // namespace
}  // namespace riskplan::experiments
