// Model "logistic" of calibration/risk_fit.h, in its own file (risk_fit.cc dispatches here).
//
// The crash probability of a traversal is a logistic regression on the planner's features:
//   eta = b_known + b_occ * occ + b_n * neighbourhood        for a known cell,
//   eta = b_band[band]          + b_n * neighbourhood        for an unknown cell,
//   P(crash in the cell) = 1 / (1 + exp(-eta)).
// It is the usual alternative to the hazard reading when the features need not add up to a
// hazard: the intercepts free the baseline of known cells (the default model forces occupancy to
// be the hazard), the slopes let the odds grow multiplicatively with occupancy and neighbourhood.
// The planner has no such form, so the model is fitted for the comparison (log-likelihood, AIC)
// only; ToRiskModelOptions refuses it.
//
// Parameters (in this order): known_intercept, occupancy_slope, neighbour_slope,
// band_intercept[0 .. bands - 1]. Bounds: intercepts in [-max_logistic_intercept,
// +max_logistic_intercept], slopes in [-max_logistic_slope, +max_logistic_slope]. A group without
// crashes drives its intercept to the lower bound (the MLE is -infinity): such a parameter is
// at-bound and gets a one-sided profile-likelihood interval. Interior estimates get Wald intervals
// from the inverse of the exact Fisher information sum n p (1 - p) x x^T (computed directly: for
// the logistic link it is the observed information too).
#pragma once

#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/calibration/risk_fit.h"

namespace riskplan::calibration::internal {

// Fits model "logistic" (options.model must be kLogistic; options already validated).
FitSummary FitLogisticModel(const std::vector<AggregatedRow>& rows, const FitOptions& options);

// The fitted crash probability of a row (parameters not identifiable count as 0).
double LogisticCrashProbability(const FitSummary& fit, const AggregatedRow& row);

}  // namespace riskplan::calibration::internal
