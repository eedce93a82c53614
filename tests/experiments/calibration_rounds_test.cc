// The rounds of the calibration loop (experiments/calibration_rounds.h): the seeded exploration
// stays within its stated ranges, the Poisson-binomial interval matches hand-computed and
// closed-form binomial cases, and a round is accepted exactly when its fit predicts its missions.
#include "riskplan/experiments/calibration_rounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "riskplan/experiments/calibration_loop.h"
#include "riskplan/planners/cost_model.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::experiments {
namespace {

namespace cal = riskplan::calibration;

LoopParameters Base() {
  LoopParameters p;
  p.neighbour_risk = 0.8;
  p.prior_scale = {1.0, 0.5, 2.0};
  return p;
}

TEST(CalibrationRounds, ExplorationIsSeededAndStaysWithinItsFactor) {
  ExplorationOptions o;
  o.factor = 2.0;
  o.blind_legs = false;
  const LoopParameters base = Base();
  const ExploredMission a = ExploreParameters(base, o, 17, 0);
  const ExploredMission b = ExploreParameters(base, o, 17, 0);
  EXPECT_EQ(a.parameters.neighbour_risk, b.parameters.neighbour_risk);
  EXPECT_EQ(a.parameters.prior_scale, b.parameters.prior_scale);
  EXPECT_NE(a.parameters.neighbour_risk,
            ExploreParameters(base, o, 18, 0).parameters.neighbour_risk);
  // log(theta' / theta) uniform in [-log 2, log 2]: over 400 seeds within it, reaching near both
  // ends, with mean near 0 (sd of the mean log(2) / sqrt(3 * 400) = 0.02).
  double lowest = 1.0, highest = -1.0, sum = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const ExploredMission m = ExploreParameters(base, o, seed, static_cast<int>(seed));
    EXPECT_EQ(m.blind_band, -1);
    std::vector<double> logs{std::log(m.parameters.neighbour_risk / base.neighbour_risk)};
    for (std::size_t k = 0; k < base.prior_scale.size(); ++k) {
      logs.push_back(std::log(m.parameters.prior_scale[k] / base.prior_scale[k]));
    }
    for (double l : logs) {
      EXPECT_LE(std::abs(l), std::log(2.0) + 1e-12);
      lowest = std::min(lowest, l);
      highest = std::max(highest, l);
      sum += l;
      ++n;
    }
  }
  EXPECT_LT(lowest, -0.95 * std::log(2.0));
  EXPECT_GT(highest, 0.95 * std::log(2.0));
  EXPECT_NEAR(sum / n, 0.0, 0.06);
}

TEST(CalibrationRounds, BlindLegsCycleThroughEveryBand) {
  ExplorationOptions o;
  o.factor = 1.0;  // no random factor: only the blind band changes
  const LoopParameters base = Base();
  for (int k = 0; k < 8; ++k) {
    const ExploredMission m = ExploreParameters(base, o, 5, k);
    const int expected_band = k % 4 < 3 ? k % 4 : -1;
    EXPECT_EQ(m.blind_band, expected_band) << "mission " << k;
    EXPECT_DOUBLE_EQ(m.parameters.neighbour_risk, base.neighbour_risk);
    for (int b = 0; b < 3; ++b) {
      EXPECT_DOUBLE_EQ(m.parameters.prior_scale[b], b == expected_band ? 0.0 : base.prior_scale[b]);
    }
  }
  std::string error;
  o.factor = 0.5;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("exploration factor"), std::string::npos);
}

TEST(CalibrationRounds, PoissonBinomialIntervalMatchesHandComputedCases) {
  // p = 0.99, 0.99, 0.2: P(0) = 0.00008, P(1) = 0.01586, P(2) = 0.78804, P(3) = 0.19602; the CDF
  // passes 0.025 at 2 and 0.975 at 3.
  const CrashPrediction c = PredictCrashes({{0.99, 2}, {0.2, 1}}, 1);
  EXPECT_NEAR(c.expected, 2.18, 1e-12);
  EXPECT_NEAR(c.sd, std::sqrt(2 * 0.99 * 0.01 + 0.2 * 0.8), 1e-12);
  EXPECT_EQ(c.low_95, 2);
  EXPECT_EQ(c.high_95, 3);
  EXPECT_FALSE(c.inside);
  EXPECT_TRUE(PredictCrashes({{0.99, 2}, {0.2, 1}}, 3).inside);
  // Binomial(10, 0.1): CDF 0.3487, 0.7361, 0.9298, 0.9872 at 0..3.
  const CrashPrediction b = PredictCrashes({{0.1, 10}}, 0);
  EXPECT_EQ(b.low_95, 0);
  EXPECT_EQ(b.high_95, 3);
  EXPECT_TRUE(b.inside);
  // No risk at all: the count is 0 for sure.
  const CrashPrediction z = PredictCrashes({{0.0, 1000}}, 1);
  EXPECT_EQ(z.low_95, 0);
  EXPECT_EQ(z.high_95, 0);
  EXPECT_FALSE(z.inside);
}

