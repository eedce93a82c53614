#include "riskplan/calibration/risk_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <numeric>
#include <sstream>

#include "riskplan/calibration/internal/logistic_fit.h"

namespace riskplan::calibration {
namespace {

// ---------------------------------------------------------------------------------------------
// Parameter layout and the linear hazard of a row.

constexpr int kNoParam = -1;

struct Layout {
  int scale = kNoParam;  // model "scaled"
  int risk = kNoParam;   // model "planner" with fit_risk_scale: s
  int neighbour = kNoParam;
  std::vector<int> band;  // per band
  std::vector<std::string> names;
  std::vector<double> lower;
  std::vector<double> upper;
  // The hand-set value a log-normal prior is centred on (model "planner"); NaN: no prior.
  std::vector<double> center;
};

// Model "planner": what one fine band (a planning layer, AggregationEdges) contributes.
struct PlannerLayer {
  int fit_band = 0;     // band of the prior's altitude
  double prior0 = 0.0;  // hand-set prior read for the layer
  bool ground = false;  // the layer's centre is below the preset's ground clearance
};

PlannerLayer PlannerLayerOf(const FitOptions& o, const std::vector<double>& fine, int k) {
  const double cell = o.planner_cell_size_in_meters;
  const double lo = fine[static_cast<std::size_t>(k)];
  const double width = static_cast<std::size_t>(k) + 1 < fine.size()
                           ? fine[static_cast<std::size_t>(k) + 1] - lo
                           : cell;
  const double centre = lo + 0.5 * std::min(cell, width);
  const double prior_altitude = centre + o.planner_form.prior_layer_shift * cell;
  PlannerLayer p;
  p.fit_band = BandOf(o.band_min_altitude_in_meters, prior_altitude);
  p.prior0 = o.planner_form.height_prior.At(prior_altitude);
  p.ground = centre < o.planner_form.ground_clearance_in_meters;
  return p;
}

Layout MakeLayout(const FitOptions& o) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const bool planner = o.model == RiskFitModel::kPlanner;
  const bool regularised = planner && o.prior_log_sd > 0.0;
  Layout l;
  auto add = [&](std::string name, double upper, double center) {
    l.names.push_back(std::move(name));
    l.upper.push_back(upper);
    const bool has_prior = regularised && center > 0.0;
    l.center.push_back(has_prior ? center : kNaN);
    // The log-normal prior is 0 at 0: its bound sits just above.
    l.lower.push_back(has_prior ? center * 1e-6 : 0.0);
    return static_cast<int>(l.names.size()) - 1;
  };
  if (o.model == RiskFitModel::kScaled) l.scale = add("occupancy_scale", o.max_occupancy_scale, 1);
  if (planner && o.fit_risk_scale) {
    l.risk = add("risk_scale", o.max_hazard, 0.0);
    l.lower[static_cast<std::size_t>(l.risk)] = 1e-9;  // p_n = q / s needs s > 0
  }
  l.neighbour = add("neighbour_risk", o.max_hazard, planner ? o.planner_form.neighbour_risk : 0.0);
  const std::size_t bands = o.band_min_altitude_in_meters.size();
  if (!planner) {
    for (std::size_t b = 0; b < bands; ++b) {
      l.band.push_back(add("height_prior[" + std::to_string(b) + "]", o.max_hazard, 0.0));
    }
    return l;
  }
  // The factor of a band is bounded so that no metre's prior exceeds 1.
  std::vector<double> max_prior(bands, 0.0);
  const std::vector<double> fine = AggregationEdges(o);
  for (std::size_t k = 0; k < fine.size(); ++k) {
    const PlannerLayer p = PlannerLayerOf(o, fine, static_cast<int>(k));
    if (!p.ground) max_prior[p.fit_band] = std::max(max_prior[p.fit_band], p.prior0);
  }
  for (std::size_t b = 0; b < bands; ++b) {
    const double upper = max_prior[b] > 0.0 ? 1.0 / max_prior[b] : o.max_hazard;
    l.band.push_back(add("prior_scale[" + std::to_string(b) + "]", upper, 1.0));
  }
  return l;
}

// r = offset + sum_k coef[k] * theta[param[k]], at most two free terms (hazard linear in theta).
struct RowHazard {
  double offset = 0.0;
  int num_terms = 0;
  std::array<int, 2> param{kNoParam, kNoParam};
  std::array<double, 2> coef{0.0, 0.0};
  double survived = 0.0;
  double crashed = 0.0;

