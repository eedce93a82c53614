// The measures behind the strategies summary's verdicts
// (experiments/internal/strategies_measures.h) on hand-built rows, against hand-computed values:
// the realised cost, the pairing over every goal both strategies attempted, the ratio intervals,
// and the thesis's size words as verdict ranges.
#include "riskplan/experiments/internal/strategies_measures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace riskplan::experiments {
namespace {

CsvTable Goals(const std::vector<std::vector<std::string>>& rows) {
  CsvTable t;
  t.path = "goals.csv";
  t.header = {"run",    "strategy", "goal",       "outcome",
              "time_s", "energy_j", "distance_m", "expansions"};
  t.rows = rows;
  return t;
}

TEST(RealisedCost, CrashThenTimeThenEnergyWithTheStatedWeights) {
  const RealisedCostWeights w;  // crash 1000 s, timeout 180 s, 1 per s, 1 s per kJ
  EXPECT_DOUBLE_EQ(RealisedCost({"reached", 20.0, 3000.0, 50.0, 10}, w), 20.0 + 3.0);
  EXPECT_DOUBLE_EQ(RealisedCost({"crashed", 5.0, 1000.0, 8.0, 10}, w), 1000.0 + 5.0 + 1.0);
  EXPECT_DOUBLE_EQ(RealisedCost({"timed-out", 180.0, 2000.0, 3.0, 10}, w), 180.0 + 180.0 + 2.0);
  // A crash outweighs any flight that arrived within the timeout: safety first.
  EXPECT_GT(RealisedCost({"crashed", 0.0, 0.0, 0, 0}, w),
            RealisedCost({"reached", 180.0, 20000.0, 0, 0}, w));
  RealisedCostWeights doubled = w;
  doubled.energy_in_seconds_per_kilojoule *= 2;
  EXPECT_DOUBLE_EQ(RealisedCost({"reached", 20.0, 3000.0, 50.0, 10}, doubled), 20.0 + 6.0);
}

TEST(RealisedCost, WeightVariantsHalveAndDoubleEachWeightOnce) {
  const auto v = WeightVariants();
  ASSERT_EQ(v.size(), 9u);
  EXPECT_EQ(v[0].first, "base");
  const RealisedCostWeights base;
  int changed_crash = 0, changed_energy = 0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const RealisedCostWeights& w = v[i].second;
    const int differs = (w.crash_in_seconds != base.crash_in_seconds) +
                        (w.timeout_in_seconds != base.timeout_in_seconds) +
                        (w.time_per_second != base.time_per_second) +
                        (w.energy_in_seconds_per_kilojoule != base.energy_in_seconds_per_kilojoule);
    EXPECT_EQ(differs, 1) << v[i].first;
    changed_crash += w.crash_in_seconds != base.crash_in_seconds;
    changed_energy += w.energy_in_seconds_per_kilojoule != base.energy_in_seconds_per_kilojoule;
  }
  EXPECT_EQ(changed_crash, 2);
  EXPECT_EQ(changed_energy, 2);
}

