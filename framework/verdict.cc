#include "riskplan/framework/verdict.h"

#include <algorithm>
#include <cmath>

namespace riskplan::experiments {

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kDoesNotHold:
      return "does not hold";
    case Verdict::kInconclusive:
      return "inconclusive";
  }
  return "inconclusive";
}

std::string ClaimRange::Text(int digits) const {
  const bool low_open = !std::isfinite(from), high_open = !std::isfinite(to);
  if (low_open && high_open) return "any";
  // Appended piece by piece, as in ToString(Cell) (core/types.cc): GCC 12's false -Wrestrict.
  std::string s;
  if (low_open) {
    s = "< ";
    s += FormatFixed(to, digits);
  } else if (high_open) {
    s = "> ";
    s += FormatFixed(from, digits);
  } else {
    s = "[";
    s += FormatFixed(from, digits);
    s += ", ";
    s += FormatFixed(to, digits);
    s += ']';
  }
  return s;
}

std::string ClaimCheck::Sample() const {
  std::string s = std::to_string(sample) + " " + sample_unit;
  if (verdict == Verdict::kInconclusive && decisive_sample > 0)
    s += " (about " + std::to_string(decisive_sample) + " would decide it)";
  return s;
}

Verdict JudgeInterval(const Interval& effect, const ClaimRange& range) {
  if (!std::isfinite(effect.low) || !std::isfinite(effect.high) || effect.low > effect.high)
    return Verdict::kInconclusive;
  if (effect.low >= range.from && effect.high <= range.to) return Verdict::kHolds;
  if (effect.high < range.from || effect.low > range.to) return Verdict::kDoesNotHold;
  return Verdict::kInconclusive;
}

std::int64_t DecisiveSample(const Interval& effect, const ClaimRange& range, std::int64_t sample) {
  if (sample <= 0 || JudgeInterval(effect, range) != Verdict::kInconclusive) return 0;
  if (!std::isfinite(effect.estimate) || !std::isfinite(effect.low) || !std::isfinite(effect.high))
    return 0;
  // The half width on the side of each edge the interval straddles, and the room the estimate
  // leaves to that edge: inside the range the interval must shrink inside it, outside the range
  // it must shrink off the edge it crosses.
  double need = 1.0;  // factor by which the half width must shrink
  bool any = false;
  for (double edge : {range.from, range.to}) {
    if (!std::isfinite(edge) || !(effect.low < edge && edge < effect.high)) continue;
    const double half =
        edge > effect.estimate ? effect.high - effect.estimate : effect.estimate - effect.low;
    const double room = std::abs(edge - effect.estimate);
    if (room <= 0.0 || half <= 0.0) return 0;  // the estimate sits on the edge: no estimate
    need = std::max(need, half / room);
    any = true;
  }
  if (!any) return 0;
  const double n = std::ceil(static_cast<double>(sample) * need * need);
  return n > 1e12 ? 0 : static_cast<std::int64_t>(n);
}

std::int64_t DecisiveSampleByScaling(const ScaledInterval& effect_at, const ClaimRange& range,
                                     std::int64_t sample) {
  if (sample <= 0) return 0;
  auto decided = [&](double scale) {
    return JudgeInterval(effect_at(scale), range) != Verdict::kInconclusive;
  };
  if (decided(1.0)) return 0;
  // Double the scale until the claim is decided, then bisect on whole samples.
  double low = 1.0, high = 2.0;
  constexpr double kMaxScale = 1e6;
  while (!decided(high)) {
    low = high;
    high *= 2.0;
    if (high > kMaxScale) return 0;
  }
  const double n = static_cast<double>(sample);
  std::int64_t lo = static_cast<std::int64_t>(std::floor(low * n));
  std::int64_t hi = static_cast<std::int64_t>(std::ceil(high * n));
  while (hi - lo > 1) {
    const std::int64_t mid = lo + (hi - lo) / 2;
    (decided(static_cast<double>(mid) / n) ? hi : lo) = mid;
  }
  return hi;
}

ClaimCheck CheckClaim(const std::string& claim, const ScaledInterval& effect_at,
                      const ClaimRange& range, std::int64_t sample, const std::string& sample_unit,
                      const std::string& test, int digits) {
  ClaimCheck c = CheckClaim(claim, effect_at(1.0), range, sample, sample_unit, test, digits);
  c.decisive_sample =
      c.verdict == Verdict::kInconclusive ? DecisiveSampleByScaling(effect_at, range, sample) : 0;
  return c;
}

ClaimCheck CheckClaim(const std::string& claim, const Interval& effect, const ClaimRange& range,
                      std::int64_t sample, const std::string& sample_unit, const std::string& test,
                      int digits) {
  ClaimCheck c;
  c.claim = claim;
  c.measured = FormatInterval(effect, digits);
  c.test = test + "; holds when the 95 % interval lies in " + range.Text(digits);
  c.verdict = JudgeInterval(effect, range);
  c.sample = sample;
  c.sample_unit = sample_unit;
  c.decisive_sample = DecisiveSample(effect, range, sample);
  return c;
}

Interval ProportionDifferenceInterval(double y1, double n1, double y2, double n2) {
  const Interval a = WilsonInterval(y1, n1), b = WilsonInterval(y2, n2);
  Interval d;
  d.estimate = a.estimate - b.estimate;
  d.low =
      d.estimate - std::sqrt(std::pow(a.estimate - a.low, 2) + std::pow(b.high - b.estimate, 2));
  d.high =
      d.estimate + std::sqrt(std::pow(a.high - a.estimate, 2) + std::pow(b.estimate - b.low, 2));
  return d;
}

Interval PairedProportionDifferenceInterval(double both, double only_first, double only_second,
                                            double neither) {
  const double n = both + only_first + only_second + neither;
  const Interval a = WilsonInterval(both + only_first, n),
                 b = WilsonInterval(both + only_second, n);
  const double margins =
      (both + only_first) * (only_second + neither) * (both + only_second) * (only_first + neither);
  const double cross = both * neither - only_first * only_second;
  double numerator = 0.0;  // the continuity-corrected ad - bc (Newcombe's phi-hat)
  if (cross > n / 2.0) numerator = cross - n / 2.0;
  if (cross < 0.0) numerator = cross;
  const double phi = margins > 0.0 ? numerator / std::sqrt(margins) : 0.0;
  const double dl1 = a.estimate - a.low, du1 = a.high - a.estimate;
  const double dl2 = b.estimate - b.low, du2 = b.high - b.estimate;
  Interval d;
  d.estimate = a.estimate - b.estimate;
  d.low = d.estimate - std::sqrt(std::max(0.0, dl1 * dl1 - 2.0 * phi * dl1 * du2 + du2 * du2));
  d.high = d.estimate + std::sqrt(std::max(0.0, du1 * du1 - 2.0 * phi * du1 * dl2 + dl2 * dl2));
  return d;
}

}  // namespace riskplan::experiments
