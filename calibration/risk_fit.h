// Maximum-likelihood fit of the planner's risk model (thesis ch. 5.1.3, planners/risk_model.h) to
// traversal records (calibration/records.h), with Ceres.
//
// Model "default" reads the planner's cell risk as a per-traversal hazard:
//   r = occ + p_n * neighbourhood                    for a known cell,
//   r =       p_n * neighbourhood + p_prior(band)    for an unknown cell,
//   P(crash in the cell) = h(r) = 1 - exp(-r)        (thesis eq. 3.26: 1 - exp(-R_E)).
// Model "scaled" adds a free factor s on the occupancy term (r = s * occ + ...; "default" has
// s = 1): it tests whether the map's occupancy probabilities are calibrated as crash hazards.
// Model "logistic" (calibration/internal/logistic_fit.h) is a logistic regression of the crash
// probability on the same features (intercepts for known cells and per band, slopes on occupancy
// and neighbourhood): a different link, for the comparison by log-likelihood and AIC only (the
// planner cannot use it).
//
// Negative log-likelihood of an aggregated row with n_s survivals and n_c crashes:
//   nll(r) = n_s * r - n_c * log(1 - exp(-r)),
// summed over rows. The hazard is linear in the parameters, so every row depends on at most two of
// them. Every parameter is bounded (hazards in [0, max_hazard], s in [0, max_occupancy_scale]) and
// the fit uses Ceres' trust-region (Levenberg-Marquardt) minimizer, which is the one that honours
// bounds (design.md section 5). The residual of a row is its signed deviance residual
//   d = sign(n_c - n h) * sqrt(2 * (nll(r) - nll_saturated)),
// whose sum of squares is 2 * (NLL - constant): the same minimiser, and residuals that are small
// near a good fit, so Gauss-Newton steps are close to Newton (as in IRLS).
//
// Uncertainty (design.md section 5; README.md "Intervals"):
// - a parameter estimated in the interior gets a standard error from ceres::Covariance on a second
//   problem of Pearson residuals (n_c - n h(theta)) / sqrt(n h0 (1 - h0)), h0 = h(theta_hat) held
//   fixed: its J^T J is exactly the binomial Fisher information sum n h'^2 / (h (1 - h)), and its
//   95% interval is estimate +- 1.96 SE (clipped at the lower bound). Covariance on the deviance
//   residuals themselves overstates the errors.
// - a parameter at its lower bound 0 gets the profile-likelihood interval [0, u] with
//   2 * (NLL_profile(u) - NLL_min) = 3.841 (chi-square, 1 dof, 0.95), the other parameters
//   re-optimised at every trial u; so does an interior estimate whose Wald interval would reach
//   the bound (estimate < 1.96 SE), where the normal approximation is poor (its SE is kept).
// - a parameter with no exposure in the data (a band with no unknown-cell traversals, no
//   neighbourhood exposure, no occupancy exposure for s) is reported not identifiable, not set.
// No crash at all makes every hazard unidentifiable: status kNoCrashes, no estimate.
//
// Model "planner" is the planner's own risk form, the preset it flies (FitOptions::planner_form,
// reference by default, planners/risk_model.h): for a record in layer z, with e the preset's
// explore penalty, prior0(z') the hand-set per-metre prior at the altitude the preset reads
// (z' = z + prior_layer_shift) and S the neighbourhood sum the map logged (sum of own(n) over
// N(c)):
//   unknown cell      r = m_b * e * prior0(z') + p_n * S
//   seen-free cell    r = m_b * e * post(p; prior0(z')) + p_n * S   (post: the preset's posterior)
//   the ground layer  r = 1 + p_n * S
//   obstacle (p > 0.5) r = 1: the obstacle floor, a hard rule the fit never changes
// The parameters are p_n and one factor m_b per band (bands on the prior's altitude z'), which
// multiplies the hand-set value of every metre in the band; the planner uses them as they are
// (ToRiskModelOptions: p_n, and prior(z') = m_b * prior0(z')). The explore penalty multiplies the
// prior in every term, so only their product is identifiable; the fit carries it in m_b and keeps
// the preset's penalty. Approximations (README.md): the neighbours' terms S are held at their
// logged values, and post() is linearised in m_b around the hand-set prior.
// FitOptions::prior_log_sd > 0 adds a log-normal prior (in the likelihood: a MAP fit) around the
// hand-set values, p_n around planner_form.neighbour_risk and every m_b around 1, so that a band
// flown blind a few times without a crash stays near its hand-set value instead of going to 0.
// FitOptions::fit_risk_scale (model "planner") adds the preset's risk scale s
// (RiskModelOptions::risk_scale): the crash hazard of a traversal is s times the planner's risk,
// obstacle and ground cells included (their risk 1, the floor, becomes hazard s). It is fitted as
// s and the products q = s * p_n and c_b = s * m_b, in which every row's hazard stays linear with
// at most two terms; the parameters named neighbour_risk and prior_scale[b] are then q and c_b
// (hazards per unit of the planner's terms), and ToRiskModelOptions gives the planner
// p_n = q / s, m_b = c_b / s and risk_scale = s. The log-normal prior acts on p_n = q / s and
// m_b = c_b / s around their hand-set values; s has none (s = 1, risk read as the hazard, is no
// belief but the absence of a calibration). A risk_scale at its lower bound (no crash in the
// cells that identify it) gives kTooFewCrashes.
// A parameter that ends at its upper bound is not bounded by the data: the fit reports
// kTooFewCrashes and no estimate (as it does with fewer than min_crashes crashes).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/core/enum_names.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan::calibration {