  void Add(int p, double c) {
    param[num_terms] = p;
    coef[num_terms] = c;
    ++num_terms;
  }
  double Hazard(const std::vector<double>& theta) const {
    double r = offset;
    for (int k = 0; k < num_terms; ++k) r += coef[k] * theta[param[k]];
    return r;
  }
};

RowHazard MakeRowHazard(const Layout& l, const AggregatedRow& row) {
  RowHazard h;
  h.survived = static_cast<double>(row.survived);
  h.crashed = static_cast<double>(row.crashed);
  if (row.unknown) {
    h.Add(l.band[row.band], 1.0);
  } else if (row.occupancy > 0.0) {
    if (l.scale != kNoParam) {
      h.Add(l.scale, row.occupancy);
    } else {
      h.offset = row.occupancy;  // default model: the occupancy enters with weight 1
    }
  }
  if (row.neighbourhood > 0.0) h.Add(l.neighbour, row.neighbourhood);
  return h;
}

// Model "planner" (risk_fit.h file comment); `fine` are the aggregation edges.
RowHazard MakePlannerRowHazard(const FitOptions& o, const Layout& l,
                               const std::vector<double>& fine, const AggregatedRow& row) {
  RowHazard h;
  h.survived = static_cast<double>(row.survived);
  h.crashed = static_cast<double>(row.crashed);
  const RiskModelOptions& f = o.planner_form;
  const PlannerLayer layer = PlannerLayerOf(o, fine, row.band);
  // A term of fixed risk c: hazard c, or s * c with the risk scale.
  auto fixed_risk = [&](double c) {
    if (l.risk != kNoParam) {
      h.Add(l.risk, c);
    } else {
      h.offset = c;
    }
  };
  if (!row.unknown && row.occupancy > 0.5) {
    fixed_risk(1.0);  // the obstacle floor: its risk is never fitted (only the scale reads it)
    return h;
  }
  if (layer.ground) {
    fixed_risk(1.0);
  } else {
    double own = 0.0;
    if (row.unknown) {
      own = f.explore_penalty * layer.prior0;
    } else {
      const double p = row.occupancy, q = layer.prior0;
      const double v = f.prior_as_evidence ? q * p / (q * p + (1.0 - q) * (1.0 - p) + 1e-4) : p;
      own = f.explore_penalty * v;
    }
    if (own > 0.0) {
      if (row.unknown || f.prior_as_evidence) {
        h.Add(l.band[layer.fit_band], own);
      } else {
        fixed_risk(own);  // the prior does not enter a seen cell's risk
      }
    }
  }
  if (row.neighbourhood > 0.0) h.Add(l.neighbour, row.neighbourhood);
  return h;
}

RowHazard MakeAnyRowHazard(const FitOptions& o, const Layout& l, const std::vector<double>& fine,
                           const AggregatedRow& row) {
  return o.model == RiskFitModel::kPlanner ? MakePlannerRowHazard(o, l, fine, row)
                                           : MakeRowHazard(l, row);
}

// log(1 - exp(-r)) without cancellation for small r.
template <typename T>
T LogCrashProbability(const T& r) {
  using std::expm1;
  using std::log;
  return log(-expm1(-r));
}

// nll(r) = n_s r - n_c log(1 - exp(-r)).
double RowNll(const RowHazard& row, double r) {
  double nll = row.survived * r;
  if (row.crashed > 0.0) nll -= row.crashed * LogCrashProbability(r);
  return nll;
}

// The saturated model's nll: crash probability n_c / n in this row alone.
double SaturatedNll(double survived, double crashed) {
  const double n = survived + crashed;
  double nll = 0.0;
  if (survived > 0.0 && crashed > 0.0) {
    nll = -survived * std::log(survived / n) - crashed * std::log(crashed / n);
  }
  return nll;
}

// Keeps sqrt differentiable where a row's deviance is exactly 0 (e.g. n_c = 0 at r = 0): the
// squares add a constant rows * kDevianceEpsilon, which moves no minimiser.
constexpr double kDevianceEpsilon = 1e-12;

// Signed deviance residual of a row: d^2 = 2 (nll(r) - nll_saturated), sign of n_c - n h(r).
struct DevianceResidual {
  RowHazard row;
  double saturated;

