// The hazard models of calibration/risk_fit.h ("default", "scaled", "planner") as linear functions
// of the parameters: the parameter layout of a model and, for each aggregated row, its hazard
// r = offset + sum_k coef[k] * theta[param[k]] and its negative log-likelihood.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/calibration/risk_fit.h"

namespace riskplan::calibration::internal {

inline constexpr int kNoParam = -1;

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

PlannerLayer PlannerLayerOf(const FitOptions& o, const std::vector<double>& fine, int k);

Layout MakeLayout(const FitOptions& o);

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

// The row's hazard under the model of `o`; `fine` are the aggregation edges (model "planner").
RowHazard MakeAnyRowHazard(const FitOptions& o, const Layout& l, const std::vector<double>& fine,
                           const AggregatedRow& row);

// log(1 - exp(-r)) without cancellation for small r.
template <typename T>
T LogCrashProbability(const T& r) {
  using std::expm1;
  using std::log;
  return log(-expm1(-r));
}

// nll(r) = n_s r - n_c log(1 - exp(-r)).
double RowNll(const RowHazard& row, double r);

// The saturated model's nll: crash probability n_c / n in this row alone.
double SaturatedNll(double survived, double crashed);

// `v` with `precision` significant digits, for messages and reports.
std::string Fmt(double v, int precision = 6);

}  // namespace riskplan::calibration::internal
