// The probability objective R_P against the expectation R_E (thesis ch. 3.3.2, fig. 3.6, 3.7),
// for the `risk-bounds` experiment and its tests.
//
//   R_E(P) = sum r(e)                (eq. 3.12, what the planners minimise)
//   R_P(P) = 1 - prod (1 - r(e))     (eq. 3.7, the failure probability with independent edges)
//   1 - exp(-R_E) <= R_P <= R_E      (eq. 3.26; the lower bound is the limit of many tiny edges)
//
// Exhaustive minimisation of R_P on small grids: the vertices of an n x n grid, 4-connected, every
// edge with its own risk; all simple paths from corner (0, 0) to corner (n-1, n-1) are enumerated
// (12 for n = 3, 184 for n = 4, 8512 for n = 5), so the R_P optimum is exact even for the linear
// objective L + lambda * R_P, which the thesis notes is NP-hard in general.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace riskplan::experiments {

double ExpectedFailures(std::span<const double> risks);
// Computed as -expm1(sum log1p(-r)), accurate for tiny risks.
double FailureProbability(std::span<const double> risks);
// 1 - exp(-R_E), eq. 3.26.
double FailureProbabilityLowerBound(double expected_failures);

// An n x n grid of vertices; edge ids: horizontal (x, y)-(x+1, y) is y * (n - 1) + x, vertical
// (x, y)-(x, y+1) is n * (n - 1) + x * (n - 1) + y.
int GridEdgeCount(int n);
// Every simple path from (0, 0) to (n-1, n-1) as a list of edge ids, in depth-first order
// (moves tried +x, +y, -x, -y). n in [2, 5].
std::vector<std::vector<int>> CornerToCornerSimplePaths(int n);

enum class GridObjective { kRisk, kDistanceAndRisk };

// The paths chosen by minimising R_E and R_P (each exhaustively, first minimum on ties), under
// either the risk alone or F = L + lambda * R (every edge of length 1).
struct ObjectiveComparison {
  int expected_path = -1;     // index into the path list
  int probability_path = -1;  // likewise
  double expected_path_re = 0.0;
  double expected_path_rp = 0.0;
  double probability_path_rp = 0.0;
  // R_P(P_E) - R_P(P_P): >= 0 for the risk objective; either sign with distance.
  double probability_difference = 0.0;
  // F_P(P_E) - F_P(P_P) with F_P = [L +] lambda * R_P (lambda = 1 for the risk objective): what
  // minimising R_E costs in the probability objective; >= 0.
  double objective_regret = 0.0;
};
ObjectiveComparison CompareObjectives(const std::vector<std::vector<int>>& paths,
                                      std::span<const double> edge_risk, GridObjective objective,
                                      double lambda);

}  // namespace riskplan::experiments
