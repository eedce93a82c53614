// FitRiskModel: the options' check, the rows' hazards, the fit and its uncertainty, and the fitted
// model's predictions. The hazard models are in internal/risk_hazard.h, their likelihood and the
// solver in internal/risk_likelihood.h, the intervals in internal/risk_intervals.h, model
// "logistic" in internal/logistic_fit.h, and the reports in risk_fit_report.cc.
#include "riskplan/calibration/risk_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "riskplan/calibration/internal/logistic_fit.h"
#include "riskplan/calibration/internal/risk_hazard.h"
#include "riskplan/calibration/internal/risk_intervals.h"
#include "riskplan/calibration/internal/risk_likelihood.h"

namespace riskplan::calibration {
namespace {

using internal::Converged;
using internal::FitData;
using internal::Fmt;
using internal::InitialValues;
using internal::Layout;
using internal::MakeAnyRowHazard;
using internal::MakeLayout;
using internal::Minimise;
using internal::PriorPenalty;
using internal::RowHazard;
using internal::RowNll;
using internal::TotalNll;

FitSummary Fail(FitSummary s, FitStatus status, std::string message) {
  s.status = status;
  s.message = std::move(message);
  for (ParameterEstimate& p : s.parameters) {
    p.estimate = p.standard_error = p.lower_95 = p.upper_95 =
        std::numeric_limits<double>::quiet_NaN();
    p.status = ParameterStatus::kNotIdentifiable;
    p.interval_method.clear();
  }
  s.log_likelihood = s.aic = std::numeric_limits<double>::quiet_NaN();
  return s;
}

// Model "planner": the hand-set values' prediction for the parameter-dependent rows (FitSummary's
// hand_set_predicted_crashes and common_factor_upper_95), and a sentence on it for the message.
std::string HandSetEvidence(const FitData& d, const FitOptions& o, double informative_crashes,
                            FitSummary* s) {
  if (o.model != RiskFitModel::kPlanner || d.free_rows.empty()) return "";
  const Layout& l = d.layout;
  std::vector<double> theta0(l.names.size(), 1.0);
  theta0[static_cast<std::size_t>(l.neighbour)] = o.planner_form.neighbour_risk;
  double expected = 0.0, exposure = 0.0;
  for (const RowHazard& row : d.free_rows) {
    const double n = row.survived + row.crashed;
    const double r = row.Hazard(theta0);
    expected += n * -std::expm1(-r);
    exposure += n * (r - row.offset);
  }
  s->hand_set_predicted_crashes = expected;
  std::ostringstream out;
  out << "; the hand-set values predict " << std::setprecision(3) << expected << " crash(es) in "
      << "the cells whose risk depends on a parameter, where "
      << static_cast<std::int64_t>(informative_crashes) << " happened";
  if (informative_crashes == 0.0 && exposure > 0.0) {
    s->common_factor_upper_95 = std::log(20.0) / exposure;
    out << " (P(none) = " << std::setprecision(2) << std::exp(-exposure)
        << " under them); a common factor on p_n and the band factors is at most "
        << std::setprecision(3) << s->common_factor_upper_95
        << " (one-sided 95 %), but no single parameter is estimated";
  }
  return out.str();
}

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

bool FitOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (band_min_altitude_in_meters.empty()) {
    msg << "band_min_altitude_in_meters is empty; need at least one band";
  } else if (!(max_hazard > 0.0 && std::isfinite(max_hazard))) {
    msg << "max_hazard = " << max_hazard << " must be finite and > 0";
  } else if (!(max_occupancy_scale > 0.0 && std::isfinite(max_occupancy_scale))) {
    msg << "max_occupancy_scale = " << max_occupancy_scale << " must be finite and > 0";
  } else if (!(max_logistic_intercept > 0.0 && std::isfinite(max_logistic_intercept))) {
    msg << "max_logistic_intercept = " << max_logistic_intercept << " must be finite and > 0";
  } else if (!(max_logistic_slope > 0.0 && std::isfinite(max_logistic_slope))) {
    msg << "max_logistic_slope = " << max_logistic_slope << " must be finite and > 0";
  } else if (max_num_iterations < 1) {
    msg << "max_num_iterations = " << max_num_iterations << " must be >= 1";
  } else if (!(function_tolerance >= 0.0) || !(gradient_tolerance >= 0.0) ||
             !(parameter_tolerance >= 0.0)) {
    msg << "function/gradient/parameter_tolerance must be >= 0 (got " << function_tolerance << ", "
        << gradient_tolerance << ", " << parameter_tolerance << ")";
  } else if (!(at_bound_tolerance >= 0.0)) {
    msg << "at_bound_tolerance = " << at_bound_tolerance << " must be >= 0";
  } else if (num_threads < 1) {
    msg << "num_threads = " << num_threads << " must be >= 1";
  } else if (!(prior_log_sd >= 0.0 && std::isfinite(prior_log_sd))) {
    msg << "prior_log_sd = " << prior_log_sd << " must be finite and >= 0";
  } else if (min_crashes < 1) {
    msg << "min_crashes = " << min_crashes << " must be >= 1";
  } else if (!(planner_cell_size_in_meters > 0.0 && std::isfinite(planner_cell_size_in_meters))) {
    msg << "planner_cell_size_in_meters = " << planner_cell_size_in_meters
        << " must be finite and > 0";
  } else {
    for (std::size_t i = 0; i < band_min_altitude_in_meters.size(); ++i) {
      const double e = band_min_altitude_in_meters[i];
      if (!std::isfinite(e) || (i > 0 && !(e > band_min_altitude_in_meters[i - 1]))) {
        msg << "band_min_altitude_in_meters[" << i << "] = " << e
            << " must be finite and increasing";
        break;
      }
    }
  }
  std::string form_error;
  if (msg.str().empty() && model == RiskFitModel::kPlanner && !planner_form.IsValid(&form_error)) {
    msg << "planner_form: " << form_error;
  }
  if (msg.str().empty()) return true;
  if (error) *error = msg.str();
  return false;
}

FitSummary FitRiskModel(const std::vector<TraversalRecord>& records, const FitOptions& options) {
  std::vector<AggregatedRow> rows;
  std::string error;
  if (!options.IsValid(&error)) {
    FitSummary s;
    s.options = options;
    return Fail(s, FitStatus::kInvalidOptions, "invalid fit options: " + error);
  }
  if (!AggregateRecords(records, AggregationEdges(options), &rows, &error)) {
    FitSummary s;
    s.options = options;
    return Fail(s, FitStatus::kInvalidRecords, "invalid records: " + error);
  }
  return FitRiskModel(rows, options);
}

FitSummary FitRiskModel(const std::vector<AggregatedRow>& rows, const FitOptions& options) {
  const auto start = Clock::now();
  FitSummary s;
  s.options = options;
  std::string error;
  if (!options.IsValid(&error)) {
    return Fail(s, FitStatus::kInvalidOptions, "invalid fit options: " + error);
  }
  if (options.model == RiskFitModel::kLogistic) return internal::FitLogisticModel(rows, options);

  FitData d;
  d.layout = MakeLayout(options);
  const Layout& l = d.layout;
  const std::size_t num_params = l.names.size();
  d.identifiable.assign(num_params, false);
  s.parameters.resize(num_params);
  for (std::size_t p = 0; p < num_params; ++p) s.parameters[p].name = l.names[p];

  d.prior_log_sd = options.prior_log_sd;
  const std::vector<double> fine = AggregationEdges(options);
  const int num_bands = static_cast<int>(fine.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const AggregatedRow& row = rows[i];
    std::ostringstream msg;
    if (!std::isfinite(row.occupancy) || row.occupancy < 0.0 || row.occupancy > 1.0) {
      msg << "row " << i << ": occupancy = " << row.occupancy << " is not in [0, 1]";
    } else if (!std::isfinite(row.neighbourhood) || row.neighbourhood < 0.0) {
      msg << "row " << i << ": neighbourhood = " << row.neighbourhood << " must be finite and >= 0";
    } else if (row.band < 0 || row.band >= num_bands) {
      msg << "row " << i << ": band = " << row.band << " is not in [0, " << num_bands << ")";
    } else if (row.survived < 0 || row.crashed < 0) {
      msg << "row " << i << ": negative counts (" << row.survived << ", " << row.crashed << ")";
    }
    if (!msg.str().empty()) return Fail(s, FitStatus::kInvalidRecords, msg.str());

    ++s.rows;
    s.traversals += row.traversals();
    s.crashes += row.crashed;
    RowHazard h = MakeAnyRowHazard(options, l, fine, row);
    if (h.num_terms == 0) {
      // Hazard independent of the parameters: a constant of the likelihood, or (r = 0 and a
      // crash) an observation the model cannot explain.
      if (h.offset <= 0.0) {
        s.unexplainable_crashes += row.crashed;
      } else {
        d.constant_nll += RowNll(h, h.offset);
      }
      continue;
    }
    if (row.traversals() > 0) {
      for (int k = 0; k < h.num_terms; ++k) d.identifiable[h.param[k]] = true;
      d.free_rows.push_back(h);
    }
  }
  if (s.traversals == 0) return Fail(s, FitStatus::kNoRecords, "no records to fit");
  double informative_crashes = 0.0;  // in rows whose hazard depends on a parameter
  for (const RowHazard& row : d.free_rows) informative_crashes += row.crashed;
  const std::string evidence = HandSetEvidence(d, options, informative_crashes, &s);
  if (s.crashes - s.unexplainable_crashes == 0) {
    return Fail(s, FitStatus::kNoCrashes,
                "no crash in " + std::to_string(s.traversals) +
                    " traversals: the hazards are not identifiable (only upper limits are)" +
                    evidence);
  }
  if (informative_crashes < options.min_crashes) {
    return Fail(s, FitStatus::kTooFewCrashes,
                std::to_string(static_cast<std::int64_t>(informative_crashes)) +
                    " crash(es) in cells whose risk depends on a parameter, fewer than "
                    "min_crashes = " +
                    std::to_string(options.min_crashes) + ": too few crashes to estimate" +
                    evidence);
  }
  if (s.unexplainable_crashes > 0) {
    s.message = std::to_string(s.unexplainable_crashes) +
                " unexplainable crash(es) in known cells with occupancy 0 and no neighbourhood: "
                "the model gives them hazard 0 for every parameter value; left out of the "
                "likelihood";
  }

  // Fit.
  std::vector<double> theta = InitialValues(d);
  std::vector<bool> none_fixed(num_params, false);
  ceres::Solver::Summary solver = Minimise(d, options, none_fixed, &theta);
  s.solver_brief_report = solver.BriefReport();
  s.solver_full_report = solver.FullReport();
  s.solver_iterations = static_cast<int>(solver.iterations.size());
  s.fit_time_in_seconds = SecondsSince(start);
  if (solver.termination_type == ceres::NO_CONVERGENCE) {
    return Fail(s, FitStatus::kNoConvergence,
                "the fit did not converge in " + std::to_string(options.max_num_iterations) +
                    " iterations (max_num_iterations): " + solver.message);
  }
  if (!Converged(solver)) {
    return Fail(s, FitStatus::kSolverFailure, "the solver failed: " + solver.message);
  }
  const double nll_min = TotalNll(d, theta);
  if (!std::isfinite(nll_min)) {
    return Fail(s, FitStatus::kSolverFailure, "non-finite log-likelihood at the solution");
  }

  s.status = FitStatus::kConverged;
  s.log_prior = -PriorPenalty(d, theta);
  s.log_likelihood = -(nll_min + s.log_prior);
  for (std::size_t p = 0; p < num_params; ++p) {
    ParameterEstimate& e = s.parameters[p];
    if (!d.identifiable[p]) {
      e.status = ParameterStatus::kNotIdentifiable;
      if (static_cast<int>(p) == l.scale) {
        e.note = "no traversal of a known cell with occupancy > 0";
      } else if (static_cast<int>(p) == l.risk) {
        e.note = "no traversal whose risk does not depend on the other parameters";
      } else if (static_cast<int>(p) == l.neighbour) {
        e.note = "no traversal with a neighbourhood sum > 0";
      } else {
        e.note = "no traversal of an unknown cell in this band (never flown blind there)";
      }
      continue;
    }
    ++s.num_fitted_parameters;
    e.estimate = theta[p];
    const bool at_upper = theta[p] >= l.upper[p] * (1.0 - 1e-9) - options.at_bound_tolerance;
    if (at_upper) {
      // The likelihood still rises at the bound: the crashes do not bound this parameter.
      return Fail(s, FitStatus::kTooFewCrashes,
                  l.names[p] + " ends at its upper bound " + Fmt(l.upper[p]) + ": the " +
                      std::to_string(static_cast<std::int64_t>(informative_crashes)) +
                      " crash(es) do not bound it, too few crashes to estimate it");
    }
    e.status = theta[p] <= l.lower[p] + options.at_bound_tolerance ? ParameterStatus::kAtBound
                                                                   : ParameterStatus::kEstimated;
    if (e.status == ParameterStatus::kAtBound && static_cast<int>(p) == l.risk) {
      // p_n = q / s and m_b = c_b / s are then unbounded: nothing the planner could fly.
      return Fail(s, FitStatus::kTooFewCrashes,
                  "risk_scale ends at its lower bound: no crash in the cells that identify it "
                  "(obstacle, ground and seen-free cells of fixed risk), too few crashes to "
                  "estimate it");
    }
    if (e.status == ParameterStatus::kAtBound) {
      e.estimate = l.lower[p];
      e.note = "at the lower bound " + Fmt(l.lower[p]);
    }
  }
  for (std::size_t p = 0; p < num_params; ++p) {
    if (s.parameters[p].status == ParameterStatus::kAtBound) theta[p] = l.lower[p];
  }
  s.aic = 2.0 * s.num_fitted_parameters - 2.0 * s.log_likelihood;
  if (!options.compute_uncertainty) return s;

  const auto uncertainty_start = Clock::now();
  internal::ComputeWaldIntervals(d, options, theta, &s);
  internal::ComputeProfileIntervals(d, options, theta, nll_min, &s);
  s.uncertainty_time_in_seconds = SecondsSince(uncertainty_start);
  return s;
}

const ParameterEstimate* FitSummary::Find(const std::string& name) const {
  for (const ParameterEstimate& p : parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

double FitSummary::Value(const std::string& name, double fallback) const {
  const ParameterEstimate* p = Find(name);
  if (p == nullptr || p->status == ParameterStatus::kNotIdentifiable) return fallback;
  return p->estimate;
}

double PredictedHazard(const FitSummary& fit, const AggregatedRow& row) {
  if (fit.options.model == RiskFitModel::kLogistic) {
    return -std::log1p(-internal::LogisticCrashProbability(fit, row));
  }
  const Layout l = MakeLayout(fit.options);
  const bool planner = fit.options.model == RiskFitModel::kPlanner;
  std::vector<double> theta(l.names.size(), 0.0);
  for (std::size_t p = 0; p < theta.size(); ++p) {
    double hand_set = 0.0;
    if (planner)
      hand_set = static_cast<int>(p) == l.neighbour ? fit.options.planner_form.neighbour_risk : 1.0;
    if (static_cast<int>(p) == l.scale) hand_set = 1.0;
    theta[p] = fit.Value(l.names[p], hand_set);
  }
  const RowHazard h = MakeAnyRowHazard(fit.options, l, AggregationEdges(fit.options), row);
  return h.Hazard(theta);
}

double PredictedCrashProbability(const FitSummary& fit, const AggregatedRow& row) {
  if (fit.options.model == RiskFitModel::kLogistic) {
    return internal::LogisticCrashProbability(fit, row);
  }
  return -std::expm1(-PredictedHazard(fit, row));
}

}  // namespace riskplan::calibration