  template <typename T>
  bool Residual(const T& r, T* out) const {
    using std::expm1;
    using std::sqrt;
    // A trial step that puts a crash row at hazard 0 has likelihood 0: report it as a failed
    // evaluation, so the trust region shrinks (instead of an infinite residual).
    if (row.crashed > 0.0 && !(r > T(0.0))) return false;
    T nll = row.survived * r;
    if (row.crashed > 0.0) nll -= row.crashed * LogCrashProbability(r);
    T d2 = 2.0 * (nll - saturated);
    if (d2 < T(0.0)) d2 = T(0.0);
    const T h = -expm1(-r);
    const T excess = row.crashed - (row.survived + row.crashed) * h;
    const T magnitude = sqrt(d2 + kDevianceEpsilon);
    out[0] = excess < T(0.0) ? -magnitude : magnitude;
    return true;
  }
  template <typename T>
  bool operator()(const T* a, T* out) const {
    return Residual(T(row.offset) + row.coef[0] * a[0], out);
  }
  template <typename T>
  bool operator()(const T* a, const T* b, T* out) const {
    return Residual(T(row.offset) + row.coef[0] * a[0] + row.coef[1] * b[0], out);
  }
};

// Pearson residual (n_c - n h(r)) / sqrt(n h0 (1 - h0)) with h0 = h(r(theta_hat)) fixed: the
// Gauss-Newton J^T J of these residuals is the binomial Fisher information at the optimum.
struct PearsonResidual {
  RowHazard row;
  double inverse_scale;  // 1 / sqrt(n h0 (1 - h0))

