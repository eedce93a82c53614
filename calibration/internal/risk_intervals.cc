#include "riskplan/calibration/internal/risk_intervals.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace riskplan::calibration::internal {
namespace {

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

}  // namespace

void ComputeWaldIntervals(const FitData& d, const FitOptions& options,
                          const std::vector<double>& theta, FitSummary* fit) {
  FitSummary& s = *fit;
  const Layout& l = d.layout;
  const std::size_t num_params = l.names.size();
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

void ComputeProfileIntervals(const FitData& d, const FitOptions& options,
                             const std::vector<double>& theta, double nll_min, FitSummary* fit) {
  FitSummary& s = *fit;
  const Layout& l = d.layout;
  const std::size_t num_params = l.names.size();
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
}

}  // namespace riskplan::calibration::internal