enum class RiskFitModel { kDefault, kScaled, kLogistic, kPlanner };

enum class FitStatus {
  kConverged,  // an estimate exists (parameters may still be at-bound / not identifiable)
  kInvalidOptions,
  kInvalidRecords,  // NaN or out-of-range features
  kNoRecords,
  kNoCrashes,      // nothing to learn a hazard from
  kTooFewCrashes,  // fewer than min_crashes, or a parameter the crashes do not bound (at its upper
                   // bound)
  kNoConvergence,  // iteration limit reached before a convergence criterion
  kSolverFailure,
};

enum class ParameterStatus { kEstimated, kAtBound, kNotIdentifiable };

}  // namespace riskplan::calibration

namespace riskplan {
template <>
struct EnumNames<calibration::RiskFitModel> {
  static constexpr std::array<std::pair<calibration::RiskFitModel, std::string_view>, 4> kNames{
      {{calibration::RiskFitModel::kDefault, "default"},
       {calibration::RiskFitModel::kScaled, "scaled"},
       {calibration::RiskFitModel::kLogistic, "logistic"},
       {calibration::RiskFitModel::kPlanner, "planner"}}};
};
template <>
struct EnumNames<calibration::FitStatus> {
  static constexpr std::array<std::pair<calibration::FitStatus, std::string_view>, 8> kNames{
      {{calibration::FitStatus::kConverged, "converged"},
       {calibration::FitStatus::kTooFewCrashes, "too-few-crashes"},
       {calibration::FitStatus::kInvalidOptions, "invalid-options"},
       {calibration::FitStatus::kInvalidRecords, "invalid-records"},
       {calibration::FitStatus::kNoRecords, "no-records"},
       {calibration::FitStatus::kNoCrashes, "no-crashes"},
       {calibration::FitStatus::kNoConvergence, "no-convergence"},
       {calibration::FitStatus::kSolverFailure, "solver-failure"}}};
};
template <>
struct EnumNames<calibration::ParameterStatus> {
  static constexpr std::array<std::pair<calibration::ParameterStatus, std::string_view>, 3> kNames{
      {{calibration::ParameterStatus::kEstimated, "estimated"},
       {calibration::ParameterStatus::kAtBound, "at-bound"},
       {calibration::ParameterStatus::kNotIdentifiable, "not-identifiable"}}};
};
}  // namespace riskplan

