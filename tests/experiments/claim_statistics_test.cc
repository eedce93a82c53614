// The statistics behind the planner-only experiments' verdicts (framework/claim_statistics.h),
// against hand-computed values and constructed data.
#include "riskplan/framework/claim_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace riskplan::experiments {
namespace {

TEST(SpearmanInterval, MatchesAHandComputedFisherInterval) {
  // Ranks of y: 1 3 2 5 4 6 8 7 against 1..8: sum d^2 = 0+1+1+1+1+0+1+1 = 6,
  // rho = 1 - 6 * 6 / (8 * 63) = 1 - 36/504 = 0.928571...
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> y{10, 30, 20, 50, 40, 60, 80, 70};
  const Interval i = SpearmanInterval(x, y);
  const double rho = 1.0 - 36.0 / 504.0;
  EXPECT_NEAR(i.estimate, rho, 1e-12);
  // z = atanh(rho), se = sqrt((1 + rho^2 / 2) / (n - 3)), 95 %: z +- 1.959964 se.
  const double se = std::sqrt((1.0 + rho * rho / 2.0) / 5.0);
  EXPECT_NEAR(i.low, std::tanh(std::atanh(rho) - 1.959964 * se), 1e-12);
  EXPECT_NEAR(i.high, std::tanh(std::atanh(rho) + 1.959964 * se), 1e-12);
  EXPECT_NEAR(i.low, 0.5366, 1e-4);  // by hand: atanh(0.928571) = 1.64792, se = 0.53500
  EXPECT_LT(i.high, 1.0);
}

TEST(SpearmanInterval, PerfectAndTooShortSeries) {
  const Interval perfect = SpearmanInterval({1, 2, 3, 4, 5}, {2, 4, 8, 16, 32});
  EXPECT_EQ(perfect.estimate, 1.0);
  EXPECT_EQ(perfect.low, 1.0);
  EXPECT_TRUE(std::isnan(SpearmanInterval({1, 2, 3}, {1, 2, 3}).low));
  EXPECT_TRUE(std::isnan(SpearmanInterval({1, 2, 3, 4}, {5, 5, 5, 5}).estimate));
}

TEST(BootstrapInterval, AgreesWithTheNormalIntervalOfAMeanAndRepeatsForASeed) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(3.0, 2.0);
  std::vector<double> v(400);
  for (double& x : v) x = normal(rng);
  auto mean = [&](const GroupIndices& idx) {
    double s = 0.0;
    for (std::size_t i : idx[0]) s += v[i];
    return s / static_cast<double>(idx[0].size());
  };
  const Interval b = BootstrapInterval({v.size()}, mean, 9, 4000);
  const Interval n = MeanInterval(v);
  EXPECT_DOUBLE_EQ(b.estimate, n.estimate);
  // The percentile bootstrap of a mean of 400 normal values matches the normal interval to a
  // few per cent of its width.
  const double width = n.high - n.low;
  EXPECT_NEAR(b.low, n.low, 0.08 * width);
  EXPECT_NEAR(b.high, n.high, 0.08 * width);
  const Interval again = BootstrapInterval({v.size()}, mean, 9, 4000);
  EXPECT_EQ(again.low, b.low);
  EXPECT_EQ(again.high, b.high);
  EXPECT_NE(BootstrapInterval({v.size()}, mean, 10, 4000).low, b.low);
}

TEST(BootstrapInterval, ResamplesEachGroupWithinItself) {
  // Group 0 is constant 1, group 1 constant 5: any resample's difference of means is exactly -4.
  const std::vector<std::vector<double>> groups{{1, 1, 1}, {5, 5, 5, 5, 5}};
  const Interval d = BootstrapInterval(
      {3, 5},
      [&](const GroupIndices& idx) {
        double a = 0, b = 0;
        for (std::size_t i : idx[0]) a += groups[0][i];
        for (std::size_t i : idx[1]) b += groups[1][i];
        return a / idx[0].size() - b / idx[1].size();
      },
      1, 200);
  EXPECT_EQ(d.estimate, -4.0);
  EXPECT_EQ(d.low, -4.0);
  EXPECT_EQ(d.high, -4.0);
  EXPECT_TRUE(std::isnan(BootstrapInterval(
                             {3, 0}, [](const GroupIndices&) { return 0.0; }, 1, 10)
                             .estimate));
}

