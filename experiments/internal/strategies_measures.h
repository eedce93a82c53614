// The measures behind the strategies summary's verdicts (strategies_summary.cc), kept apart so
// tests can check them on hand-built rows (experiments-internal).
//
// Realised cost. Every strategy plans with its own objective (2d/3d: distance; risk/prior: plus
// lambda x risk; smooth: plus turns), so planned costs do not compare across strategies. The
// summary scores every attempted goal by what the flight actually did, in one cost that follows
// the thesis's order (ch. 6.1: "safety was most important, then traversal time, and finally the
// energy usage"):
//   cost = w_crash [crashed] + w_timeout [timed out] + w_time time_s + w_energy energy_kJ
// with w_crash 1000 s (about 40 goals' flight time), w_timeout 180 s (a second goal timeout),
// w_time 1 per s and w_energy 1 s per kJ (a goal's energy, about 3.5 kJ, weighs a few seconds).
//
// Pairing. Run r flies the same goals with every strategy, but a crash ends a mission, so the
// strategies attempt different goals. A comparison of two strategies uses every goal (run, index)
// that both attempted; a goal that one of them did not reach stays in, scored as follows:
//   realised cost  as above (the crash or timeout weight plus the time and energy it spent);
//   time           the goal timeout (it did not arrive within it), or the time spent if longer;
//   energy, expansions  what it spent on the goal (a lower bound of what arriving would cost).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/framework/experiment.h"
#include "riskplan/framework/verdict.h"

namespace riskplan::experiments {

// One row of goals.csv: a goal one strategy attempted.
struct AttemptedGoal {
  std::string outcome;  // reached, timed-out, crashed
  double time_s = 0, energy_j = 0, distance_m = 0, expansions = 0;
  bool reached() const { return outcome == "reached"; }
};
// strategy -> (run, goal index) -> the attempt.
using AttemptsByStrategy = std::map<std::string, std::map<std::pair<int, int>, AttemptedGoal>>;
AttemptsByStrategy ReadAttempts(const CsvTable& goals);

struct RealisedCostWeights {
  double crash_in_seconds = 1000.0;
  double timeout_in_seconds = 180.0;
  double time_per_second = 1.0;
  double energy_in_seconds_per_kilojoule = 1.0;
  std::string Text() const;  // "crash 1000 s, timeout 180 s, time 1 / s, energy 1 s / kJ"
};
double RealisedCost(const AttemptedGoal& goal, const RealisedCostWeights& weights);
// The base weights and each of the four weights halved and doubled (9 sets, base first).
std::vector<std::pair<std::string, RealisedCostWeights>> WeightVariants();

// A goal's value of one measure under the pairing rule above.
enum class GoalMeasure { kRealisedCost, kTime, kEnergy, kExpansions };
double MeasureOf(const AttemptedGoal& goal, GoalMeasure measure, double goal_timeout_in_seconds,
                 const RealisedCostWeights& weights);

// Values of strategies a and b over the goals both attempted, in (run, goal) order.
struct PairedValues {
  std::vector<double> a, b;
  int unreached_a = 0, unreached_b = 0;  // goals in the pairs that a / b did not reach
};
PairedValues PairAttempts(const AttemptsByStrategy& attempts, const std::string& a,
                          const std::string& b, GoalMeasure measure, double goal_timeout_in_seconds,
                          const RealisedCostWeights& weights);

// Ratio of means mean(b) / mean(a) of paired values with its 95 % interval by the delta method:
// var(R) = var(b - R a) / (n mean(a)^2). The bounds are not finite with fewer than 2 pairs, the
// estimate too when there is none or mean(a) <= 0.
Interval PairedRatioInterval(const std::vector<double>& a, const std::vector<double>& b);
// Ratio of two proportions (y1/n1) / (y2/n2) with its 95 % interval by MOVER on the log scale
// from the two Wilson intervals. It stays valid at zero counts: y1 = 0 gives a lower limit of 0,
// y2 = 0 an infinite upper limit (and no estimate). Counts may be fractional, so that
// DecisiveSampleByScaling can scale them.
Interval RiskRatioInterval(double y1, double n1, double y2, double n2);
// Ratio of two Poisson rates (y1/e1) / (y2/e2) with its 95 % interval from the conditional
// binomial: given y1 + y2 events, y1 ~ Binomial(y1 + y2, R e1 / (R e1 + e2)); the Wilson
// interval of that proportion maps to R. y1 = 0 gives a lower limit of 0.
Interval RateRatioInterval(double y1, double e1, double y2, double e2);

// The thesis's words as ranges of a ratio (b / a).
inline const ClaimRange kLowerRatio{-std::numeric_limits<double>::infinity(), 1.0};
inline const ClaimRange kHigherRatio{1.0, std::numeric_limits<double>::infinity()};
inline const ClaimRange kSlightlyHigherRatio{1.0, 1.15};  // "slightly": up, by under 15 %
inline const ClaimRange kMarkedlyHigherRatio{1.5, std::numeric_limits<double>::infinity()};
inline const ClaimRange kAboutAQuarter{0.1, 0.45};  // excludes 1 by construction
// "every aspect": holds when every part holds, does not hold when one does not, else
// inconclusive; the sample is the smallest of the parts', the decisive sample the largest.
ClaimCheck EveryAspect(const std::string& claim, const std::vector<ClaimCheck>& parts);

}  // namespace riskplan::experiments
