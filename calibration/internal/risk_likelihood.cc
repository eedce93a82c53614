#include "riskplan/calibration/internal/risk_likelihood.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace riskplan::calibration::internal {
namespace {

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

// With a fitted risk scale the priors act on p_n = q / s and m_b = c_b / s.
bool PriorOnRatio(const FitData& d) {
  return d.layout.risk != kNoParam && d.identifiable[static_cast<std::size_t>(d.layout.risk)];
}

}  // namespace

void AddBlocks(ceres::Problem* problem, ceres::CostFunction* cost, const RowHazard& row,
               std::vector<double>* theta) {
  if (row.num_terms == 1) {
    problem->AddResidualBlock(cost, nullptr, &(*theta)[row.param[0]]);
  } else {
    problem->AddResidualBlock(cost, nullptr, &(*theta)[row.param[0]], &(*theta)[row.param[1]]);
  }
}

bool HasPrior(const FitData& d, std::size_t p) {
  return d.identifiable[p] && std::isfinite(d.layout.center[p]);
}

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

double TotalNll(const FitData& d, const std::vector<double>& theta) {
  double nll = d.constant_nll;
  for (const RowHazard& row : d.free_rows) nll += RowNll(row, row.Hazard(theta));
  return nll + PriorPenalty(d, theta);
}

namespace {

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

}  // namespace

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

}  // namespace riskplan::calibration::internal
