// The uncertainty of a converged fit of the hazard models: Wald intervals from the Fisher
// information (Pearson residuals at the optimum, the priors' curvature added), and
// profile-likelihood intervals where the Wald interval is poor (at or near the lower bound).
#pragma once

#include <vector>

#include "riskplan/calibration/internal/risk_likelihood.h"
#include "riskplan/calibration/risk_fit.h"

namespace riskplan::calibration::internal {

// Standard errors and Wald intervals of the fit's kEstimated parameters at the optimum `theta`
// (at-bound parameters held constant); a singular information makes them kNotIdentifiable.
void ComputeWaldIntervals(const FitData& d, const FitOptions& options,
                          const std::vector<double>& theta, FitSummary* fit);

// Profile-likelihood intervals for parameters at their lower bound and for interior estimates
// whose Wald interval reaches the bound; `nll_min` is TotalNll at `theta`.
void ComputeProfileIntervals(const FitData& d, const FitOptions& options,
                             const std::vector<double>& theta, double nll_min, FitSummary* fit);

}  // namespace riskplan::calibration::internal