  template <typename T>
  bool Residual(const T& r, T* out) const {
    using std::expm1;
    const T h = -expm1(-r);
    out[0] = (row.crashed - (row.survived + row.crashed) * h) * inverse_scale;
    return true;
  }
  template <typename T>
  bool operator()(const T* a, T* out) const {
    return Residual(T(row.offset) + row.coef[0] * a[0], out);
  }
  template <typename T>
  bool operator()(const T* a, const T* b, T* out) const {
    return Residual(T(row.offset) + row.coef[0] * a[0] + row.coef[1] * b[0], out);
  }
};

// The log-normal prior of one parameter: (log theta - log center) / sd; its square is twice the
// negative log density (up to a constant), so it adds to the deviances as the likelihood does.
struct LogNormalPriorResidual {
  double log_center;
  double inverse_sd;
  template <typename T>
  bool operator()(const T* a, T* out) const {
    using std::log;
    if (!(a[0] > T(0.0))) return false;
    out[0] = (log(a[0]) - log_center) * inverse_sd;
    return true;
  }
  // On the ratio a / b (a product q = s * p_n against the risk scale s): log p_n's prior.
  template <typename T>
  bool operator()(const T* a, const T* b, T* out) const {
    using std::log;
    if (!(a[0] > T(0.0)) || !(b[0] > T(0.0))) return false;
    out[0] = (log(a[0]) - log(b[0]) - log_center) * inverse_sd;
    return true;
  }
};

template <class Functor>
ceres::CostFunction* MakeCost(Functor f, int num_terms) {
  if (num_terms == 1) return new ceres::AutoDiffCostFunction<Functor, 1, 1>(new Functor(f));
  return new ceres::AutoDiffCostFunction<Functor, 1, 1, 1>(new Functor(f));
}

void AddBlocks(ceres::Problem* problem, ceres::CostFunction* cost, const RowHazard& row,
               std::vector<double>* theta) {
  if (row.num_terms == 1) {
    problem->AddResidualBlock(cost, nullptr, &(*theta)[row.param[0]]);
  } else {
    problem->AddResidualBlock(cost, nullptr, &(*theta)[row.param[0]], &(*theta)[row.param[1]]);
  }
}

// The rows with free parameters, and the constant part of the NLL from the others.
struct FitData {
  Layout layout;
  std::vector<RowHazard> free_rows;
  double constant_nll = 0.0;
  std::vector<bool> identifiable;  // by parameter: some row's hazard depends on it
  double prior_log_sd = 0.0;
};

bool HasPrior(const FitData& d, std::size_t p) {
  return d.identifiable[p] && std::isfinite(d.layout.center[p]);
}

// With a fitted risk scale the priors act on p_n = q / s and m_b = c_b / s.
bool PriorOnRatio(const FitData& d) {
  return d.layout.risk != kNoParam && d.identifiable[static_cast<std::size_t>(d.layout.risk)];
}

// Minus the log density of the log-normal priors (up to a constant).
double PriorPenalty(const FitData& d, const std::vector<double>& theta) {
  double penalty = 0.0;
  for (std::size_t p = 0; p < theta.size(); ++p) {
    if (!HasPrior(d, p)) continue;
    const double ratio =
        PriorOnRatio(d) ? theta[p] / theta[static_cast<std::size_t>(d.layout.risk)] : theta[p];
    const double z = (std::log(ratio) - std::log(d.layout.center[p])) / d.prior_log_sd;
    penalty += 0.5 * z * z;
  }
  return penalty;
}

void AddPriorBlocks(const FitData& d, ceres::Problem* problem, std::vector<double>* theta) {
  for (std::size_t p = 0; p < theta->size(); ++p) {
    if (!HasPrior(d, p)) continue;
    const LogNormalPriorResidual f{std::log(d.layout.center[p]), 1.0 / d.prior_log_sd};
    if (PriorOnRatio(d)) {
      problem->AddResidualBlock(new ceres::AutoDiffCostFunction<LogNormalPriorResidual, 1, 1, 1>(
                                    new LogNormalPriorResidual(f)),
                                nullptr, &(*theta)[p],
                                &(*theta)[static_cast<std::size_t>(d.layout.risk)]);
    } else {
      problem->AddResidualBlock(new ceres::AutoDiffCostFunction<LogNormalPriorResidual, 1, 1>(
                                    new LogNormalPriorResidual(f)),
                                nullptr, &(*theta)[p]);
    }
  }
}

// The objective: data NLL plus the prior's penalty.
double TotalNll(const FitData& d, const std::vector<double>& theta) {
  double nll = d.constant_nll;
  for (const RowHazard& row : d.free_rows) nll += RowNll(row, row.Hazard(theta));
  return nll + PriorPenalty(d, theta);
}

void ConfigureSolver(const FitOptions& o, ceres::Solver::Options* s) {
  s->minimizer_type = ceres::TRUST_REGION;
  s->trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  s->linear_solver_type = ceres::DENSE_QR;
  s->max_num_iterations = o.max_num_iterations;
  s->function_tolerance = o.function_tolerance;
  s->gradient_tolerance = o.gradient_tolerance;
  s->parameter_tolerance = o.parameter_tolerance;
  s->num_threads = o.num_threads;
  s->logging_type = ceres::SILENT;
  s->minimizer_progress_to_stdout = false;
}

// Minimises the NLL over the identifiable parameters not in `fixed` (which keep their values in
// *theta), within the bounds.
ceres::Solver::Summary Minimise(const FitData& d, const FitOptions& o,
                                const std::vector<bool>& fixed, std::vector<double>* theta) {
  ceres::Problem problem;
  for (const RowHazard& row : d.free_rows) {
    DevianceResidual f{row, SaturatedNll(row.survived, row.crashed)};
    AddBlocks(&problem, MakeCost(f, row.num_terms), row, theta);
  }
  AddPriorBlocks(d, &problem, theta);
  for (std::size_t p = 0; p < theta->size(); ++p) {
    if (!d.identifiable[p]) continue;
    double* block = &(*theta)[p];
    problem.SetParameterLowerBound(block, 0, d.layout.lower[p]);
    problem.SetParameterUpperBound(block, 0, d.layout.upper[p]);
    if (fixed[p]) problem.SetParameterBlockConstant(block);
  }
  ceres::Solver::Options options;
  ConfigureSolver(o, &options);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary;
}

bool Converged(const ceres::Solver::Summary& s) {
  return s.termination_type == ceres::CONVERGENCE || s.termination_type == ceres::USER_SUCCESS;
}

// Starting point: per band the crash rate of its unknown cells read as a hazard, p_n from the
// crash rate of cells with a neighbourhood, s = 1; all strictly inside the bounds.
std::vector<double> InitialValues(const FitData& d) {
  const Layout& l = d.layout;
  std::vector<double> n(l.names.size(), 0.0), y(l.names.size(), 0.0), x(l.names.size(), 0.0);
  for (const RowHazard& row : d.free_rows) {
    for (int k = 0; k < row.num_terms; ++k) {
      n[row.param[k]] += row.survived + row.crashed;
      y[row.param[k]] += row.crashed;
      x[row.param[k]] += (row.survived + row.crashed) * row.coef[k];
    }
  }
  std::vector<double> theta(l.names.size(), 0.0);
  // The risk scale first (from the rate of its cells): the priors' starts are relative to it.
  std::vector<std::size_t> order(theta.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (l.risk != kNoParam) std::swap(order[0], order[static_cast<std::size_t>(l.risk)]);
  const double scale0 = [&] {
    if (l.risk == kNoParam || !d.identifiable[static_cast<std::size_t>(l.risk)]) return 1.0;
    const std::size_t p = static_cast<std::size_t>(l.risk);
    const double rate = -std::log1p(-std::min(0.5, (y[p] + 0.5) / (n[p] + 1.0)));
    return std::clamp(rate * n[p] / std::max(x[p], 1e-12), 1e-4, 0.5 * l.upper[p]);
  }();
  for (std::size_t p : order) {
    if (!d.identifiable[p]) continue;
    if (static_cast<int>(p) == l.scale) {
      theta[p] = 1.0;
      continue;
    }
    if (static_cast<int>(p) == l.risk) {
      theta[p] = scale0;
      continue;
    }
    if (HasPrior(d, p)) {  // start at the hand-set value (times the scale's start)
      theta[p] = std::clamp(l.center[p] * scale0, l.lower[p] * 10.0, 0.5 * l.upper[p]);
      continue;
    }
    // Rate per unit of exposure (coefficient), with half a pseudo-crash so it is never 0.
    const double rate = -std::log1p(-std::min(0.5, (y[p] + 0.5) / (n[p] + 1.0)));
    const double per_unit = n[p] > 0.0 ? rate * n[p] / std::max(x[p], 1e-12) : rate;
    theta[p] = std::clamp(per_unit, 1e-4, 0.5 * l.upper[p]);
  }
  return theta;
}

std::string Fmt(double v, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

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

std::vector<double> AggregationEdges(const FitOptions& o) {
  if (o.model != RiskFitModel::kPlanner) return o.band_min_altitude_in_meters;
  // Every layer from the ground up to two cells above the last edge of the fit's bands and of the
  // prior's table (above it the prior is constant), plus the fit's own edges.
  const double cell = o.planner_cell_size_in_meters;
  double top = o.band_min_altitude_in_meters.back();
  if (!o.planner_form.height_prior.min_altitude_in_meters.empty()) {
    top = std::max(top, o.planner_form.height_prior.min_altitude_in_meters.back());
  }
  std::vector<double> edges = o.band_min_altitude_in_meters;
  const double bottom = std::min(0.0, edges.front());
  const int layers = static_cast<int>(std::ceil((top - bottom) / cell)) + 2;
  for (int k = 0; k <= layers && k < 100000; ++k) edges.push_back(bottom + k * cell);
  std::sort(edges.begin(), edges.end());
  std::vector<double> unique;
  for (double e : edges) {
    if (unique.empty() || e - unique.back() > 1e-9) unique.push_back(e);
  }
  return unique;
}

int FitBandOfRow(const FitOptions& o, const AggregatedRow& row) {
  if (o.model != RiskFitModel::kPlanner) return row.band;
  return PlannerLayerOf(o, AggregationEdges(o), row.band).fit_band;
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

  // Standard errors: Pearson-residual problem at the optimum, at-bound parameters held constant.
  const auto uncertainty_start = Clock::now();
  {
    std::vector<double> at = theta;
    ceres::Problem problem;
    std::vector<bool> in_problem(num_params, false);
    for (const RowHazard& row : d.free_rows) {
      const double h0 = -std::expm1(-row.Hazard(theta));
      const double n = row.survived + row.crashed;
      if (!(h0 > 0.0 && h0 < 1.0)) continue;  // only at-bound parameters enter (h0 = 0)
      PearsonResidual f{row, 1.0 / std::sqrt(n * h0 * (1.0 - h0))};
      AddBlocks(&problem, MakeCost(f, row.num_terms), row, &at);
      for (int k = 0; k < row.num_terms; ++k) in_problem[row.param[k]] = true;
    }
    // The prior's curvature adds to the information (a Laplace approximation of the posterior).
    AddPriorBlocks(d, &problem, &at);
    for (std::size_t p = 0; p < num_params; ++p) {
      if (HasPrior(d, p)) in_problem[p] = true;
    }
    std::vector<const double*> estimated;
    std::vector<int> estimated_index;
    for (std::size_t p = 0; p < num_params; ++p) {
      if (!in_problem[p]) continue;
      if (s.parameters[p].status == ParameterStatus::kEstimated) {
        estimated.push_back(&at[p]);
        estimated_index.push_back(static_cast<int>(p));
      } else {
        problem.SetParameterBlockConstant(&at[p]);
      }
    }
    if (!estimated.empty()) {
      ceres::Covariance::Options co;
      co.algorithm_type = ceres::DENSE_SVD;
      co.num_threads = options.num_threads;
      ceres::Covariance covariance(co);
      std::vector<std::pair<const double*, const double*>> blocks;
      for (const double* b : estimated) blocks.emplace_back(b, b);
      if (covariance.Compute(blocks, &problem)) {
        for (std::size_t i = 0; i < estimated.size(); ++i) {
          double var = 0.0;
          covariance.GetCovarianceBlock(estimated[i], estimated[i], &var);
          ParameterEstimate& e = s.parameters[estimated_index[i]];
          e.standard_error = std::sqrt(std::max(var, 0.0));
          e.lower_95 = std::max(l.lower[estimated_index[i]],
                                e.estimate - kNormalQuantile975 * e.standard_error);
          e.upper_95 = std::min(l.upper[estimated_index[i]],
                                e.estimate + kNormalQuantile975 * e.standard_error);
          e.interval_method = "wald-pearson";
        }
      } else {
        for (int p : estimated_index) {
          s.parameters[p].status = ParameterStatus::kNotIdentifiable;
          s.parameters[p].note =
              "singular Fisher information: the data cannot separate it from the others";
        }
      }
    }
  }

  // Profile likelihood for parameters at their lower bound, and for interior estimates whose
  // Wald interval reaches the bound (estimate < 1.96 SE: the normal approximation is poor there):
  // the interval {u : 2 (NLL_profile(u) - NLL_min) <= chi2_1(0.95)}, the other parameters
  // re-optimised for every trial u. Upper end: bracket from max(estimate, 1e-4) by factors of 4,
  // then bisect; lower end: 0 if the profile at 0 is within the level, else bisect on
  // [0, estimate].
  const double target = nll_min + 0.5 * kChiSquare1Quantile95;
  for (std::size_t p = 0; p < num_params; ++p) {
    ParameterEstimate& e = s.parameters[p];
    const bool at_bound = e.status == ParameterStatus::kAtBound;
    const bool near_bound = e.status == ParameterStatus::kEstimated &&
                            e.interval_method == "wald-pearson" &&
                            e.estimate < kNormalQuantile975 * e.standard_error;
    if (!at_bound && !near_bound) continue;
    std::vector<bool> fixed(num_params, false);
    fixed[p] = true;
    bool failed = false;
    auto profile = [&](double u) {
      std::vector<double> t = theta;
      t[p] = u;
      const ceres::Solver::Summary ps = Minimise(d, options, fixed, &t);
      ++s.profile_solves;
      if (!Converged(ps)) failed = true;
      return TotalNll(d, t);
    };
    double lo = at_bound ? l.lower[p] : e.estimate;
    double hi = std::max(lo, 1e-4);
    while (hi < l.upper[p] && profile(hi) < target) {
      lo = hi;
      hi = std::min(l.upper[p], hi * 4.0);
    }
    if (hi >= l.upper[p] && profile(l.upper[p]) < target) {
      e.upper_95 = l.upper[p];
      e.note = "profile stays within the 95% level up to the upper bound";
    } else {
      for (int it = 0; it < 40 && hi - lo > 1e-9 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (profile(mid) < target ? lo : hi) = mid;
      }
      e.upper_95 = hi;
    }
    e.lower_95 = l.lower[p];
    if (near_bound && profile(l.lower[p]) >= target) {
      double a = l.lower[p], b = e.estimate;  // profile(a) >= target > profile(b)
      for (int it = 0; it < 40 && b - a > 1e-9 * b; ++it) {
        const double mid = 0.5 * (a + b);
        (profile(mid) >= target ? a : b) = mid;
      }
      e.lower_95 = a;
    }
    e.interval_method = "profile-likelihood";
    if (near_bound) {
      e.note = "Wald interval reached the bound; profile interval instead (SE kept)";
    }
    if (failed) {
      e.note += (e.note.empty() ? "" : "; ") + std::string("a profile solve did not converge");
    }
  }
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

bool ToRiskModelOptions(const FitSummary& fit, const RiskModelOptions& fallback,
                        RiskModelOptions* out, std::vector<std::string>* notes,
                        std::string* error) {
  if (!fit.HasEstimate()) {
    if (error) {
      *error = "no usable estimate (" + std::string(EnumToString(fit.status)) + "): " + fit.message;
    }
    return false;
  }
  if (fit.options.model == RiskFitModel::kLogistic) {
    if (error) {
      *error =
          "model 'logistic' has no planner form (the planner adds hazards); it is fitted for the "
          "comparison only: use model default or scaled for the planner's parameters";
    }
    return false;
  }
  *out = fallback;
  // With a fitted risk scale s, neighbour_risk and prior_scale are q = s p_n and c_b = s m_b.
  const double scale = fit.Value("risk_scale", 1.0);
  out->risk_scale = scale;
  const ParameterEstimate* pn = fit.Find("neighbour_risk");
  if (pn->status == ParameterStatus::kNotIdentifiable) {
    if (notes) {
      notes->push_back("neighbour_risk not identifiable (" + pn->note + "): kept " +
                       Fmt(fallback.neighbour_risk));
    }
  } else {
    out->neighbour_risk = pn->estimate / scale;
  }
  // The prior's table: every edge of the fallback's and of the fit's bands, so that a band the data
  // cannot identify keeps the fallback's value at each of its altitudes.
  const bool planner = fit.options.model == RiskFitModel::kPlanner;
  const std::vector<double>& edges = fit.options.band_min_altitude_in_meters;
  std::vector<double> all = edges;
  for (double e : fallback.height_prior.min_altitude_in_meters) all.push_back(e);
  std::sort(all.begin(), all.end());
  std::vector<double> merged;
  for (double e : all) {
    if (merged.empty() || e - merged.back() > 1e-9) merged.push_back(e);
  }
  const std::string name = planner ? "prior_scale[" : "height_prior[";
  for (std::size_t b = 0; b < edges.size(); ++b) {
    const ParameterEstimate* p = fit.Find(name + std::to_string(b) + "]");
    if (p->status == ParameterStatus::kNotIdentifiable && notes) {
      notes->push_back(p->name + " not identifiable (" + p->note +
                       "): the band keeps the fallback's prior at each of its altitudes");
    } else if (!planner && p->estimate > 1.0 && notes) {
      notes->push_back(p->name + " = " + Fmt(p->estimate) + " clipped to 1 (planner range)");
    }
  }
  out->height_prior.min_altitude_in_meters.clear();
  out->height_prior.probability.clear();
  for (double a : merged) {
    const int b = BandOf(edges, a);
    const ParameterEstimate* p = fit.Find(name + std::to_string(b) + "]");
    const double hand_set = fallback.height_prior.At(a);
    double v = hand_set;
    if (p->status != ParameterStatus::kNotIdentifiable) {
      v = planner ? p->estimate / scale * hand_set : p->estimate;
    }
    // The planner's prior is a probability in [0, 1] (with a risk scale, m_b = c_b / s is not
    // bounded by the fit's box on c_b).
    if (planner && v > 1.0 && notes) {
      notes->push_back("the prior at " + Fmt(a) + " m (" + Fmt(v) + ") clipped to 1");
    }
    v = std::clamp(v, 0.0, 1.0);
    if (!out->height_prior.probability.empty() && out->height_prior.probability.back() == v) {
      continue;  // same value as the segment below
    }
    out->height_prior.min_altitude_in_meters.push_back(a);
    out->height_prior.probability.push_back(v);
  }
  if (fit.options.model == RiskFitModel::kScaled && notes) {
    notes->push_back(
        "model 'scaled' fitted occupancy_scale = " + Fmt(fit.Value("occupancy_scale", 1.0)) +
        "; the planner has no such factor (it uses 1)");
  }
  return out->IsValid(error);
}

CalibrationTable ComputeCalibrationTable(const FitSummary& fit,
                                         const std::vector<AggregatedRow>& rows) {
  CalibrationTable t;
  const std::size_t bands = fit.options.band_min_altitude_in_meters.size();
  t.by_band.resize(bands + 1);
  for (std::size_t b = 0; b < bands; ++b) {
    t.by_band[b].label = "unknown, band " + std::to_string(b) + " (from " +
                         Fmt(fit.options.band_min_altitude_in_meters[b]) + " m)";
  }
  t.by_band[bands].label = "known cells";
  std::vector<std::pair<double, const AggregatedRow*>> ranked;
  std::int64_t total = 0;
  for (const AggregatedRow& row : rows) {
    const double h = PredictedCrashProbability(fit, row);
    const int fit_band = FitBandOfRow(fit.options, row);
    CalibrationBin& bin = row.unknown && static_cast<std::size_t>(fit_band) < bands
                              ? t.by_band[fit_band]
                              : t.by_band[bands];
    bin.traversals += row.traversals();
    bin.observed_crashes += row.crashed;
    bin.predicted_crashes += h * row.traversals();
    ranked.emplace_back(h, &row);
    total += row.traversals();
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  t.by_decile.resize(10);
  for (int i = 0; i < 10; ++i) t.by_decile[i].label = "decile " + std::to_string(i + 1);
  std::int64_t before = 0;
  for (const auto& [h, row] : ranked) {
    // A row goes to the decile holding the midpoint of its traversals.
    const double mid = before + 0.5 * row->traversals();
    const int decile =
        std::clamp(static_cast<int>(10.0 * mid / std::max<std::int64_t>(total, 1)), 0, 9);
    CalibrationBin& bin = t.by_decile[decile];
    bin.traversals += row->traversals();
    bin.observed_crashes += row->crashed;
    bin.predicted_crashes += h * row->traversals();
    before += row->traversals();
  }
  return t;
}

std::string CalibrationTable::ToString() const {
  std::ostringstream out;
  auto table = [&](const char* title, const std::vector<CalibrationBin>& bins) {
    out << title << "\n";
    out << "  " << std::left << std::setw(30) << "bin" << std::right << std::setw(12)
        << "traversals" << std::setw(12) << "observed" << std::setw(12) << "predicted"
        << std::setw(14) << "obs. rate" << std::setw(14) << "pred. rate"
        << "\n";
    for (const CalibrationBin& b : bins) {
      if (b.traversals == 0) continue;
      out << "  " << std::left << std::setw(30) << b.label << std::right << std::setw(12)
          << b.traversals << std::setw(12) << b.observed_crashes << std::setw(12) << std::fixed
          << std::setprecision(1) << b.predicted_crashes << std::setw(14) << std::scientific
          << std::setprecision(3) << b.observed_rate() << std::setw(14)
          << b.mean_predicted_probability() << std::defaultfloat << "\n";
    }
  };
  table("Calibration by altitude band (crashes per traversal):", by_band);
  table("Calibration by decile of predicted crash probability:", by_decile);
  return out.str();
}

std::string FitSummary::BriefReport() const {
  std::ostringstream out;
  out << "model " << EnumToString(options.model) << ": " << EnumToString(status);
  if (HasEstimate()) {
    out << ", log-likelihood " << Fmt(log_likelihood, 10) << ", AIC " << Fmt(aic, 10) << ", "
        << num_fitted_parameters << " parameters, " << solver_iterations << " iterations";
  }
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

std::string FitSummary::FullReport() const {
  std::ostringstream out;
  out << BriefReport() << "\n";
  out << "data: " << rows << " aggregated rows, " << traversals << " traversals, " << crashes
      << " crashes";
  if (unexplainable_crashes > 0) out << " (" << unexplainable_crashes << " unexplainable)";
  out << "\n";
  if (!solver_brief_report.empty()) out << "solver: " << solver_brief_report << "\n";
  if (!HasEstimate()) return out.str();
  out << "  " << std::left << std::setw(20) << "parameter" << std::setw(18) << "status"
      << std::right << std::setw(14) << "estimate" << std::setw(14) << "std. error" << std::setw(28)
      << "95% interval"
      << "  method\n";
  for (const ParameterEstimate& p : parameters) {
    out << "  " << std::left << std::setw(20) << p.name << std::setw(18) << EnumToString(p.status)
        << std::right;
    if (p.status == ParameterStatus::kNotIdentifiable) {
      out << std::setw(14) << "-" << std::setw(14) << "-" << std::setw(28) << "-"
          << "  " << p.note << "\n";
      continue;
    }
    std::string interval = "[" + Fmt(p.lower_95, 4) + ", " + Fmt(p.upper_95, 4) + "]";
    out << std::setw(14) << Fmt(p.estimate, 6) << std::setw(14)
        << (std::isnan(p.standard_error) ? std::string("-") : Fmt(p.standard_error, 4))
        << std::setw(28) << interval << "  " << p.interval_method;
    if (!p.note.empty()) out << " (" << p.note << ")";
    out << "\n";
  }
  return out.str();
}

std::string ModelComparisonReport(const std::vector<FitSummary>& fits) {
  std::ostringstream out;
  out << "  " << std::left << std::setw(10) << "model" << std::setw(16) << "status" << std::right
      << std::setw(8) << "k" << std::setw(20) << "log-likelihood" << std::setw(18) << "AIC"
      << std::setw(12) << "dAIC"
      << "\n";
  double best = std::numeric_limits<double>::infinity();
  const FitSummary* best_fit = nullptr;
  for (const FitSummary& f : fits) {
    if (f.HasEstimate() && f.aic < best) {
      best = f.aic;
      best_fit = &f;
    }
  }
  for (const FitSummary& f : fits) {
    out << "  " << std::left << std::setw(10) << EnumToString(f.options.model) << std::setw(16)
        << EnumToString(f.status) << std::right << std::setw(8) << f.num_fitted_parameters
        << std::setw(20) << Fmt(f.log_likelihood, 10) << std::setw(18) << Fmt(f.aic, 10)
        << std::setw(12) << (f.HasEstimate() ? Fmt(f.aic - best, 4) : std::string("-")) << "\n";
  }
  if (best_fit != nullptr) {
    out << "lowest AIC: " << EnumToString(best_fit->options.model)
        << " (a difference below 2 is not evidence either way)\n";
  }
  return out.str();
}

}  // namespace riskplan::calibration