TEST(PairAttempts, KeepsEveryGoalBothAttemptedIncludingUnreachedOnes) {
  // Run 0: a reaches goal 0 and crashes on goal 1 (its mission ends); b reaches goals 0-2.
  // Run 1: a times out on goal 0, b crashes on it.
  const AttemptsByStrategy attempts = ReadAttempts(Goals({
      {"0", "a", "0", "reached", "10", "2000", "20", "100"},
      {"0", "a", "1", "crashed", "4", "500", "6", "40"},
      {"0", "b", "0", "reached", "12", "2500", "22", "300"},
      {"0", "b", "1", "reached", "15", "3000", "25", "200"},
      {"0", "b", "2", "reached", "11", "2000", "18", "150"},
      {"1", "a", "0", "timed-out", "180", "9000", "30", "5000"},
      {"1", "b", "0", "crashed", "3", "400", "5", "60"},
  }));
  const RealisedCostWeights w;
  const PairedValues cost = PairAttempts(attempts, "a", "b", GoalMeasure::kRealisedCost, 180, w);
  // Goal (0, 2) was attempted by b only; the three others are paired, unreached ones included.
  ASSERT_EQ(cost.a.size(), 3u);
  EXPECT_EQ(cost.unreached_a, 2);
  EXPECT_EQ(cost.unreached_b, 1);
  // (run, goal) order: (0,0), (0,1), (1,0).
  EXPECT_DOUBLE_EQ(cost.a[0], 10 + 2.0);
  EXPECT_DOUBLE_EQ(cost.b[0], 12 + 2.5);
  EXPECT_DOUBLE_EQ(cost.a[1], 1000 + 4 + 0.5);
  EXPECT_DOUBLE_EQ(cost.b[1], 15 + 3.0);
  EXPECT_DOUBLE_EQ(cost.a[2], 180 + 180 + 9.0);
  EXPECT_DOUBLE_EQ(cost.b[2], 1000 + 3 + 0.4);
  // Time of an unreached goal is the goal timeout; energy and expansions are what was spent.
  const PairedValues time = PairAttempts(attempts, "a", "b", GoalMeasure::kTime, 180, w);
  EXPECT_EQ(time.a, (std::vector<double>{10, 180, 180}));
  EXPECT_EQ(time.b, (std::vector<double>{12, 15, 180}));
  const PairedValues energy = PairAttempts(attempts, "a", "b", GoalMeasure::kEnergy, 180, w);
  EXPECT_EQ(energy.a, (std::vector<double>{2000, 500, 9000}));
  const PairedValues exp = PairAttempts(attempts, "b", "a", GoalMeasure::kExpansions, 180, w);
  EXPECT_EQ(exp.a, (std::vector<double>{300, 200, 60}));
  EXPECT_EQ(exp.b, (std::vector<double>{100, 40, 5000}));
  // A strategy that is absent pairs nothing.
  EXPECT_TRUE(PairAttempts(attempts, "a", "c", GoalMeasure::kTime, 180, w).a.empty());
}

TEST(PairedRatioInterval, MatchesTheDeltaMethodComputedByHand) {
  // a = {1, 2, 3}, b = {2, 2, 4}: R = 8 / 6; d = b - R a = {2/3, -2/3, 0}, var(d) = 4/9;
  // se = sqrt(4/9 / 3) / mean(a) = 0.19245; R +- 1.96 se.
  const Interval r = PairedRatioInterval({1, 2, 3}, {2, 2, 4});
  const double se = std::sqrt(4.0 / 9.0 / 3.0) / 2.0;
  EXPECT_NEAR(r.estimate, 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.low, 4.0 / 3.0 - 1.959964 * se, 1e-6);
  EXPECT_NEAR(r.high, 4.0 / 3.0 + 1.959964 * se, 1e-6);
  // b exactly twice a: no spread around the ratio.
  const Interval exact = PairedRatioInterval({1, 5, 9}, {2, 10, 18});
  EXPECT_DOUBLE_EQ(exact.estimate, 2.0);
  EXPECT_NEAR(exact.low, 2.0, 1e-12);
  EXPECT_NEAR(exact.high, 2.0, 1e-12);
  // One pair: a ratio but no interval, so every verdict on it is inconclusive.
  const Interval one = PairedRatioInterval({2}, {3});
  EXPECT_DOUBLE_EQ(one.estimate, 1.5);
  EXPECT_FALSE(std::isfinite(one.low));
  EXPECT_EQ(JudgeInterval(one, kHigherRatio), Verdict::kInconclusive);
}

