#include "riskplan/calibration/internal/risk_hazard.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>

namespace riskplan::calibration {
namespace internal {
namespace {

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

}  // namespace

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

RowHazard MakeAnyRowHazard(const FitOptions& o, const Layout& l, const std::vector<double>& fine,
                           const AggregatedRow& row) {
  return o.model == RiskFitModel::kPlanner ? MakePlannerRowHazard(o, l, fine, row)
                                           : MakeRowHazard(l, row);
}

double RowNll(const RowHazard& row, double r) {
  double nll = row.survived * r;
  if (row.crashed > 0.0) nll -= row.crashed * LogCrashProbability(r);
  return nll;
}

double SaturatedNll(double survived, double crashed) {
  const double n = survived + crashed;
  double nll = 0.0;
  if (survived > 0.0 && crashed > 0.0) {
    nll = -survived * std::log(survived / n) - crashed * std::log(crashed / n);
  }
  return nll;
}

std::string Fmt(double v, int precision) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

}  // namespace internal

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
  return internal::PlannerLayerOf(o, AggregationEdges(o), row.band).fit_band;
}

}  // namespace riskplan::calibration
