// `riskplan experiment altitude` (thesis fig. 6.3) against the closed-form optimum: over empty
// unknown space with a height prior that decreases with altitude, the cheapest 10-connected path
// climbs straight up to one layer K, cruises there and descends at the goal, so its cost is
//   D (c_h + lambda p_K) + sum_{j=2..K} (c_u + lambda p_j) + sum_{j=1..K-1} (c_d + lambda p_j)
// (D horizontal cells, start and goal in layer 1, every move priced by the cell it enters).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "riskplan/experiments/planning_setup.h"
#include "riskplan/framework/internal/experiment_output.h"
#include "riskplan/planners/risk_model.h"
#include "tests/experiments/thesis_experiment_support.h"

namespace riskplan::experiments {
namespace {

struct Optimum {
  int layer = 1;
  double cost = 0.0;
  double runner_up = std::numeric_limits<double>::infinity();
};

// Layers 1..top-1 (the grid is `top` layers of 1 m), the prior at the cell centres, stored as
// float as the risk map does.
Optimum ClosedForm(const HeightPrior& prior, int d, int top, double lambda, double up,
                   double down) {
  auto p = [&](int k) { return static_cast<double>(static_cast<float>(prior.At(k + 0.5))); };
  Optimum best;
  best.cost = std::numeric_limits<double>::infinity();
  for (int k = 1; k < top; ++k) {
    double c = d * (1.0 + lambda * p(k));
    for (int j = 2; j <= k; ++j) c += up + lambda * p(j);
    for (int j = 1; j <= k - 1; ++j) c += down + lambda * p(j);
    if (c < best.cost) {
      best.runner_up = best.cost;
      best.cost = c;
      best.layer = k;
    } else {
      best.runner_up = std::min(best.runner_up, c);
    }
  }
  return best;
}

TEST(AltitudeExperiment, CruiseAltitudeAndCostEqualTheClosedFormOptimumUnderTheReferencePrior) {
  const auto tables = testing::RunInMemory(
      "altitude", 1, 9, {{"max-distance", "100"}, {"prior", "reference"}, {"max-altitude", "15"}});
  ASSERT_EQ(tables.count("altitude"), 1u);
  const Table& t = tables.at("altitude");
  ASSERT_EQ(t.rows().size(), 9u);
  const auto d = testing::Numbers(t, "distance_m");
  const auto cruise = testing::Numbers(t, "cruise_altitude_m");
  const auto cost = testing::Numbers(t, "cost");
  std::set<int> layers;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Optimum o =
        ClosedForm(HeightPrior::Reference(), static_cast<int>(d[i]), 15, 500.0, 5.0, 1.0);
    EXPECT_NEAR(cost[i], o.cost, 1e-6 * o.cost) << "distance " << d[i];
    if (o.runner_up - o.cost > 1e-6 * o.cost) {
      EXPECT_EQ(cruise[i], o.layer + 0.5) << "distance " << d[i];
    }
    layers.insert(o.layer);
  }
  // The sweep is not degenerate: the oracle itself changes layer over these distances.
  EXPECT_GE(layers.size(), 2u);
}

TEST(AltitudeExperiment, TheDecayingDefaultPriorClimbsThroughManyLayersAsTheOracleDoes) {
  // The default prior (`decay`, 30 m grid), 2..80 m in 14 distances.
  const auto tables = testing::RunInMemory("altitude", 1, 14);
  const Table& t = tables.at("altitude");
  const auto d = testing::Numbers(t, "distance_m");
  const auto cruise = testing::Numbers(t, "cruise_altitude_m");
  const auto cost = testing::Numbers(t, "cost");
  std::set<double> seen;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Optimum o =
        ClosedForm(DecayingHeightPrior(), static_cast<int>(d[i]), 30, 500.0, 5.0, 1.0);
    EXPECT_NEAR(cost[i], o.cost, 1e-6 * o.cost) << "distance " << d[i];
    if (o.runner_up - o.cost > 1e-6 * o.cost) {
      EXPECT_EQ(cruise[i], o.layer + 0.5) << "distance " << d[i];
    }
    if (i > 0) {
      EXPECT_GE(cruise[i], cruise[i - 1]) << "distance " << d[i];
    }
    seen.insert(cruise[i]);
  }
  // The optimum's layer grows like 2.9 m * ln(distance): many distinct altitudes, no single jump.
  EXPECT_GE(seen.size(), 5u);
  // The prior keeps decreasing above the reference table's 10 m floor.
  const HeightPrior p = DecayingHeightPrior();
  // Within half a 0.1 m band of the formula: 0.05 m / 2.9 m = 1.7 %.
  EXPECT_NEAR(p.At(9.5), 0.2 * std::exp(-8.5 / 2.9), 0.018 * p.At(9.5));
  EXPECT_LT(p.At(20.5), p.At(10.5));
  EXPECT_LT(p.At(10.5), p.At(9.5));
}

TEST(AltitudeExperiment, OneJumpIsNotSeveralAltitudes) {
  // A constructed sweep with a single jump (1.5 m up to 9 m, 10.5 m from there): rho is high,
  // but two distinct altitudes are not "several", so the rise does not hold.
  CsvTable t;
  t.path = "altitude.csv";
  t.header = {"run", "distance_m", "status", "cruise_altitude_m", "mean_altitude_m"};
  for (int i = 0; i < 12; ++i) {
    const double z = i < 4 ? 1.5 : 10.5;
    t.rows.push_back(
        {std::to_string(i), std::to_string(2 + 2 * i), "solved", Table::Cell(z), Table::Cell(z)});
  }
  SummaryInput input;
  input.tables.emplace("altitude", t);
  CsvTable profile;
  profile.path = "profile.csv";
  input.tables.emplace("profile", profile);
  SetPlotsEnabled(false);
  const SummaryOutput out = FindExperiment("altitude")->summarise(input);
  SetPlotsEnabled(true);
  ASSERT_EQ(out.claims.size(), 2u);
  EXPECT_EQ(out.claims[0].verdict, "does not hold") << out.claims[0].measured;
  // Ranks: distances 1..12; altitudes tie 4 times at rank 2.5 and 8 times at rank 8.5:
  // rho = 0.819 (Pearson on those ranks, by hand), Fisher interval [0.38, 0.96]: holds alone.
  EXPECT_NE(out.claims[1].measured.find("0.819"), std::string::npos) << out.claims[1].measured;
  EXPECT_EQ(out.claims[1].verdict, "holds") << out.claims[1].measured;
}

TEST(AltitudeExperiment, SameSeedRepeatsEveryNonTimingColumn) {
  const auto a = testing::RunInMemory("altitude", 5, 3);
  const auto b = testing::RunInMemory("altitude", 5, 3);
  ASSERT_EQ(a.at("altitude").rows().size(), 3u);
  for (const auto& [name, table] : a) testing::ExpectSameNonTimingColumns(table, b.at(name));
}

TEST(AltitudeExperiment, AnIllegalStartLayerIsReportedAsBadInput) {
  // The 0-1 m layer has prior 1.0: above any ceiling below 1.
  EXPECT_THROW(testing::RunInMemory("altitude", 1, 2, {{"altitude", "0.5"}}), ExperimentError);
  EXPECT_THROW(testing::RunInMemory("altitude", 1, 2, {{"max-distance", "nan"}}), ExperimentError);
}

}  // namespace
}  // namespace riskplan::experiments