TEST(RatioIntervals, MoverAndConditionalBinomialByHand) {
  // 10/100 vs 20/100. Wilson: [0.055229, 0.174366] and [0.133367, 0.288829]; on the log scale
  // low = 0.5 exp(-hypot(ln(0.1 / 0.055229), ln(0.288829 / 0.2))) = 0.24873,
  // high = 0.5 exp(hypot(ln(0.174366 / 0.1), ln(0.2 / 0.133367))) = 0.99485.
  const Interval rr = RiskRatioInterval(10, 100, 20, 100);
  EXPECT_DOUBLE_EQ(rr.estimate, 0.5);
  EXPECT_NEAR(rr.low, 0.24873, 2e-4);
  EXPECT_NEAR(rr.high, 0.99485, 2e-4);
  // 1/20 vs 4/20, where u2 > 2 p2 (the MOVER-R closed form in the ratio itself fails there):
  // [0.03827, 1.5101].
  const Interval skewed = RiskRatioInterval(1, 20, 4, 20);
  EXPECT_NEAR(skewed.low, 0.03827, 2e-4);
  EXPECT_NEAR(skewed.high, 1.5101, 2e-3);
  // 5 crashes in 10 km vs 20 in 10 km: given 25 crashes, 5/25 has the Wilson interval
  // [0.08861, 0.39131], so R = pi / (1 - pi) lies in [0.09723, 0.64288].
  const Interval rate = RateRatioInterval(5, 10.0, 20, 10.0);
  EXPECT_DOUBLE_EQ(rate.estimate, 0.25);
  EXPECT_NEAR(rate.low, 0.09723, 5e-4);
  EXPECT_NEAR(rate.high, 0.64288, 5e-4);
  // No crash at all: the ratio is undefined, and so is every verdict on it.
  const Interval none = RiskRatioInterval(0, 50, 0, 50);
  EXPECT_FALSE(std::isfinite(none.estimate));
  EXPECT_EQ(JudgeInterval(none, kAboutAQuarter), Verdict::kInconclusive);
  EXPECT_EQ(JudgeInterval(RateRatioInterval(0, 5.0, 0, 5.0), kAboutAQuarter),
            Verdict::kInconclusive);
}

TEST(RatioIntervals, AZeroNumeratorKeepsTheEstimateInsideTheInterval) {
  // 0 crashes in 32 km against 1 in 30 km: the estimate 0 must lie inside its interval, which
  // a continuity-corrected log-scale interval does not give.
  const Interval rate = RateRatioInterval(0, 32.0, 1, 30.0);
  EXPECT_DOUBLE_EQ(rate.estimate, 0.0);
  EXPECT_DOUBLE_EQ(rate.low, 0.0);
  EXPECT_GT(rate.high, 1.0);
  const Interval risk = RiskRatioInterval(0, 20, 4, 20);
  EXPECT_DOUBLE_EQ(risk.estimate, 0.0);
  EXPECT_DOUBLE_EQ(risk.low, 0.0);
  EXPECT_GT(risk.high, 0.0);
  // A zero denominator rate: no estimate and no finite upper limit.
  const Interval up = RiskRatioInterval(3, 20, 0, 20);
  EXPECT_FALSE(std::isfinite(up.estimate));
  EXPECT_FALSE(std::isfinite(up.high));
  EXPECT_GT(up.low, 0.0);
}

TEST(RatioIntervals, CoverTheTrueRatioAboutNinetyFivePercentOfTheTime) {
  // Coverage by simulation, an oracle independent of the formulas: binomial counts with
  // p1 = 0.05, p2 = 0.2 (ratio 0.25) on 200 trials each, and Poisson counts with rates 0.5
  // and 2 per km over 20 km each.
  std::mt19937_64 rng(7);
  constexpr int kTrials = 4000;
  int risk_covered = 0, rate_covered = 0;
  std::binomial_distribution<int> b1(200, 0.05), b2(200, 0.2);
  std::poisson_distribution<int> q1(10.0), q2(40.0);
  for (int t = 0; t < kTrials; ++t) {
    const Interval r = RiskRatioInterval(b1(rng), 200, b2(rng), 200);
    risk_covered += r.low <= 0.25 && 0.25 <= r.high;
    const Interval q = RateRatioInterval(q1(rng), 20.0, q2(rng), 20.0);
    rate_covered += q.low <= 0.25 && 0.25 <= q.high;
  }
  // 95 % nominal; with 4000 trials the sampling error is about 0.35 points.
  EXPECT_NEAR(risk_covered / static_cast<double>(kTrials), 0.95, 0.02);
  EXPECT_NEAR(rate_covered / static_cast<double>(kTrials), 0.95, 0.02);
}

