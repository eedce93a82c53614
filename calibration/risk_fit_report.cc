// A fit's reading for the planner (ToRiskModelOptions), its calibration table and its reports.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "riskplan/calibration/internal/risk_hazard.h"
#include "riskplan/calibration/risk_fit.h"

namespace riskplan::calibration {

using internal::Fmt;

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
    std::string interval = "[";  // piece by piece, as in ToString(Cell): GCC 12's false -Wrestrict
    interval += Fmt(p.lower_95, 4);
    interval += ", ";
    interval += Fmt(p.upper_95, 4);
    interval += "]";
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
