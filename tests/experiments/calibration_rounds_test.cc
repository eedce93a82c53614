// The rounds of the calibration loop (experiments/calibration_rounds.h): the seeded exploration
// stays within its stated ranges, the Poisson-binomial interval matches hand-computed and
// closed-form binomial cases, and a round is accepted exactly when its fit predicts its missions.
#include "riskplan/experiments/calibration_rounds.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace riskplan::experiments