TEST(SizeWords, ThresholdsOfTheThesisWording) {
  // "about a quarter": inside [0.1, 0.45], so it also excludes 1.
  EXPECT_EQ(JudgeInterval({0.25, 0.15, 0.40}, kAboutAQuarter), Verdict::kHolds);
  EXPECT_EQ(JudgeInterval({0.25, 0.05, 0.40}, kAboutAQuarter), Verdict::kInconclusive);
  EXPECT_EQ(JudgeInterval({0.30, 0.12, 1.20}, kAboutAQuarter), Verdict::kInconclusive);
  EXPECT_EQ(JudgeInterval({0.6, 0.5, 0.7}, kAboutAQuarter), Verdict::kDoesNotHold);
  // Half is not a quarter, even when it is sure.
  EXPECT_EQ(JudgeInterval({0.5, 0.47, 0.53}, kAboutAQuarter), Verdict::kDoesNotHold);
  // "slightly" higher: up by under 15 %; +47 % is not slight.
  EXPECT_EQ(JudgeInterval({1.10, 1.05, 1.14}, kSlightlyHigherRatio), Verdict::kHolds);
  EXPECT_EQ(JudgeInterval({1.47, 1.30, 1.60}, kSlightlyHigherRatio), Verdict::kDoesNotHold);
  EXPECT_EQ(JudgeInterval({0.95, 0.90, 0.99}, kSlightlyHigherRatio), Verdict::kDoesNotHold);
  // "markedly" higher: over +50 %.
  EXPECT_EQ(JudgeInterval({1.8, 1.6, 2.0}, kMarkedlyHigherRatio), Verdict::kHolds);
  EXPECT_EQ(JudgeInterval({1.44, 1.40, 1.48}, kMarkedlyHigherRatio), Verdict::kDoesNotHold);
  EXPECT_EQ(JudgeInterval({1.44, 1.30, 1.60}, kMarkedlyHigherRatio), Verdict::kInconclusive);
}

TEST(EveryAspect, HoldsOnlyWhenEveryMeasureIsSignificantInTheThesissDirection) {
  auto part = [](const std::string& name, Interval i, std::int64_t n) {
    return CheckClaim(name, i, kHigherRatio, n, "paired goals", "test", 2);
  };
  const ClaimCheck yes = part("time", {1.3, 1.1, 1.5}, 40);
  const ClaimCheck unsure = part("energy", {1.1, 0.9, 1.3}, 40);
  const ClaimCheck no = part("cost", {0.7, 0.6, 0.8}, 30);
  EXPECT_EQ(EveryAspect("all", {yes, yes}).verdict, Verdict::kHolds);
  const ClaimCheck open = EveryAspect("all", {yes, unsure});
  EXPECT_EQ(open.verdict, Verdict::kInconclusive);
  EXPECT_EQ(open.decisive_sample, unsure.decisive_sample);
  EXPECT_GT(open.decisive_sample, 40);
  const ClaimCheck refuted = EveryAspect("all", {yes, unsure, no});
  EXPECT_EQ(refuted.verdict, Verdict::kDoesNotHold);
  EXPECT_EQ(refuted.sample, 30);
  EXPECT_EQ(EveryAspect("none", {}).verdict, Verdict::kInconclusive);
}

}  // namespace
}  // namespace riskplan::experiments
