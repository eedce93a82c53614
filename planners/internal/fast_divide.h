// Division of non-negative 31-bit integers by a run-time constant with one multiply and a shift
// (the round-up method of Granlund & Montgomery 1994): with s = ceil(log2 d) and
// m = floor(2^(32+s) / d) + 1, floor(n * m / 2^(32+s)) = floor(n / d) for every 0 <= n < 2^31,
// and n * m < 2^64. The graphs decode vertex ids into coordinates with it in their inner loops,
// where a hardware division would cost more than the rest of the expansion.
#pragma once

#include <cstdint>
#include <string>

#include "riskplan/core/check.h"

namespace riskplan::internal {

class FastDivider {
 public:
  FastDivider() = default;
  explicit FastDivider(std::uint32_t d) : d_(d) {
    RISKPLAN_CHECK(d > 0, "divisor " + std::to_string(d));
    int s = 0;
    while ((std::uint64_t{1} << s) < d) ++s;
    shift_ = 32 + s;
    m_ = ((std::uint64_t{1} << shift_) / d) + 1;
  }
  std::int32_t Div(std::int32_t n) const {
    return static_cast<std::int32_t>((static_cast<std::uint64_t>(n) * m_) >> shift_);
  }
  std::uint32_t divisor() const { return d_; }

 private:
  std::uint64_t m_ = 0;
  int shift_ = 0;
  std::uint32_t d_ = 1;
};

}  // namespace riskplan::internal