namespace riskplan::calibration {

// z and chi-square quantiles of the 95% intervals.
inline constexpr double kNormalQuantile975 = 1.959963984540054;
inline constexpr double kChiSquare1Quantile95 = 3.841458820694124;

struct FitOptions {
  RiskFitModel model = RiskFitModel::kDefault;
  // Lower edges of the height-prior bands, metres above the grid origin, increasing (HeightPrior
  // semantics). Default: the thesis's fig. 5.1 bands (below 10 m, from 10 m).
  std::vector<double> band_min_altitude_in_meters{0.0, 10.0};
  // Upper bound of p_n and of every p_prior (per-traversal hazard; h(20) = 1 - 2e-9).
  double max_hazard = 20.0;
  // Upper bound of the occupancy scale s of model "scaled".
  double max_occupancy_scale = 100.0;
  // Bounds of model "logistic": intercepts in [-max, max] (log-odds; sigmoid(-40) = 4e-18),
  // slopes on occupancy and neighbourhood in [-max, max] (per unit of the feature).
  double max_logistic_intercept = 40.0;
  double max_logistic_slope = 1000.0;
  // Model "planner": the risk preset the planner flies, whose p_n and per-metre height prior are
  // the hand-set values (file comment); its planning cells are planner_cell_size_in_meters high.
  RiskModelOptions planner_form = RiskModelOptions::Reference();
  double planner_cell_size_in_meters = 1.0;
  // Model "planner": standard deviation of the log-normal prior on every parameter around its
  // hand-set value (log units; 1 puts 95% of the prior within a factor 7 of it); 0: none (MLE).
  double prior_log_sd = 0.0;
  // Model "planner": fit the risk scale s too (file comment); off: s = 1, as the preset flies.
  bool fit_risk_scale = false;
  // Fewer explainable crashes than this: kTooFewCrashes, no estimate.
  int min_crashes = 1;
  // Ceres trust-region limits and tolerances (Solver::Options of the same names).
  int max_num_iterations = 200;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  // A parameter whose estimate is within this (absolute) of its lower bound 0 is at-bound.
  double at_bound_tolerance = 1e-7;
  // Standard errors, intervals and profiles; off gives point estimates only.
  bool compute_uncertainty = true;
  // Threads for Ceres' residual and Jacobian evaluation.
  int num_threads = 1;

  bool IsValid(std::string* error) const;
};

struct ParameterEstimate {
  std::string name;  // "occupancy_scale", "risk_scale", "neighbour_risk", "height_prior[i]"
  ParameterStatus status = ParameterStatus::kNotIdentifiable;
  double estimate = std::numeric_limits<double>::quiet_NaN();
  double standard_error = std::numeric_limits<double>::quiet_NaN();  // interior estimates only
  double lower_95 = std::numeric_limits<double>::quiet_NaN();
  double upper_95 = std::numeric_limits<double>::quiet_NaN();
  std::string interval_method;  // "wald-pearson", "profile-likelihood" or "" (none)
  std::string note;             // why not identifiable, or what limited an interval
};

struct FitSummary {
  FitStatus status = FitStatus::kNoRecords;
  std::string message;  // the cause, for anything but kConverged; warnings otherwise
  FitOptions options;

  // Parameters in this order: occupancy_scale (model "scaled" only), risk_scale (model "planner"
  // with fit_risk_scale only), neighbour_risk,
  // height_prior[0 .. bands - 1]; for model "logistic": known_intercept, occupancy_slope,
  // neighbour_slope, band_intercept[0 .. bands - 1].
  std::vector<ParameterEstimate> parameters;
  double log_likelihood = std::numeric_limits<double>::quiet_NaN();  // sum of binomial log-lik.
  // With a prior (prior_log_sd > 0): its log density at the estimate (up to a constant); the fit
  // maximises log_likelihood + log_prior.
  double log_prior = 0.0;
  int num_fitted_parameters = 0;  // identifiable ones (estimated or at-bound)
  double aic = std::numeric_limits<double>::quiet_NaN();  // 2 k - 2 log L