// The pooled tail (the distribution is kept only up to about 12 sd above the mean) does not move
// the ends: binomial(2000, 0.01) against its closed-form CDF.
TEST(CalibrationRounds, PoissonBinomialIntervalMatchesTheBinomialCdfOfALargeGroup) {
  const int n = 2000;
  const double p = 0.01;
  double cdf = 0.0;
  std::int64_t low = -1, high = -1;
  for (int k = 0; k <= n && high < 0; ++k) {
    cdf += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                    k * std::log(p) + (n - k) * std::log1p(-p));
    if (low < 0 && cdf > 0.025) low = k;
    if (cdf >= 0.975) high = k;
  }
  const CrashPrediction c = PredictCrashes({{p, n / 2}, {p, n / 2}}, 20);
  EXPECT_EQ(c.low_95, low);
  EXPECT_EQ(c.high_95, high);
  EXPECT_NEAR(c.expected, 20.0, 1e-9);
  EXPECT_TRUE(c.inside);
}

TEST(CalibrationRounds, RoundIsAcceptedOnlyWhenItsFitPredictsItsMissions) {
  cal::FitOptions fo;
  fo.band_min_altitude_in_meters = {0.0, 3.0, 6.0};
  const cal::FitSummary fit = ParametersAsModel(Base(), fo);
  const CrashPrediction inside = PredictCrashes({{0.1, 10}}, 2);
  const CrashPrediction above = PredictCrashes({{0.1, 10}}, 4);
  EXPECT_TRUE(JudgeRound(fit, inside).accepted);
  const RoundDecision rejected = JudgeRound(fit, above);
  EXPECT_FALSE(rejected.accepted);
  EXPECT_NE(rejected.reason.find("observed 4"), std::string::npos) << rejected.reason;
  EXPECT_NE(rejected.reason.find("[0 3]"), std::string::npos) << rejected.reason;
  cal::FitSummary none = fit;
  none.status = cal::FitStatus::kTooFewCrashes;
  none.message = "2 crashes";
  const RoundDecision no_fit = JudgeRound(none, inside);
  EXPECT_FALSE(no_fit.accepted);
  EXPECT_NE(no_fit.reason.find("too-few-crashes"), std::string::npos) << no_fit.reason;
}

TEST(CalibrationRounds, StepIsLimitedToAFractionOfTheHandSetValue) {
  const LoopParameters hand_set = HandSetParameters(RiskModelOptions::Reference(), 3);
  LoopParameters to;
  to.neighbour_risk = 3.0 * hand_set.neighbour_risk;
  to.prior_scale = {0.2, 5.0, 0.0};
  const LoopParameters from = MisSetParameters(3);
  const LoopParameters next = LimitStep(from, to, hand_set, 0.5);
  EXPECT_DOUBLE_EQ(next.neighbour_risk, 0.5 * hand_set.neighbour_risk);
  EXPECT_DOUBLE_EQ(next.prior_scale[0], 0.2);  // within the limit: reached
  EXPECT_DOUBLE_EQ(next.prior_scale[1], 0.5);
  EXPECT_DOUBLE_EQ(next.prior_scale[2], 0.0);
  const LoopParameters down = LimitStep(hand_set, MisSetParameters(3), hand_set, 0.25);
  EXPECT_DOUBLE_EQ(down.neighbour_risk, 0.75 * hand_set.neighbour_risk);
  EXPECT_DOUBLE_EQ(down.prior_scale[2], 0.75);
}

