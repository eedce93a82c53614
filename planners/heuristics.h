// Heuristics of thesis ch. 5.2 for the grid graphs.
//
// * Distance (eq. 5.5 generalised): the exact free-space cost of the displacement under the
//   graph's move set and the weighted distance costs, computed as the optimum of the linear
//   programme  min sum_m cost(m) n_m  s.t.  sum_m n_m m = (a, b, c), n >= 0  through its dual:
//   max over the dual polytope's vertices w of w . (a, b, c). For 10-connectivity and unit costs
//   this is eq. 5.5 exactly (octile in the plane plus |dz|), for 26-connectivity it is the 3-D
//   octile distance. Admissible and consistent: it is a lower bound of every path's distance, and
//   a norm-like function of the displacement.
// * Smoothness (ch. 5.2.2): the cheapest set of turns that can rotate the heading onto the goal's
//   direction (k = ceil(angle / 45 deg) steps, priced by the cheapest turn combination, or by two
//   horizontal/vertical switches, which also change the heading), plus the horizontal/vertical
//   switch the goal's altitude forces. Admissible; consistency is checked by property tests.
// * Risk (eq. 5.8): lambda * (p_prior(u_z) * (h_d(u) - 1) + risk(t)), h_d in cells. NOT admissible:
//   a path through known free space has no risk at all.
// * Overestimation (eq. 5.9): alpha * h_d + h_s.
#pragma once

#include <array>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/moves.h"

namespace riskplan {

struct HeuristicOptions {
  double distance_weight = 1.0;  // alpha of eq. 5.9; 0 disables the distance term
  bool smoothness = true;        // only where the graph models headings
  bool risk = false;             // eq. 5.8, not admissible
};

// Free-space distance lower bound for one move set and cost model.
class DistanceBound {
 public:
  DistanceBound() = default;
  DistanceBound(const CostModelOptions& cost, Connectivity connectivity, double resolution);
  // Lower bound of the distance cost of a displacement of (dx, dy, dz) cells.
  double operator()(int dx, int dy, int dz) const;

 private:
  // Dual vertices for upward (index 0) and downward (index 1) displacements.
  std::array<std::vector<std::array<double, 3>>, 2> vertices_;
};

// Smoothness lower bound (see the file comment) for one turn-cost table.
class SmoothnessBound {
 public:
  SmoothnessBound() = default;
  explicit SmoothnessBound(const TurnCosts& turn);
  // Lower bound of the turn cost from heading `heading` (kAnyHeading allowed) at displacement
  // (dx, dy, dz) cells from the goal cell (goal - current).
  double operator()(int heading, int dx, int dy, int dz) const;

 private:
  std::array<double, 5> min_rotation_cost_{};  // cheapest turns summing to >= k steps
  double vertical_switch_ = 0.0;
  double reverse_ = 0.0;
};

// Eq. 5.5 in cells, unweighted: octile in the plane plus |dz|.
double OctileCells(int dx, int dy, int dz);

// The risk term of eq. 5.8, the one copy every graph's heuristic adds:
//   lambda * (p_prior(u_z) * (h_d(u) - 1) + risk(t)),  h_d in cells, 0 at the target cell.
// Active only when the options ask for it, the search runs forward and the objective prices risk
// (a backward search's heuristic has no risk term).
class RiskHeuristicTerm {
 public:
  RiskHeuristicTerm() = default;  // inactive
  // `target_risk`: the map's risk of the target cell.
  RiskHeuristicTerm(const CostModelOptions& cost, const HeuristicOptions& o, bool reverse,
                    double target_risk) {
    if (o.risk && !reverse && cost.objective == Objective::kExpectedRisk) {
      active_ = true;
      risk_weight_ = cost.risk_weight;
      target_ = cost.risk_weight * target_risk;
    }
  }
  bool active() const { return active_; }
  // lambda * p_prior: what a graph whose vertices share one altitude computes once.
  double WeightedPrior(double prior_risk) const { return risk_weight_ * prior_risk; }
  // The term for a vertex `cells` (h_d) cells from the target, with WeightedPrior(p_prior(u_z)).
  double operator()(double weighted_prior, double cells) const {
    return cells > 0.0 ? weighted_prior * (cells - 1.0) + target_ : 0.0;
  }

 private:
  bool active_ = false;
  double risk_weight_ = 0.0;
  double target_ = 0.0;
};

}  // namespace riskplan
