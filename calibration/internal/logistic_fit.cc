#include "riskplan/calibration/internal/logistic_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

namespace riskplan::calibration::internal {
namespace {

constexpr int kKnown = 0, kOccupancy = 1, kNeighbour = 2, kFirstBand = 3;

// eta = sum_k coef[k] * theta[param[k]]: a known row has 3 terms, an unknown row 2.
struct LogisticRow {
  int num_terms = 0;
  std::array<int, 3> param{};
  std::array<double, 3> coef{};
  double survived = 0.0, crashed = 0.0;

  double Eta(const std::vector<double>& theta) const {
    double eta = 0.0;
    for (int k = 0; k < num_terms; ++k) eta += coef[k] * theta[param[k]];
    return eta;
  }
};

LogisticRow MakeRow(const AggregatedRow& row) {
  LogisticRow r;
  r.survived = static_cast<double>(row.survived);
  r.crashed = static_cast<double>(row.crashed);
  if (row.unknown) {
    r.param = {kFirstBand + row.band, kNeighbour, 0};
    r.coef = {1.0, row.neighbourhood, 0.0};
    r.num_terms = 2;
  } else {
    r.param = {kKnown, kOccupancy, kNeighbour};
    r.coef = {1.0, row.occupancy, row.neighbourhood};
    r.num_terms = 3;
  }
  return r;
}

// log(1 + exp(x)) and the logistic function, stable for large |x|.
template <typename T>
T Softplus(const T& x) {
  using std::exp;
  using std::log1p;
  return x > T(0.0) ? x + log1p(exp(-x)) : log1p(exp(x));
}
template <typename T>
T Sigmoid(const T& x) {
  using std::exp;
  return x >= T(0.0) ? T(1.0) / (T(1.0) + exp(-x)) : exp(x) / (T(1.0) + exp(x));
}

// nll(eta) = n log(1 + e^eta) - n_c eta = -(n_c log p + n_s log(1 - p)).
double RowNll(const LogisticRow& r, double eta) {
  return (r.survived + r.crashed) * Softplus(eta) - r.crashed * eta;
}

double SaturatedNll(double survived, double crashed) {
  const double n = survived + crashed;
  if (survived <= 0.0 || crashed <= 0.0) return 0.0;
  return -survived * std::log(survived / n) - crashed * std::log(crashed / n);
}

// Signed deviance residual, as for the hazard models (risk_likelihood.cc): squares sum to 2 NLL +
// c.
struct Deviance {
  LogisticRow row;
  double saturated;
  template <typename T>
  bool Residual(const T& eta, T* out) const {
    using std::sqrt;
    const T n = T(row.survived + row.crashed);
    T d2 = 2.0 * (n * Softplus(eta) - row.crashed * eta - saturated);
    if (d2 < T(0.0)) d2 = T(0.0);
    const T magnitude = sqrt(d2 + 1e-12);
    out[0] = row.crashed - n * Sigmoid(eta) < T(0.0) ? -magnitude : magnitude;
    return true;
  }
  template <typename T>
  bool operator()(const T* a, const T* b, T* out) const {
    return Residual(row.coef[0] * a[0] + row.coef[1] * b[0], out);
  }
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* out) const {
    return Residual(row.coef[0] * a[0] + row.coef[1] * b[0] + row.coef[2] * c[0], out);
  }
};

struct Data {
  std::vector<LogisticRow> rows;
  std::vector<std::string> names;
  std::vector<double> lower, upper;
  std::vector<bool> identifiable;
};

double TotalNll(const Data& d, const std::vector<double>& theta) {
  double nll = 0.0;
  for (const LogisticRow& r : d.rows) nll += RowNll(r, r.Eta(theta));
  return nll;
}

// Minimises over the identifiable parameters not in `fixed`; the others keep their values.
ceres::Solver::Summary Minimise(const Data& d, const FitOptions& o, const std::vector<bool>& fixed,
                                std::vector<double>* theta) {
  ceres::Problem problem;
  for (const LogisticRow& r : d.rows) {
    Deviance f{r, SaturatedNll(r.survived, r.crashed)};
    double* a = &(*theta)[r.param[0]];
    double* b = &(*theta)[r.param[1]];
    if (r.num_terms == 2) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Deviance, 1, 1, 1>(new Deviance(f)),
                               nullptr, a, b);
    } else {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<Deviance, 1, 1, 1, 1>(new Deviance(f)), nullptr, a, b,
          &(*theta)[r.param[2]]);
    }
  }
  for (std::size_t p = 0; p < theta->size(); ++p) {
    double* block = &(*theta)[p];
    if (!problem.HasParameterBlock(block)) continue;
    if (!d.identifiable[p] || fixed[p]) {
      problem.SetParameterBlockConstant(block);
    } else {
      problem.SetParameterLowerBound(block, 0, d.lower[p]);
      problem.SetParameterUpperBound(block, 0, d.upper[p]);
    }
  }
  ceres::Solver::Options s;
  s.minimizer_type = ceres::TRUST_REGION;
  s.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  s.linear_solver_type = ceres::DENSE_QR;
  s.max_num_iterations = o.max_num_iterations;
  s.function_tolerance = o.function_tolerance;
  s.gradient_tolerance = o.gradient_tolerance;
  s.parameter_tolerance = o.parameter_tolerance;
  s.num_threads = o.num_threads;
  s.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(s, &problem, &summary);
  return summary;
}