TEST(LogBins, BinsAreCentredOnPowersOfTenAndHoldTheirMembers) {
  // 10 bins per decade: the bin of 0.1 is [10^-1.05, 10^-0.95) = [0.0891, 0.1122).
  const std::vector<double> v{0.1, 0.09, 0.111, 0.113, 0.0890, 0.0, -1.0, 1.0};
  const std::vector<LogBin> bins = LogBins(v, 10);
  ASSERT_EQ(bins.size(), 4u);  // 0.0890 | 0.09 0.1 0.111 | 0.113 | 1.0
  EXPECT_EQ(bins[0].members, (std::vector<std::size_t>{4}));
  EXPECT_EQ(bins[1].index, -10);
  EXPECT_NEAR(bins[1].centre, 0.1, 1e-15);
  EXPECT_NEAR(bins[1].low, std::pow(10.0, -1.05), 1e-15);
  EXPECT_EQ(bins[1].members, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(bins[2].members, (std::vector<std::size_t>{3}));
  EXPECT_EQ(bins[3].index, 0);
  EXPECT_EQ(bins[3].members, (std::vector<std::size_t>{7}));
}

TEST(FirstCrossing, InterpolatesInLogX) {
  // y crosses 1 between x = 0.01 (y 0) and x = 1 (y 2): half way in log x, at 0.1.
  EXPECT_NEAR(FirstCrossing({0.001, 0.01, 1.0, 10.0}, {0.0, 0.0, 2.0, 0.5}, 1.0), 0.1, 1e-12);
  EXPECT_EQ(FirstCrossing({0.5, 1.0}, {3.0, 4.0}, 1.0), 0.5);
  EXPECT_TRUE(std::isnan(FirstCrossing({0.5, 1.0}, {0.1, 0.2}, 1.0)));
}

TEST(OriginKnee, FindsTheInteriorKneeOfAFlattenedSweep) {
  // Expansions fall and cost rises with alpha; after alpha index 4 both are flat. Normalised
  // (x: (e - 10) / 90, y: (c - 1) / 1): (1, 0) (0.444, 0.02) (0.111, 0.1) (0.022, 0.5)
  // (0, 1) (0, 1): closest to the origin is index 2, at sqrt(0.111^2 + 0.1^2) = 0.1495.
  const std::vector<double> e{100, 50, 20, 12, 10, 10};
  const std::vector<double> c{1.0, 1.02, 1.1, 1.5, 2.0, 2.0};
  const SweepKnee k = OriginKnee(e, c, 0.05);
  EXPECT_EQ(k.index, 2);
  EXPECT_NEAR(k.distance, std::hypot(10.0 / 90.0, 0.1), 1e-12);
  EXPECT_TRUE(k.flattened);
  EXPECT_TRUE(k.interior);
}

TEST(OriginKnee, ASweepThatStopsTooEarlyIsNotInterior) {
  // The same curve cut after index 3: the last two points still move, so the knee is not
  // trusted, although it is not an end point.
  const SweepKnee cut = OriginKnee({100, 50, 20, 12}, {1.0, 1.02, 1.1, 1.5}, 0.05);
  EXPECT_FALSE(cut.flattened);
  EXPECT_FALSE(cut.interior);
  // A sweep that has flattened by its last two points keeps an interior knee.
  const SweepKnee end = OriginKnee({100, 50, 10, 10}, {1.0, 1.0, 1.0, 1.0}, 0.05);
  EXPECT_EQ(end.index, 2);
  EXPECT_TRUE(end.interior);
  // A knee at the last point is never interior.
  const SweepKnee last = OriginKnee({100, 60, 30}, {1.0, 1.0, 1.0}, 0.05);
  EXPECT_EQ(last.index, 2);
  EXPECT_FALSE(last.interior);
  EXPECT_EQ(OriginKnee({1, 2}, {1, 2}, 0.05).index, -1);
}

TEST(AsClaim, CarriesTheSampleAndTheTest) {
  const ClaimCheck c =
      CheckClaim("x rises", {0.8, 0.6, 0.9}, {0.0, 1.0}, 30, "distances", "Spearman, Fisher z", 2);
  const Claim claim = AsClaim(c);
  EXPECT_EQ(claim.verdict, "holds");
  EXPECT_EQ(claim.measured, "0.80 [0.60, 0.90]");
  EXPECT_EQ(claim.sample, "30 distances");
  EXPECT_EQ(claim.test.rfind("Spearman, Fisher z", 0), 0u) << claim.test;
}

}  // namespace
}  // namespace riskplan::experiments
