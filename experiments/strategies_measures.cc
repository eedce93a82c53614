#include "experiments/internal/strategies_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace riskplan::experiments {

AttemptsByStrategy ReadAttempts(const CsvTable& t) {
  AttemptsByStrategy out;
  const std::vector<double> run = t.Numbers("run"), goal = t.Numbers("goal"),
                            time = t.Numbers("time_s"), energy = t.Numbers("energy_j"),
                            distance = t.Numbers("distance_m"),
                            expansions = t.Numbers("expansions");
  const std::vector<std::string> strategy = t.Strings("strategy"), outcome = t.Strings("outcome");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    out[strategy[i]][{static_cast<int>(run[i]), static_cast<int>(goal[i])}] =
        AttemptedGoal{outcome[i], time[i], energy[i], distance[i], expansions[i]};
  }
  return out;
}

std::string RealisedCostWeights::Text() const {
  auto n = [](double v) { return FormatFixed(v, v == std::round(v) ? 0 : 2); };
  return "crash " + n(crash_in_seconds) + " s, timeout " + n(timeout_in_seconds) + " s, time " +
         n(time_per_second) + " / s, energy " + n(energy_in_seconds_per_kilojoule) + " s / kJ";
}

double RealisedCost(const AttemptedGoal& g, const RealisedCostWeights& w) {
  double cost = w.time_per_second * g.time_s + w.energy_in_seconds_per_kilojoule * g.energy_j / 1e3;
  if (g.outcome == "crashed") cost += w.crash_in_seconds;
  if (g.outcome == "timed-out") cost += w.timeout_in_seconds;
  return cost;
}

std::vector<std::pair<std::string, RealisedCostWeights>> WeightVariants() {
  std::vector<std::pair<std::string, RealisedCostWeights>> out{{"base", {}}};
  for (double f : {0.5, 2.0}) {
    const std::string x = f < 1 ? " x0.5" : " x2";
    RealisedCostWeights w;
    w.crash_in_seconds *= f;
    out.push_back({"crash" + x, w});
    w = {};
    w.timeout_in_seconds *= f;
    out.push_back({"timeout" + x, w});
    w = {};
    w.time_per_second *= f;
    out.push_back({"time" + x, w});
    w = {};
    w.energy_in_seconds_per_kilojoule *= f;
    out.push_back({"energy" + x, w});
  }
  return out;
}

double MeasureOf(const AttemptedGoal& g, GoalMeasure measure, double goal_timeout_in_seconds,
                 const RealisedCostWeights& weights) {
  switch (measure) {
    case GoalMeasure::kRealisedCost:
      return RealisedCost(g, weights);
    case GoalMeasure::kTime:
      return g.reached() ? g.time_s : std::max(g.time_s, goal_timeout_in_seconds);
    case GoalMeasure::kEnergy:
      return g.energy_j;
    case GoalMeasure::kExpansions:
      return g.expansions;
  }
  return 0.0;
}

PairedValues PairAttempts(const AttemptsByStrategy& attempts, const std::string& a,
                          const std::string& b, GoalMeasure measure, double goal_timeout_in_seconds,
                          const RealisedCostWeights& weights) {
  PairedValues p;
  const auto ia = attempts.find(a), ib = attempts.find(b);
  if (ia == attempts.end() || ib == attempts.end()) return p;
  for (const auto& [key, ga] : ia->second) {
    const auto it = ib->second.find(key);
    if (it == ib->second.end()) continue;
    const AttemptedGoal& gb = it->second;
    p.a.push_back(MeasureOf(ga, measure, goal_timeout_in_seconds, weights));
    p.b.push_back(MeasureOf(gb, measure, goal_timeout_in_seconds, weights));
    p.unreached_a += !ga.reached();
    p.unreached_b += !gb.reached();
  }
  return p;
}

namespace {
constexpr double kZ = 1.959963984540054;  // two-sided 95 % normal quantile
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Interval PairedRatioInterval(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  double sa = 0, sb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sa += a[i];
    sb += b[i];
  }
  if (n == 0 || !(sa > 0)) return {kNaN, kNaN, kNaN};
  const double r = sb / sa;
  if (n < 2) return {r, kNaN, kNaN};  // a ratio, but no interval from one pair
  const double ma = sa / static_cast<double>(n);
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) ss += std::pow(b[i] - r * a[i], 2);
  const double var_d = ss / static_cast<double>(n - 1);  // sample variance of b - R a (mean 0)
  const double se = std::sqrt(var_d / static_cast<double>(n)) / ma;
  return {r, r - kZ * se, r + kZ * se};
}

namespace {
Interval LogRatio(double y1, double y2, double ratio_scale, double var_log) {
  const double r = (y1 / y2) * ratio_scale;
  const double h = kZ * std::sqrt(var_log);
  return {r, r * std::exp(-h), r * std::exp(h)};
}
}  // namespace

Interval RiskRatioInterval(std::int64_t y1, std::int64_t n1, std::int64_t y2, std::int64_t n2) {
  if (n1 <= 0 || n2 <= 0) return {kNaN, kNaN, kNaN};
  double a = static_cast<double>(y1), b = static_cast<double>(y2);
  double m1 = static_cast<double>(n1), m2 = static_cast<double>(n2);
  if (y1 == 0 || y2 == 0) {
    a += 0.5;
    b += 0.5;
    m1 += 0.5;
    m2 += 0.5;
  }
  const Interval i = LogRatio(a, b, m2 / m1, 1 / a - 1 / m1 + 1 / b - 1 / m2);
  // The point estimate is the uncorrected ratio (undefined when the second rate is 0).
  const double p1 = static_cast<double>(y1) / n1, p2 = static_cast<double>(y2) / n2;
  return {p2 > 0 ? p1 / p2 : kNaN, i.low, i.high};
}

Interval RateRatioInterval(std::int64_t y1, double e1, std::int64_t y2, double e2) {
  if (!(e1 > 0) || !(e2 > 0)) return {kNaN, kNaN, kNaN};
  double a = static_cast<double>(y1), b = static_cast<double>(y2);
  if (y1 == 0 || y2 == 0) {
    a += 0.5;
    b += 0.5;
  }
  const Interval i = LogRatio(a, b, e2 / e1, 1 / a + 1 / b);
  return {y2 > 0 ? (y1 / e1) / (y2 / e2) : kNaN, i.low, i.high};
}

ClaimCheck EveryAspect(const std::string& claim, const std::vector<ClaimCheck>& parts) {
  ClaimCheck c;
  c.claim = claim;
  bool all = !parts.empty(), any_not = false;
  std::int64_t sample = std::numeric_limits<std::int64_t>::max(), decisive = 0;
  std::string measured, test;
  for (const ClaimCheck& p : parts) {
    all = all && p.verdict == Verdict::kHolds;
    any_not = any_not || p.verdict == Verdict::kDoesNotHold;
    sample = std::min(sample, p.sample);
    decisive = std::max(decisive, p.decisive_sample);
    measured += (measured.empty() ? "" : "; ") + p.claim + ": " + VerdictName(p.verdict);
  }
  c.verdict = all ? Verdict::kHolds : any_not ? Verdict::kDoesNotHold : Verdict::kInconclusive;
  c.measured = measured;
  c.test = "every one of the " + std::to_string(parts.size()) +
           " measures above significant in the thesis's direction";
  c.sample = parts.empty() ? 0 : sample;
  c.sample_unit = parts.empty() ? "" : parts.front().sample_unit;
  c.decisive_sample = c.verdict == Verdict::kInconclusive ? decisive : 0;
  return c;
}

}  // namespace riskplan::experiments
