#include "riskplan/planners/cost_model.h"

#include <algorithm>
#include <sstream>

#include "riskplan/core/option_checks.h"

namespace riskplan {

TurnCosts TurnCosts::Quadratic(double factor) {
  return TurnCosts{factor, 4 * factor, 9 * factor, 16 * factor, 4 * factor};
}

double TurnCosts::Between(int from, int to) const {
  if (from == kAnyHeading || from == to) return 0.0;
  const bool vf = IsVerticalHeading(from);
  const bool vt = IsVerticalHeading(to);
  if (vf && vt) return deg180;  // up <-> down
  if (vf != vt) return vertical_switch;
  return ByHorizontalSteps(TurnSteps(from, to));
}

CostModelOptions CostModelOptions::Distance() { return CostModelOptions{}; }

CostModelOptions CostModelOptions::Reference() {
  CostModelOptions o;
  o.horizontal_cost_per_meter = 1.0;
  o.up_cost_per_meter = 5.0;
  o.down_cost_per_meter = 1.0;
  o.risk_weight = 500.0;
  o.max_cell_risk = 0.2;
  // smooth_factor k^2 for k steps of 45 degrees (20, 80, 180, 320), switch 3: the 2017 preset of
  // sim/strategy.h.
  o.turn = TurnCosts::Quadratic(20.0);
  o.turn.vertical_switch = 3.0;
  return o;
}

double CostModelOptions::MoveDistanceCost(const Move& m, double resolution) const {
  const double h = static_cast<double>(m.dx * m.dx + m.dy * m.dy);
  const double v = VerticalCostPerMeter(m.dz) * std::abs(m.dz);
  return resolution * std::sqrt(h * horizontal_cost_per_meter * horizontal_cost_per_meter + v * v);
}

bool CostModelOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  RequireNonNegative(msg, "horizontal_cost_per_meter", horizontal_cost_per_meter);
  RequireNonNegative(msg, "up_cost_per_meter", up_cost_per_meter);
  RequireNonNegative(msg, "down_cost_per_meter", down_cost_per_meter);
  RequireNonNegative(msg, "risk_weight", risk_weight);
  RequireNonNegative(msg, "max_cell_risk", max_cell_risk);
  RequireNonNegative(msg, "turn.deg45", turn.deg45);
  RequireNonNegative(msg, "turn.deg90", turn.deg90);
  RequireNonNegative(msg, "turn.deg135", turn.deg135);
  RequireNonNegative(msg, "turn.deg180", turn.deg180);
  RequireNonNegative(msg, "turn.vertical_switch", turn.vertical_switch);
  if (msg.str().empty() && objective == Objective::kExponential &&
      !(std::isfinite(exponential_base) && exponential_base > 1.0)) {
    msg << "exponential_base = " << exponential_base << " must be finite and > 1";
  }
  if (msg.str().empty() && objective != Objective::kSafest &&
      (horizontal_cost_per_meter == 0.0 || up_cost_per_meter == 0.0 ||
       down_cost_per_meter == 0.0)) {
    msg << "distance costs must be > 0 (got c_h = " << horizontal_cost_per_meter
        << ", c_u = " << up_cost_per_meter << ", c_d = " << down_cost_per_meter << ")";
  }
  return FinishOptionChecks(msg, error);
}

void CostBreakdown::AddEdge(const CostModelOptions& cost, const Move& m, double resolution,
                            double r, double turn) {
  const double hm = resolution * std::sqrt(static_cast<double>(m.dx * m.dx + m.dy * m.dy));
  const double vm = resolution * std::abs(m.dz);
  horizontal_meters += hm;
  if (m.dz > 0) up_meters += vm;
  if (m.dz < 0) down_meters += vm;
  const double d = cost.UsesDistance() ? cost.MoveDistanceCost(m, resolution) : 0.0;
  const double t = cost.UsesTurns() ? turn : 0.0;
  const double rc = cost.RiskCost(r);
  distance_cost += d;
  turn_cost += t;
  risk_cost += rc;
  expected_failures += r;
  failure_probability = 1.0 - (1.0 - failure_probability) * (1.0 - std::min(1.0, r));
  total += d + t + rc;
}

std::string CostBreakdown::ToString() const {
  std::ostringstream s;
  s << "total " << total << " = distance " << distance_cost << " + turns " << turn_cost
    << " + risk " << risk_cost << " (horizontal " << horizontal_meters << " m, up " << up_meters
    << " m, down " << down_meters << " m, R_E " << expected_failures << ", R_P "
    << failure_probability << ")";
  return s.str();
}

}  // namespace riskplan