bool Converged(const ceres::Solver::Summary& s) {
  return s.termination_type == ceres::CONVERGENCE || s.termination_type == ceres::USER_SUCCESS;
}

FitSummary Failed(FitSummary s, FitStatus status, std::string message) {
  s.status = status;
  s.message = std::move(message);
  for (ParameterEstimate& p : s.parameters) {
    const std::string name = p.name;
    p = ParameterEstimate();
    p.name = name;
    p.status = ParameterStatus::kNotIdentifiable;
  }
  return s;
}

}  // namespace

FitSummary FitLogisticModel(const std::vector<AggregatedRow>& rows, const FitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  FitSummary s;
  s.options = options;
  const int bands = static_cast<int>(options.band_min_altitude_in_meters.size());
  Data d;
  d.names = {"known_intercept", "occupancy_slope", "neighbour_slope"};
  for (int b = 0; b < bands; ++b) d.names.push_back("band_intercept[" + std::to_string(b) + "]");
  const std::size_t k = d.names.size();
  for (std::size_t p = 0; p < k; ++p) {
    const bool slope = p == kOccupancy || p == kNeighbour;
    const double bound = slope ? options.max_logistic_slope : options.max_logistic_intercept;
    d.lower.push_back(-bound);
    d.upper.push_back(bound);
    s.parameters.emplace_back();
    s.parameters.back().name = d.names[p];
  }
  d.identifiable.assign(k, false);

  // Exposure per parameter; a slope needs two distinct feature values (else it is an intercept).
  std::set<double> occupancies, neighbourhoods;
  std::vector<double> n(k, 0.0), y(k, 0.0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const AggregatedRow& row = rows[i];
    std::ostringstream msg;
    if (!std::isfinite(row.occupancy) || row.occupancy < 0.0 || row.occupancy > 1.0) {
      msg << "row " << i << ": occupancy = " << row.occupancy << " is not in [0, 1]";
    } else if (!std::isfinite(row.neighbourhood) || row.neighbourhood < 0.0) {
      msg << "row " << i << ": neighbourhood = " << row.neighbourhood << " must be finite and >= 0";
    } else if (row.band < 0 || row.band >= bands) {
      msg << "row " << i << ": band = " << row.band << " is not in [0, " << bands << ")";
    } else if (row.survived < 0 || row.crashed < 0) {
      msg << "row " << i << ": negative counts (" << row.survived << ", " << row.crashed << ")";
    }
    if (!msg.str().empty()) return Failed(s, FitStatus::kInvalidRecords, msg.str());
    if (row.traversals() == 0) continue;
    ++s.rows;
    s.traversals += row.traversals();
    s.crashes += row.crashed;
    const LogisticRow r = MakeRow(row);
    n[r.param[0]] += row.traversals();
    y[r.param[0]] += row.crashed;
    d.identifiable[r.param[0]] = true;
    if (!row.unknown) occupancies.insert(row.occupancy);
    neighbourhoods.insert(row.neighbourhood);
    d.rows.push_back(r);
  }
  d.identifiable[kOccupancy] = occupancies.size() >= 2;
  d.identifiable[kNeighbour] = neighbourhoods.size() >= 2;
  if (s.traversals == 0) return Failed(s, FitStatus::kNoRecords, "no records to fit");
  if (s.crashes == 0) {
    return Failed(s, FitStatus::kNoCrashes,
                  "no crash in " + std::to_string(s.traversals) +
                      " traversals: the intercepts are not identifiable (only upper limits are)");
  }

  // Start: intercepts at the (smoothed) log-odds of their group, slopes 0.
  std::vector<double> theta(k, 0.0);
  for (std::size_t p = 0; p < k; ++p) {
    if (p == kOccupancy || p == kNeighbour || !d.identifiable[p]) continue;
    const double rate = (y[p] + 0.5) / (n[p] + 1.0);
    theta[p] = std::clamp(std::log(rate / (1.0 - rate)), d.lower[p] + 1.0, d.upper[p] - 1.0);
  }
  // An intercept whose group has no crash has its MLE at -infinity: it is pinned at the lower
  // bound (at-bound, profile interval below) rather than left to drift towards it, where its
  // vanishing information would make the Fisher matrix of the others singular.
  std::vector<bool> pinned(k, false);
  for (std::size_t p = 0; p < k; ++p) {
    if (p == kOccupancy || p == kNeighbour || !d.identifiable[p] || y[p] > 0.0) continue;
    theta[p] = d.lower[p];
    pinned[p] = true;
  }
  const ceres::Solver::Summary solver = Minimise(d, options, pinned, &theta);
  s.solver_brief_report = solver.BriefReport();
  s.solver_full_report = solver.FullReport();
  s.solver_iterations = static_cast<int>(solver.iterations.size());
  s.fit_time_in_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (solver.termination_type == ceres::NO_CONVERGENCE) {
    return Failed(s, FitStatus::kNoConvergence,
                  "the fit did not converge in " + std::to_string(options.max_num_iterations) +
                      " iterations (max_num_iterations): " + solver.message);
  }
  if (!Converged(solver)) return Failed(s, FitStatus::kSolverFailure, solver.message);
  const double nll_min = TotalNll(d, theta);
  if (!std::isfinite(nll_min)) {
    return Failed(s, FitStatus::kSolverFailure, "non-finite log-likelihood at the solution");
  }
  s.status = FitStatus::kConverged;
  s.log_likelihood = -nll_min;

  // Status per parameter: at a bound (within 1e-6 of its range), estimated, not identifiable.
  std::vector<int> estimated;
  for (std::size_t p = 0; p < k; ++p) {
    ParameterEstimate& e = s.parameters[p];
    if (!d.identifiable[p]) {
      e.note = p == kOccupancy   ? "fewer than two distinct occupancies of known cells"
               : p == kNeighbour ? "fewer than two distinct neighbourhood sums"
               : p == kKnown     ? "no traversal of a known cell"
                                 : "no traversal of an unknown cell in this band";
      continue;
    }
    ++s.num_fitted_parameters;
    e.estimate = theta[p];
    const double tol = 1e-6 * (d.upper[p] - d.lower[p]);
    e.status = theta[p] <= d.lower[p] + tol || theta[p] >= d.upper[p] - tol
                   ? ParameterStatus::kAtBound
                   : ParameterStatus::kEstimated;
    if (e.status == ParameterStatus::kEstimated) estimated.push_back(static_cast<int>(p));
  }
  s.aic = 2.0 * s.num_fitted_parameters + 2.0 * nll_min;
  if (!options.compute_uncertainty) return s;
  const auto uncertainty_start = std::chrono::steady_clock::now();

  // Fisher information of the estimated parameters: sum n p (1 - p) x x^T.
  const int m = static_cast<int>(estimated.size());
  std::vector<int> slot(k, -1);
  for (int i = 0; i < m; ++i) slot[estimated[i]] = i;
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(m, m);
  for (const LogisticRow& r : d.rows) {
    const double p = Sigmoid(r.Eta(theta));
    const double w = (r.survived + r.crashed) * p * (1.0 - p);
    for (int a = 0; a < r.num_terms; ++a) {
      for (int b = 0; b < r.num_terms; ++b) {
        const int i = slot[r.param[a]], j = slot[r.param[b]];
        if (i >= 0 && j >= 0) info(i, j) += w * r.coef[a] * r.coef[b];
      }
    }
  }
  if (m > 0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(info);
    const double largest = eig.eigenvalues().maxCoeff();
    if (!(eig.eigenvalues().minCoeff() > 1e-12 * std::max(largest, 1e-300))) {
      for (int p : estimated) {
        s.parameters[p].status = ParameterStatus::kNotIdentifiable;
        s.parameters[p].note = "singular Fisher information: the data cannot separate it";
      }
    } else {
      const Eigen::MatrixXd cov = eig.eigenvectors() *
                                  eig.eigenvalues().cwiseInverse().asDiagonal() *
                                  eig.eigenvectors().transpose();
      for (int i = 0; i < m; ++i) {
        ParameterEstimate& e = s.parameters[estimated[i]];
        e.standard_error = std::sqrt(std::max(cov(i, i), 0.0));
        e.lower_95 = e.estimate - kNormalQuantile975 * e.standard_error;
        e.upper_95 = e.estimate + kNormalQuantile975 * e.standard_error;
        e.interval_method = "wald-fisher";
      }
    }
  }

  // At a bound: one-sided profile interval, from the bound to where 2 (NLL_profile - NLL_min)
  // reaches chi2_1(0.95); bracketed in steps doubling from 1, then bisected.
  const double target = nll_min + 0.5 * kChiSquare1Quantile95;
  for (std::size_t p = 0; p < k; ++p) {
    ParameterEstimate& e = s.parameters[p];
    if (e.status != ParameterStatus::kAtBound) continue;
    const bool at_lower = theta[p] < 0.5 * (d.lower[p] + d.upper[p]);
    const double dir = at_lower ? 1.0 : -1.0;
    std::vector<bool> fixed = pinned;
    fixed[p] = true;
    bool failed = false;
    auto profile = [&](double u) {
      std::vector<double> t = theta;
      t[p] = u;
      if (!Converged(Minimise(d, options, fixed, &t))) failed = true;
      ++s.profile_solves;
      return TotalNll(d, t);
    };
    const double edge = at_lower ? d.upper[p] : d.lower[p];
    double inside = theta[p], outside = theta[p], step = 1.0;
    bool found = false;
    while (dir * (edge - outside) > 0.0) {
      outside = dir > 0 ? std::min(edge, theta[p] + step) : std::max(edge, theta[p] - step);
      if (profile(outside) >= target) {
        found = true;
        break;
      }
      inside = outside;
      step *= 2.0;
    }
    if (found) {
      for (int it = 0; it < 50 && std::abs(outside - inside) > 1e-9; ++it) {
        const double mid = 0.5 * (inside + outside);
        (profile(mid) < target ? inside : outside) = mid;
      }
    } else {
      e.note = "profile stays within the 95% level over the whole range";
    }
    (at_lower ? e.lower_95 : e.upper_95) = theta[p];
    (at_lower ? e.upper_95 : e.lower_95) = found ? outside : edge;
    e.interval_method = "profile-likelihood";
    if (e.note.empty()) {
      e.note = at_lower ? "no crash in its group: the MLE is -infinity (lower bound)"
                        : "only crashes in its group: the MLE is +infinity (upper bound)";
    }
    if (failed) e.note += "; a profile solve did not converge";
  }
  s.uncertainty_time_in_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - uncertainty_start).count();
  return s;
}

double LogisticCrashProbability(const FitSummary& fit, const AggregatedRow& row) {
  const double b_n = fit.Value("neighbour_slope", 0.0);
  double eta = b_n * row.neighbourhood;
  if (row.unknown) {
    eta += fit.Value("band_intercept[" + std::to_string(row.band) + "]", 0.0);
  } else {
    eta += fit.Value("known_intercept", 0.0) + fit.Value("occupancy_slope", 0.0) * row.occupancy;
  }
  return Sigmoid(eta);
}

}  // namespace riskplan::calibration::internal