TEST(CalibrationRounds, ParametersBecomeThePlannersPriorMetreByMetre) {
  const RiskModelOptions hand = RiskModelOptions::Reference();
  cal::FitOptions fo;
  fo.band_min_altitude_in_meters = {0.0, 3.0, 6.0};
  fo.planner_form = hand;
  LoopParameters p;
  p.neighbour_risk = 0.3;
  p.prior_scale = {1.0, 0.5, 2.0};
  RiskModelOptions out;
  std::string error;
  ASSERT_TRUE(ParametersToRiskOptions(p, fo, hand, &out, &error)) << error;
  EXPECT_DOUBLE_EQ(out.neighbour_risk, 0.3);
  for (double z = 0.25; z < 10.0; z += 0.5) {
    const int b = cal::BandOf(fo.band_min_altitude_in_meters, z);
    EXPECT_DOUBLE_EQ(out.height_prior.At(z),
                     std::min(1.0, p.prior_scale[b] * hand.height_prior.At(z)))
        << "at " << z << " m";
  }
  ASSERT_TRUE(ParametersToRiskOptions(MisSetParameters(3), fo, hand, &out, &error)) << error;
  EXPECT_EQ(out.neighbour_risk, 0.0);
  for (double z = 0.25; z < 10.0; z += 0.5) EXPECT_EQ(out.height_prior.At(z), 0.0);
  // The flown options give the parameters back (no metre clipped here).
  ASSERT_TRUE(ParametersToRiskOptions(p, fo, hand, &out, &error)) << error;
  const LoopParameters read = ParametersFromRiskOptions(out, fo);
  EXPECT_DOUBLE_EQ(read.neighbour_risk, 0.3);
  for (int b = 0; b < 3; ++b) EXPECT_NEAR(read.prior_scale[b], p.prior_scale[b], 1e-12);
  // A fit's parameters come back as they were.
  LoopParameters back;
  ASSERT_TRUE(ParametersFromFit(ParametersAsModel(p, fo), HandSetParameters(hand, 3), &back));
  EXPECT_DOUBLE_EQ(back.neighbour_risk, 0.3);
  EXPECT_EQ(back.prior_scale, p.prior_scale);
  EXPECT_FALSE(ParametersToRiskOptions(MisSetParameters(2), fo, hand, &out, &error));
}