  std::int64_t rows = 0;  // aggregated rows
  std::int64_t traversals = 0;
  std::int64_t crashes = 0;
  // Crashes in cells whose hazard is 0 for every parameter value (known, occupancy 0, empty
  // neighbourhood): the model cannot explain them; they are left out of the likelihood and
  // reported here.
  std::int64_t unexplainable_crashes = 0;
  // Model "planner", what the hand-set values (planner_form's p_n, every band factor 1) say about
  // the cells whose risk depends on a parameter: the crashes they predict there (sum of n h), and,
  // with no crash there, the 95 % upper limit of a common factor k on all the parameters, from
  // P(no crash | k) = exp(-k H) = 0.05 with H the hand-set parameter-dependent hazard summed over
  // those traversals: k = ln 20 / H. k < 1 says the hand-set hazards are too high; no parameter
  // is estimated from it (status kNoCrashes or kTooFewCrashes). NaN otherwise.
  double hand_set_predicted_crashes = std::numeric_limits<double>::quiet_NaN();
  double common_factor_upper_95 = std::numeric_limits<double>::quiet_NaN();

  std::string solver_brief_report;  // ceres::Solver::Summary::BriefReport() of the fit
  std::string solver_full_report;
  int solver_iterations = 0;
  int profile_solves = 0;
  double fit_time_in_seconds = 0.0;
  double uncertainty_time_in_seconds = 0.0;

  bool HasEstimate() const { return status == FitStatus::kConverged; }
  const ParameterEstimate* Find(const std::string& name) const;
  // The fitted value of a parameter; the model's fixed value (s = 1 for "default") if absent.
  double Value(const std::string& name, double fallback) const;

  std::string BriefReport() const;
  // Status, counts, solver report and the table of estimates with intervals.
  std::string FullReport() const;
};

// Fits `options.model` to aggregated rows (AggregateRecords with the same band edges).
FitSummary FitRiskModel(const std::vector<AggregatedRow>& rows, const FitOptions& options);
// Validates and aggregates records, then fits.
FitSummary FitRiskModel(const std::vector<TraversalRecord>& records, const FitOptions& options);

// The band edges the model's rows must be aggregated with: the fit's bands, and for model
// "planner" also every planning layer (the hand-set prior and the posterior vary by metre).
std::vector<double> AggregationEdges(const FitOptions& options);
// The fit's band of a row aggregated with AggregationEdges(options) (model "planner": the band of
// the altitude its prior is read at).
int FitBandOfRow(const FitOptions& options, const AggregatedRow& row);

// The model's hazard r and crash probability 1 - exp(-r) of a row (aggregated with
// AggregationEdges) under a fit with an estimate. Unidentifiable parameters count as 0, for model
// "planner" as their hand-set values (what the planner keeps).
double PredictedHazard(const FitSummary& fit, const AggregatedRow& row);
double PredictedCrashProbability(const FitSummary& fit, const AggregatedRow& row);

// The planner's options with the fitted p_n and height prior (models default, scaled and planner;
// false for logistic, which has no planner form); parameters that are not identifiable keep the
// value `fallback` gives them (its p_n; its prior at every altitude of the band, metre by metre),
// and `notes` (optional) gets one line per such substitution. Model "planner" multiplies
// `fallback`'s prior by each band's factor. False without an estimate.
bool ToRiskModelOptions(const FitSummary& fit, const RiskModelOptions& fallback,
                        RiskModelOptions* out, std::vector<std::string>* notes, std::string* error);

// Predicted vs observed crashes by altitude band and by decile of predicted crash probability
// (deciles of traversals; a row is never split, so deciles are approximate with few rows).
struct CalibrationBin {
  std::string label;
  std::int64_t traversals = 0;
  std::int64_t observed_crashes = 0;
  double predicted_crashes = 0.0;  // sum of n * h
  double mean_predicted_probability() const {
    return traversals > 0 ? predicted_crashes / traversals : 0.0;
  }
  double observed_rate() const {
    return traversals > 0 ? static_cast<double>(observed_crashes) / traversals : 0.0;
  }
};
struct CalibrationTable {
  std::vector<CalibrationBin> by_band;    // unknown cells per band, then "known" cells
  std::vector<CalibrationBin> by_decile;  // of predicted crash probability, low to high
  std::string ToString() const;
};
CalibrationTable ComputeCalibrationTable(const FitSummary& fit,
                                         const std::vector<AggregatedRow>& rows);

// A table comparing fits of different models on the same data: parameters, log-likelihood, AIC,
// and which has the lowest AIC.
std::string ModelComparisonReport(const std::vector<FitSummary>& fits);

}  // namespace riskplan::calibration
