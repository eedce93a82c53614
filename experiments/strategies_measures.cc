#include "riskplan/experiments/internal/strategies_measures.h"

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

Interval RiskRatioInterval(double y1, double n1, double y2, double n2) {
  if (!(n1 > 0) || !(n2 > 0) || y1 < 0 || y2 < 0 || y1 > n1 || y2 > n2) return {kNaN, kNaN, kNaN};
  const double inf = std::numeric_limits<double>::infinity();
  // MOVER (Newcombe's recipe, as for the difference) on the log scale: the Wilson limits of
  // each proportion, taken to logs, bound log p1 - log p2. A zero count has no log: then the
  // ratio's limit on that side is 0 (y1 = 0) or infinite (y2 = 0), and the other limit is the
  // ratio of the two proportions' outer Wilson limits, which is conservative.
  const Interval a = WilsonInterval(y1, n1), b = WilsonInterval(y2, n2);
  Interval r;
  r.estimate = b.estimate > 0 ? a.estimate / b.estimate : kNaN;
  if (y1 > 0 && y2 > 0) {
    const double log_ratio = std::log(a.estimate) - std::log(b.estimate);
    r.low = std::exp(log_ratio - std::hypot(std::log(a.estimate) - std::log(a.low),
                                            std::log(b.high) - std::log(b.estimate)));
    r.high = std::exp(log_ratio + std::hypot(std::log(a.high) - std::log(a.estimate),
                                             std::log(b.estimate) - std::log(b.low)));
  } else {
    r.low = y1 > 0 ? a.low / b.high : 0.0;
    r.high = y2 > 0 ? a.high / b.low : inf;
  }
  return r;
}

Interval RateRatioInterval(double y1, double e1, double y2, double e2) {
  if (!(e1 > 0) || !(e2 > 0) || y1 < 0 || y2 < 0) return {kNaN, kNaN, kNaN};
  const double inf = std::numeric_limits<double>::infinity();
  if (y1 + y2 <= 0) return {kNaN, 0.0, inf};
  // Given y1 + y2 events, y1 is binomial with pi = R e1 / (R e1 + e2), R the rate ratio: the
  // Wilson interval of pi maps to R = pi / (1 - pi) x e2 / e1.
  const Interval pi = WilsonInterval(y1, y1 + y2);
  auto ratio = [&](double p) { return p >= 1.0 ? inf : p / (1.0 - p) * (e2 / e1); };
  return {y2 > 0 ? (y1 / e1) / (y2 / e2) : kNaN, ratio(pi.low), ratio(pi.high)};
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
