// The path cost F(P) = F_d + F_s + lambda * R_E of the thesis (eq. 5.1, 5.3, 3.13), the
// probability and exponential objectives it compares against (eq. 3.3, 3.10), and the per-path
// breakdown every search reports.
//
// Distance of one move (dx, dy, dz cells) in cost units: the weighted Euclidean norm
//   d = resolution * sqrt((c_h * |horizontal|)^2 + (c_v * |dz|)^2),  c_v = c_u up, c_d down.
// It is c_h * length for horizontal moves and c_u (c_d) * length for vertical ones (eq. 5.1), and
// with unit costs every move costs its Euclidean length (1, sqrt 2, sqrt 3), as the MovingAI
// benchmarks assume. A move that is both horizontal and vertical (18/26-connectivity) is priced as
// that norm; its horizontal and vertical metres are reported separately in the breakdown.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "riskplan/core/enum_names.h"
#include "riskplan/planners/moves.h"

namespace riskplan {

enum class Objective {
  kExpectedRisk,  // eq. 3.13 + 5.1 + 5.3: distance + turns + lambda * sum r(e)
  kSafest,        // eq. 3.3: sum -log(1 - r(e)); distance and turns ignored
  kExponential,   // eq. 3.11: sum (l(e) - log_C(1 - r(e))), the counter-example of ch. 3.3.1
};
template <>
struct EnumNames<Objective> {
  static constexpr std::array<std::pair<Objective, std::string_view>, 3> kNames{
      {{Objective::kExpectedRisk, "expected"},
       {Objective::kSafest, "safest"},
       {Objective::kExponential, "exponential"}}};
};

// f_s of eq. 5.3: the cost of one turn, set independently per angle (thesis ch. 3.5).
struct TurnCosts {
  double deg45 = 0.0;
  double deg90 = 0.0;
  double deg135 = 0.0;
  double deg180 = 0.0;
  // A change between horizontal and vertical motion. Up <-> down costs deg180.
  double vertical_switch = 0.0;

  // The thesis's default: quadratic in the angle, f(45) = factor, f(90) = 4 factor, ...;
  // the horizontal/vertical switch is a 90 degree turn.
  static TurnCosts Quadratic(double factor);
  double ByHorizontalSteps(int steps) const {
    switch (steps) {
      case 1:
        return deg45;
      case 2:
        return deg90;
      case 3:
        return deg135;
      case 4:
        return deg180;
      default:
        return 0.0;
    }
  }
  // Cost of turning from heading `from` to heading `to` (planners/moves.h); 0 from kAnyHeading.
  double Between(int from, int to) const;
};

// Whether a cell of risk `risk` is enterable under the ceiling: risk <= ceiling, compared at float
// precision because maps store cell risks as float. Compared in double, a cell whose risk is
// exactly the ceiling (the reference prior's 0.2 at 1-2 m under the ceiling 0.2) is stored as 0.2f,
// 3e-9 above the double 0.2, and would be silently closed.
inline bool WithinRiskCeiling(double risk, double ceiling) {
  return static_cast<float>(risk) <= static_cast<float>(ceiling);
}

struct CostModelOptions {
  double horizontal_cost_per_meter = 1.0;  // c_h
  double up_cost_per_meter = 1.0;          // c_u
  double down_cost_per_meter = 1.0;        // c_d
  // lambda: the cost of one expected failure, in cost units (eq. 3.13).
  double risk_weight = 0.0;
  // A cell whose risk exceeds this is never entered (the thesis's "window with 0.99 risk").
  double max_cell_risk = 0.5;
  TurnCosts turn;
  Objective objective = Objective::kExpectedRisk;
  // C of eq. 3.10, used by Objective::kExponential; > 1.
  double exponential_base = 2.0;

  // Unit distance costs, no risk, no turns: the MovingAI benchmark model.
  static CostModelOptions Distance();
  // PX4-Avoidance global_planner's effective defaults (docs/design.md section 3): up 5, down 1,
  // lambda 500, turns 20 k^2 for k steps of 45 degrees, switch 3, risk ceiling 0.2.
  static CostModelOptions Reference();

  bool IsValid(std::string* error) const;

  // Whether a cell of this risk may be entered: WithinRiskCeiling(risk, max_cell_risk).
  bool AllowsCellRisk(double risk) const { return WithinRiskCeiling(risk, max_cell_risk); }

  double VerticalCostPerMeter(int dz) const {
    return dz > 0 ? up_cost_per_meter : down_cost_per_meter;
  }
  // Distance cost of one move of `m` cells at `resolution` metres per cell (see file comment).
  double MoveDistanceCost(const Move& m, double resolution) const;
  // The risk part of an edge entering a cell of risk r, per the objective.
  double RiskCost(double r) const {
    switch (objective) {
      case Objective::kExpectedRisk:
        return risk_weight * r;
      case Objective::kSafest:
      case Objective::kExponential: {
        if (r >= 1.0) return std::numeric_limits<double>::infinity();
        const double nl = -std::log1p(-r);
        return objective == Objective::kSafest ? nl : nl / std::log(exponential_base);
      }
    }
    return 0.0;
  }
  bool UsesDistance() const { return objective != Objective::kSafest; }
  bool UsesTurns() const { return objective == Objective::kExpectedRisk; }
};

// Every component of a path's cost (thesis ch. 5.1). `total` is what the search minimised.
struct CostBreakdown {
  double horizontal_meters = 0.0;
  double up_meters = 0.0;
  double down_meters = 0.0;
  double distance_cost = 0.0;        // F_d (0 for the safest objective)
  double turn_cost = 0.0;            // F_s (only graphs that model headings)
  double expected_failures = 0.0;    // R_E = sum r(e), eq. 3.12
  double failure_probability = 0.0;  // R_P = 1 - prod (1 - r(e)), eq. 3.7
  double risk_cost = 0.0;            // the objective's risk part
  double total = 0.0;

  // Adds one edge: a move of `m` entering a cell of risk `r`, with turn cost `turn`.
  void AddEdge(const CostModelOptions& cost, const Move& m, double resolution, double r,
               double turn);
  std::string ToString() const;
};

}  // namespace riskplan
