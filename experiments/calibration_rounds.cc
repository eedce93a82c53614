#include "riskplan/experiments/calibration_rounds.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace riskplan::experiments {
namespace {

namespace cal = riskplan::calibration;

std::string Num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

cal::ParameterEstimate Estimated(const std::string& name, double value) {
  cal::ParameterEstimate p;
  p.name = name;
  p.status = cal::ParameterStatus::kEstimated;
  p.estimate = value;
  return p;
}

double Step(double from, double to, double limit) {
  return std::max(0.0, from + std::clamp(to - from, -limit, limit));
}

}  // namespace

std::string LoopParameters::Describe() const {
  std::ostringstream s;
  s << "p_n " << Num(neighbour_risk) << "; m";
  for (double m : prior_scale) s << " " << Num(m);
  s << "; s " << Num(risk_scale);
  return s.str();
}

LoopParameters HandSetParameters(const RiskModelOptions& planner_form, int bands) {
  LoopParameters p;
  p.neighbour_risk = planner_form.neighbour_risk;
  p.prior_scale.assign(static_cast<std::size_t>(bands), 1.0);
  return p;
}

LoopParameters MisSetParameters(int bands) {
  LoopParameters p;
  p.prior_scale.assign(static_cast<std::size_t>(bands), 0.0);
  return p;
}

cal::FitSummary ParametersAsModel(const LoopParameters& p, const cal::FitOptions& options) {
  cal::FitSummary s;
  s.status = cal::FitStatus::kConverged;
  s.options = options;
  s.options.model = cal::RiskFitModel::kPlanner;
  // With the risk scale, the fit's terms are q = s p_n and c_b = s m_b (risk_fit.h).
  const double scale = options.fit_risk_scale ? p.risk_scale : 1.0;
  if (options.fit_risk_scale) s.parameters.push_back(Estimated("risk_scale", p.risk_scale));
  s.parameters.push_back(Estimated("neighbour_risk", scale * p.neighbour_risk));
  for (std::size_t b = 0; b < p.prior_scale.size(); ++b) {
    s.parameters.push_back(
        Estimated("prior_scale[" + std::to_string(b) + "]", scale * p.prior_scale[b]));
  }
  return s;
}

bool ParametersToRiskOptions(const LoopParameters& p, const cal::FitOptions& options,
                             const RiskModelOptions& hand_set, RiskModelOptions* out,
                             std::string* error) {
  if (p.prior_scale.size() != options.band_min_altitude_in_meters.size()) {
    if (error)
      *error = "parameters have " + std::to_string(p.prior_scale.size()) + " band factors for " +
               std::to_string(options.band_min_altitude_in_meters.size()) + " bands";
    return false;
  }
  return cal::ToRiskModelOptions(ParametersAsModel(p, options), hand_set, out, nullptr, error);
}

bool ParametersFromFit(const cal::FitSummary& fit, const LoopParameters& hand_set,
                       LoopParameters* out) {
  if (!fit.HasEstimate() || fit.options.model != cal::RiskFitModel::kPlanner) return false;
  LoopParameters p = hand_set;
  p.risk_scale = fit.Value("risk_scale", 1.0);
  const double s = p.risk_scale;
  p.neighbour_risk = fit.Value("neighbour_risk", s * hand_set.neighbour_risk) / s;
  for (std::size_t b = 0; b < p.prior_scale.size(); ++b) {
    p.prior_scale[b] =
        fit.Value("prior_scale[" + std::to_string(b) + "]", s * hand_set.prior_scale[b]) / s;
  }
  *out = p;
  return true;
}

LoopParameters ParametersFromRiskOptions(const RiskModelOptions& flown,
                                         const cal::FitOptions& options) {
  LoopParameters p;
  p.neighbour_risk = flown.neighbour_risk;
  p.risk_scale = flown.risk_scale;
  for (double edge : options.band_min_altitude_in_meters) {
    const double hand = options.planner_form.height_prior.At(edge);
    p.prior_scale.push_back(hand > 0.0 ? flown.height_prior.At(edge) / hand : 1.0);
  }
  return p;
}

bool ExplorationOptions::IsValid(std::string* error) const {
  if (!(factor >= 1.0 && factor <= 100.0)) {
    if (error) *error = "exploration factor = " + Num(factor) + " must be in [1, 100]";
    return false;
  }
  return true;
}

ExploredMission ExploreParameters(const LoopParameters& base, const ExplorationOptions& options,
                                  std::uint64_t seed, int mission_index) {
  ExploredMission m;
  m.parameters = base;
  std::mt19937_64 random(seed);
  const double spread = std::log(options.factor);
  std::uniform_real_distribution<double> log_factor(-spread, spread);
  // Drawn for every parameter even when F = 1, so the stream does not depend on the options.
  m.parameters.neighbour_risk *= std::exp(log_factor(random));
  for (double& s : m.parameters.prior_scale) s *= std::exp(log_factor(random));
  m.parameters.risk_scale *= std::exp(log_factor(random));
  const int bands = static_cast<int>(base.prior_scale.size());
  if (options.blind_legs && bands > 0) {
    const int slot = mission_index % (bands + 1);
    if (slot < bands) {
      m.blind_band = slot;
      m.parameters.prior_scale[static_cast<std::size_t>(slot)] = 0.0;
    }
  }
  return m;
}

