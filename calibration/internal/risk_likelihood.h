// The likelihood of the hazard models as a Ceres problem: the rows with free parameters, the
// log-normal priors of model "planner", the starting point and the bounded minimisation.
#pragma once

#include <ceres/ceres.h>

#include <vector>

#include "riskplan/calibration/internal/risk_hazard.h"
#include "riskplan/calibration/risk_fit.h"

namespace riskplan::calibration::internal {

// One residual block of `num_terms` (1 or 2) scalar parameters; Ceres owns the result.
template <class Functor>
ceres::CostFunction* MakeCost(Functor f, int num_terms) {
  if (num_terms == 1) return new ceres::AutoDiffCostFunction<Functor, 1, 1>(new Functor(f));
  return new ceres::AutoDiffCostFunction<Functor, 1, 1, 1>(new Functor(f));
}

// Adds `cost` over the row's parameters in *theta.
void AddBlocks(ceres::Problem* problem, ceres::CostFunction* cost, const RowHazard& row,
               std::vector<double>* theta);

// The rows with free parameters, and the constant part of the NLL from the others.
struct FitData {
  Layout layout;
  std::vector<RowHazard> free_rows;
  double constant_nll = 0.0;
  std::vector<bool> identifiable;  // by parameter: some row's hazard depends on it
  double prior_log_sd = 0.0;
};

// Parameter p has a log-normal prior and enters some row.
bool HasPrior(const FitData& d, std::size_t p);

// Minus the log density of the log-normal priors (up to a constant).
double PriorPenalty(const FitData& d, const std::vector<double>& theta);

void AddPriorBlocks(const FitData& d, ceres::Problem* problem, std::vector<double>* theta);

// The objective: data NLL plus the prior's penalty.
double TotalNll(const FitData& d, const std::vector<double>& theta);

// Minimises the NLL over the identifiable parameters not in `fixed` (which keep their values in
// *theta), within the bounds.
ceres::Solver::Summary Minimise(const FitData& d, const FitOptions& o,
                                const std::vector<bool>& fixed, std::vector<double>* theta);

bool Converged(const ceres::Solver::Summary& s);

// Starting point: per band the crash rate of its unknown cells read as a hazard, p_n from the
// crash rate of cells with a neighbourhood, s = 1; all strictly inside the bounds.
std::vector<double> InitialValues(const FitData& d);

}  // namespace riskplan::calibration::internal
