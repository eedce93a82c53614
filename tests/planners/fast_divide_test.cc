#include "riskplan/planners/internal/fast_divide.h"

#include <gtest/gtest.h>

#include <random>

namespace riskplan::internal {
namespace {

TEST(FastDivider, EqualsIntegerDivisionOnEdgeAndRandomValues) {
  std::mt19937_64 rng(31);
  for (std::uint32_t d :
       {1u, 2u, 3u, 7u, 10u, 49u, 194u, 389u, 512u, 1000u, 65537u, 123457u, (1u << 31) - 1}) {
    const FastDivider f(d);
    for (std::int32_t n : {0, 1, static_cast<std::int32_t>(d) - 1, static_cast<std::int32_t>(d),
                           0x7fffffff, 0x7ffffffe}) {
      if (n < 0) continue;
      EXPECT_EQ(f.Div(n), n / static_cast<std::int32_t>(d)) << n << " / " << d;
    }
    for (int i = 0; i < 20000; ++i) {
      const auto n = static_cast<std::int32_t>(rng() & 0x7fffffff);
      ASSERT_EQ(f.Div(n), n / static_cast<std::int64_t>(d)) << n << " / " << d;
    }
  }
}

}  // namespace
}  // namespace riskplan::internal