// The planner's risk cost of a cell, lambda * r(c) with lambda = crash cost x s, equals the crash
// cost times the crash hazard the fitted model (model `planner` with the risk scale) gives the
// same cell, on cells computed by hand from the reference preset's terms; and the hard rule (an
// observed obstacle above the ceiling) holds whatever the fitted values.
TEST(CalibrationRounds, PlannerRiskCostIsCrashCostTimesTheFittedModelsHazard) {
  cal::FitOptions fo;
  fo.model = cal::RiskFitModel::kPlanner;
  fo.band_min_altitude_in_meters = {0.0, 3.0, 6.0};
  fo.planner_form = RiskModelOptions::Reference();
  fo.fit_risk_scale = true;
  LoopParameters p;
  p.neighbour_risk = 0.5;
  p.prior_scale = {1.0, 2.0, 1.0};
  p.risk_scale = 0.04;
  const double crash_cost = 500.0;
  RiskModelOptions flown;
  std::string error;
  ASSERT_TRUE(ParametersToRiskOptions(p, fo, fo.planner_form, &flown, &error)) << error;
  EXPECT_DOUBLE_EQ(flown.risk_scale, 0.04);
  EXPECT_DOUBLE_EQ(flown.neighbour_risk, 0.5);
  sim::StrategyParameters sp =
      sim::StrategyParameters::ForPresets(RiskPreset::kReference, sim::CostPreset::k2017);
  sp.risk_weight = crash_cost;
  sp.neighbour_risk = flown.neighbour_risk;
  sp.height_prior = flown.height_prior;
  sp.risk_scale = flown.risk_scale;
  const sim::StrategyConfig config = sim::MakeStrategy(sim::Strategy::kPrior, sp);
  EXPECT_DOUBLE_EQ(config.cost.risk_weight, 20.0);  // 500 m per crash x 0.04
  EXPECT_DOUBLE_EQ(config.cost.max_cell_risk, 0.2);

  const GridGeometry grid(5, 5, 10, 1.0);
  std::map<CellId, CellEvidence> seen;
  const Cell free_cell{2, 2, 8}, obstacle{3, 2, 8};
  seen[grid.Id(free_cell)] = {true, 0.2f, false};
  seen[grid.Id(obstacle)] = {true, 0.9f, true};
  auto evidence = [&](CellId id) {
    const auto it = seen.find(id);
    return it == seen.end() ? CellEvidence{} : it->second;
  };
  const CellRiskFormula formula(config.risk, grid);
  const cal::FitSummary model = ParametersAsModel(p, fo);
  auto fitted_hazard = [&](bool unknown, double occupancy, double altitude, double sum) {
    cal::TraversalRecord r;
    r.unknown = unknown;
    r.occupancy = unknown ? 0.0 : occupancy;
    r.neighbourhood = sum;
    r.altitude_in_meters = altitude;
    std::vector<cal::AggregatedRow> rows;
    std::string why;
    EXPECT_TRUE(cal::AggregateRecords({r}, cal::AggregationEdges(model.options), &rows, &why));
    return cal::PredictedHazard(model, rows.at(0));
  };

  // An unknown cell at 4.5 m among unknown cells: the prior is read one layer up (0.05 at 5.5 m,
  // band 1, m 2), its lower neighbour at 4.5 m (0.0833, band 1), its upper one at 6.5 m (0.033,
  // band 2, m 1); own = 0.005 x m x prior, the sum runs over the centre and 6 faces.
  const double own = 0.005 * 2 * 0.05, down = 0.005 * 2 * 0.0833, up = 0.005 * 1 * 0.033;
  const double sum_a = 5 * own + down + up;
  const double r_a = own + 0.5 * sum_a;
  const Cell a{1, 1, 4};
  EXPECT_NEAR(formula.Risk(a, evidence), r_a, 1e-7);
  EXPECT_NEAR(formula.NeighbourSum(a, evidence), sum_a, 1e-7);
  const double cost_a = config.cost.risk_weight * formula.Risk(a, evidence);
  EXPECT_NEAR(cost_a, 20.0 * r_a, 1e-5);
  EXPECT_NEAR(cost_a, crash_cost * fitted_hazard(true, 0, 4.5, sum_a), 1e-5 * cost_a);

  // A seen-free cell (occupancy 0.2) at 8.5 m beside an observed obstacle: the prior read at
  // 9.5 m is 0.0125 (band 2, m 1), the posterior post(p; q) = q p / (q p + (1 - q)(1 - p) + 1e-4)
  // is the seen cell's term (times 0.005 when free, as it is for the obstacle neighbour).
  auto post = [](double q, double v) { return q * v / (q * v + (1 - q) * (1 - v) + 1e-4); };
  const double own_b = 0.005 * post(0.0125, 0.2f);
  const double sum_b =
      own_b + post(0.0125, 0.9f) + 3 * 0.005 * 0.0125 + 0.005 * 0.001 + 0.005 * 0.0166;
  const double r_b = own_b + 0.5 * sum_b;
  EXPECT_NEAR(formula.Risk(free_cell, evidence), r_b, 1e-7);
  EXPECT_TRUE(WithinRiskCeiling(r_b, config.cost.max_cell_risk));
  const double cost_b = config.cost.risk_weight * formula.Risk(free_cell, evidence);
  EXPECT_NEAR(cost_b, crash_cost * fitted_hazard(false, 0.2f, 8.5, sum_b), 1e-5 * cost_b);

  // The obstacle: risk at least 1, above the ceiling, whatever the fitted values; the fitted
  // model gives it hazard s (risk 1 times the scale).
  EXPECT_GE(formula.Risk(obstacle, evidence), 1.0f);
  EXPECT_FALSE(WithinRiskCeiling(formula.Risk(obstacle, evidence), config.cost.max_cell_risk));
  EXPECT_NEAR(fitted_hazard(false, 0.9, 8.5, 1.0), 0.04, 1e-12);
  sim::StrategyParameters tiny = sp;
  tiny.neighbour_risk = 1e-6;
  tiny.risk_scale = 1e-6;
  tiny.height_prior = HeightPrior::Zero();
  const sim::StrategyConfig other = sim::MakeStrategy(sim::Strategy::kPrior, tiny);
  const CellRiskFormula other_formula(other.risk, grid);
  EXPECT_FALSE(WithinRiskCeiling(other_formula.Risk(obstacle, evidence), other.cost.max_cell_risk));
}

TEST(CalibrationRounds, EveryMissionFliesTheClearanceUnlessTurnedOff) {
  LoopSettings settings;
  EXPECT_TRUE(settings.obstacle_clearance);
  RiskModelOptions fitted = StrategyRiskOptions(settings);
  EXPECT_TRUE(fitted.obstacle_clearance);  // the hand-set side, and the fit's planner form
  fitted.neighbour_risk = 0.2;
  fitted.obstacle_clearance = false;  // a parameter file cannot turn it off for one side
  const sim::MissionOptions o = LoopMissionOptions(settings, 7, &fitted);
  EXPECT_TRUE(o.strategy_parameters.obstacle_clearance);
  EXPECT_EQ(o.strategy_parameters.neighbour_risk, 0.2);
  EXPECT_TRUE(sim::MakeStrategy(o.strategy, o.strategy_parameters).risk.obstacle_clearance);
  settings.obstacle_clearance = false;
  EXPECT_FALSE(StrategyRiskOptions(settings).obstacle_clearance);
  EXPECT_FALSE(LoopMissionOptions(settings, 7, nullptr).strategy_parameters.obstacle_clearance);
}

}  // namespace
}  // namespace riskplan::experiments
