// The one percentile and median definition (core/statistics.h), against the nearest-rank
// formula worked by hand: the value at rank ceil(p * n) of the n sorted finite values.
#include "riskplan/core/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace riskplan {
namespace {

TEST(Statistics, PercentileIsTheNearestRankOfTheFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> v{3.0, 1.0, nan, 2.0, 4.0, std::numeric_limits<double>::infinity()};
  // Finite values sorted: 1 2 3 4 (n = 4).
  EXPECT_EQ(Percentile(v, 0.0), 1.0);   // rank ceil(0) -> the first value
  EXPECT_EQ(Percentile(v, 0.25), 1.0);  // rank 1
  EXPECT_EQ(Percentile(v, 0.5), 2.0);   // rank 2
  EXPECT_EQ(Percentile(v, 0.95), 4.0);  // rank ceil(3.8) = 4
  EXPECT_EQ(Percentile(v, 1.5), 4.0);   // p is clamped to 1
  // 1..20: p95 is rank 19, an observed value (no interpolation).
  std::vector<double> w;
  for (int i = 1; i <= 20; ++i) w.push_back(i);
  EXPECT_EQ(Percentile(w, 0.95), 19.0);
  EXPECT_TRUE(std::isnan(Percentile({}, 0.5)));
  EXPECT_TRUE(std::isnan(Percentile({nan}, 0.5)));
}

TEST(Statistics, MedianIsTheMiddleOrTheMeanOfTheTwoMiddleValues) {
  EXPECT_EQ(Median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(Median({2.0, std::numeric_limits<double>::quiet_NaN(), 1.0}), 1.5);
  EXPECT_TRUE(std::isnan(Median({})));
}

}  // namespace
}  // namespace riskplan