LoopParameters LimitStep(const LoopParameters& from, const LoopParameters& to,
                         const LoopParameters& hand_set, double max_step) {
  LoopParameters p = from;
  p.neighbour_risk =
      Step(from.neighbour_risk, to.neighbour_risk, max_step * hand_set.neighbour_risk);
  for (std::size_t b = 0; b < p.prior_scale.size(); ++b) {
    p.prior_scale[b] =
        Step(from.prior_scale[b], to.prior_scale[b], max_step * hand_set.prior_scale[b]);
  }
  // The scale moves by the same share of its hand-set value (a fitted scale is > 0).
  p.risk_scale = Step(from.risk_scale, to.risk_scale, max_step * hand_set.risk_scale);
  return p;
}

CrashPrediction PredictCrashes(const std::vector<PredictedGroup>& groups, std::int64_t observed) {
  CrashPrediction c;
  c.observed = observed;
  double variance = 0.0;
  for (const PredictedGroup& g : groups) {
    c.expected += g.probability * g.traversals;
    variance += g.probability * (1.0 - g.probability) * g.traversals;
  }
  c.sd = std::sqrt(variance);
  // The distribution is kept up to `cap`; mass above it (far beyond 12 sd) is pooled in the last
  // entry, which never decides the interval's ends.
  const auto cap = static_cast<std::size_t>(std::ceil(c.expected + 12.0 * c.sd + 20.0));
  std::vector<double> pmf{1.0};
  for (const PredictedGroup& g : groups) {
    const double h = std::clamp(g.probability, 0.0, 1.0);
    if (h == 0.0) continue;
    for (std::int64_t t = 0; t < g.traversals; ++t) {
      if (pmf.size() <= cap) pmf.push_back(0.0);
      const std::size_t top = pmf.size() - 1;
      // Pooled top entry: it keeps its mass and gains from below.
      if (pmf.size() > cap) pmf[top] += pmf[top - 1] * h;
      for (std::size_t k = pmf.size() > cap ? top - 1 : top; k >= 1; --k) {
        pmf[k] = pmf[k] * (1.0 - h) + pmf[k - 1] * h;
      }
      pmf[0] *= 1.0 - h;
    }
  }
  double cdf = 0.0;
  bool low_set = false;
  c.high_95 = static_cast<std::int64_t>(pmf.size()) - 1;
  for (std::size_t k = 0; k < pmf.size(); ++k) {
    cdf += pmf[k];
    if (!low_set && cdf > 0.025) {
      c.low_95 = static_cast<std::int64_t>(k);
      low_set = true;
    }
    if (cdf >= 0.975 - 1e-12) {
      c.high_95 = static_cast<std::int64_t>(k);
      break;
    }
  }
  c.inside = c.low_95 <= observed && observed <= c.high_95;
  return c;
}

bool AppendPredictedGroups(const cal::FitSummary& model,
                           const std::vector<cal::TraversalRecord>& records,
                           std::vector<PredictedGroup>* groups, std::int64_t* observed,
                           std::string* error) {
  std::vector<cal::AggregatedRow> rows;
  if (!cal::AggregateRecords(records, cal::AggregationEdges(model.options), &rows, error)) {
    return false;
  }
  for (const cal::AggregatedRow& r : rows) {
    groups->push_back({cal::PredictedCrashProbability(model, r), r.traversals()});
    *observed += r.crashed;
  }
  return true;
}

bool PredictRecordCrashes(const cal::FitSummary& model,
                          const std::vector<cal::TraversalRecord>& records, CrashPrediction* out,
                          std::string* error) {
  std::vector<PredictedGroup> groups;
  std::int64_t observed = 0;
  if (!AppendPredictedGroups(model, records, &groups, &observed, error)) return false;
  *out = PredictCrashes(groups, observed);
  return true;
}

RoundDecision JudgeRound(const cal::FitSummary& fit, const CrashPrediction& own) {
  RoundDecision d;
  if (!fit.HasEstimate()) {
    d.reason = "no estimate (" + std::string(EnumToString(fit.status)) + "): " + fit.message;
    std::replace(d.reason.begin(), d.reason.end(), ',', ';');  // a CSV cell
    std::replace(d.reason.begin(), d.reason.end(), '\n', ' ');
    return d;
  }
  const std::string counts = "observed " + std::to_string(own.observed) + "; predicted " +
                             Num(own.expected) + "; 95 % interval [" + std::to_string(own.low_95) +
                             " " + std::to_string(own.high_95) + "]";
  d.accepted = own.inside;
  d.reason =
      (own.inside ? "accepted: " : "rejected: the fit does not predict its missions: ") + counts;
  return d;
}

}  // namespace riskplan::experiments
