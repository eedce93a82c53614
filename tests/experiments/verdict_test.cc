// The claim-verdict rule (framework/verdict.h) and Newcombe's difference interval, against
// published values and intervals constructed by hand.
#include "riskplan/framework/verdict.h"

#include <gtest/gtest.h>

#include <cmath>

namespace riskplan::experiments {
namespace {

TEST(ProportionDifferenceInterval, ReproducesNewcombesWorkedExample) {
  // Newcombe (1998), Statistics in Medicine 17:873-890, table II example (a): 56/70 vs 48/80,
  // method 10 (score interval, hybrid): 0.0524 to 0.3339.
  const Interval d = ProportionDifferenceInterval(56, 70, 48, 80);
  EXPECT_NEAR(d.estimate, 0.2, 1e-12);
  EXPECT_NEAR(d.low, 0.0524, 5e-5);
  EXPECT_NEAR(d.high, 0.3339, 5e-5);
}

TEST(ProportionDifferenceInterval, ReproducesNewcombesExampleWithAZeroCount) {
  // Table II example (e): 10/10 vs 0/20, hybrid 0.6791 to 1.0000 -- and its mirror (0/20 vs
  // 10/10) is the negated interval.
  const Interval d = ProportionDifferenceInterval(10, 10, 0, 20);
  EXPECT_NEAR(d.low, 0.6791, 5e-5);
  EXPECT_NEAR(d.high, 1.0, 5e-5);
  const Interval m = ProportionDifferenceInterval(0, 20, 10, 10);
  EXPECT_NEAR(m.low, -d.high, 1e-12);
  EXPECT_NEAR(m.high, -d.low, 1e-12);
}

TEST(JudgeInterval, InsideOutsideAndStraddling) {
  const ClaimRange quarter{0.1, 0.45};
  EXPECT_EQ(JudgeInterval({0.3, 0.2, 0.4}, quarter), Verdict::kHolds);
  EXPECT_EQ(JudgeInterval({0.7, 0.5, 0.9}, quarter), Verdict::kDoesNotHold);
  EXPECT_EQ(JudgeInterval({0.05, 0.01, 0.09}, quarter), Verdict::kDoesNotHold);
  EXPECT_EQ(JudgeInterval({0.4, 0.3, 0.6}, quarter), Verdict::kInconclusive);
  EXPECT_EQ(JudgeInterval({std::nan(""), std::nan(""), std::nan("")}, quarter),
            Verdict::kInconclusive);
  const ClaimRange slightly{-INFINITY, 0.15};  // "slightly": under +15 %
  EXPECT_EQ(JudgeInterval({0.05, -0.02, 0.12}, slightly), Verdict::kHolds);
  EXPECT_EQ(JudgeInterval({0.47, 0.30, 0.64}, slightly), Verdict::kDoesNotHold);
}

TEST(DecisiveSample, ShrinksTheHalfWidthInsideTheRoomToTheEdge) {
  // Estimate 0.4, half width 0.2 over 40 missions, edge at 0.45: the half width must shrink by
  // 0.2 / 0.05 = 4, so n grows by 16 -> 640.
  const ClaimRange quarter{0.1, 0.45};
  EXPECT_EQ(DecisiveSample({0.4, 0.2, 0.6}, quarter, 40), 640);
  // Already decided: no estimate.
  EXPECT_EQ(DecisiveSample({0.3, 0.2, 0.4}, quarter, 40), 0);
  // Estimate exactly on the edge: no sample decides it in expectation.
  EXPECT_EQ(DecisiveSample({0.45, 0.3, 0.6}, quarter, 40), 0);
}

TEST(DecisiveSampleByScaling, ZeroEventsShrinkAsOneOverNNotOneOverRootN) {
  // 0 crashes in 100 goals against "at most 2 %": the Wilson upper limit at 0 events is
  // z^2 / (n + z^2), which is at most 0.02 from n = z^2 / 0.02 - z^2 = 188.2 on.
  const ScaledInterval zero = [](double s) { return WilsonInterval(0.0, s * 100.0); };
  const double z2 = 1.959964 * 1.959964;
  EXPECT_EQ(DecisiveSampleByScaling(zero, {0.0, 0.02}, 100),
            static_cast<std::int64_t>(std::ceil(z2 / 0.02 - z2)));
  // The 1/sqrt(n) rule, which suits means, asks for more.
  EXPECT_GT(DecisiveSample(zero(1.0), {0.0, 0.02}, 100), 300);
  // Already decided, or never decided (the estimate sits on the edge): 0.
  EXPECT_EQ(DecisiveSampleByScaling(zero, {0.0, 0.5}, 100), 0);
  const ScaledInterval on_edge = [](double s) { return WilsonInterval(s * 2.0, s * 100.0); };
  EXPECT_EQ(DecisiveSampleByScaling(on_edge, {0.0, 0.02}, 100), 0);
  // The count-based CheckClaim states it.
  const ClaimCheck c = CheckClaim("at most 2 %", zero, {0.0, 0.02}, 100, "goals", "Wilson", 3);
  EXPECT_EQ(c.verdict, Verdict::kInconclusive);
  EXPECT_EQ(c.decisive_sample, static_cast<std::int64_t>(std::ceil(z2 / 0.02 - z2)));
}

TEST(CheckClaim, FillsEveryField) {
  const ClaimCheck c = CheckClaim("prior lowers failures to about a quarter", {0.4, 0.2, 0.6},
                                  {0.1, 0.45}, 40, "missions", "ratio of failure rates", 2);
  EXPECT_EQ(c.verdict, Verdict::kInconclusive);
  EXPECT_EQ(c.measured, "0.40 [0.20, 0.60]");
  EXPECT_EQ(c.Sample(), "40 missions (about 640 would decide it)");
  EXPECT_NE(c.test.find("[0.10, 0.45]"), std::string::npos);
}

}  // namespace
}  // namespace riskplan::experiments
