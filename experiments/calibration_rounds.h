// The rounds of the calibration loop (calibration_experiment.cc), as pure functions: the
// parameters a round flies, the exploration of each training mission around them, the check of a
// fitted model against the crashes of the round's own missions, the acceptance of a round and the
// limited step toward its fit.
//
// Parameters (LoopParameters) are those of fit model `planner` (calibration/risk_fit.h): p_n,
// one factor m_b per fitted band on the hand-set prior of every metre of the band, and the risk
// scale s (crash hazard = s x risk; lambda = crash cost x s). The hand-set
// values are p_n0 (the strategy's) and m_b = 1; "mis-set" is p_n = 0 and m_b = 0, i.e. no
// neighbourhood term and a zero prior: strategy `risk`'s blindness.
//
// Exploration (ExploreParameters), per training mission, from a seed:
//   every parameter theta is flown as theta * f with log f uniform in [-log F, log F]
//   (ExplorationOptions::factor F; F = 1: none), independently per parameter;
//   with blind legs on, mission k of the loop flies band (k mod (B + 1)) blind (its factor set to
//   0, so the planner enters that band's unknown cells at no prior cost), k mod (B + 1) = B: none.
//   Every band is thus flown blind in one mission of each B + 1.
//
// The check (PredictCrashes): with crash probability h_i for traversal i under the model, the
// number of crashes is a sum of independent Bernoulli(h_i) given the cells entered: its exact
// Poisson-binomial distribution is computed by convolution, and the 95 % predictive interval is
// [lo, hi] with lo the smallest k whose CDF exceeds 0.025 and hi the smallest k whose CDF reaches
// 0.975 (so P(X < lo) <= 0.025 and P(X > hi) <= 0.025).
//
// Acceptance (JudgeRound): a round is accepted only if its fit has an estimate and the observed
// crashes of the round's own missions lie in that interval. An accepted round moves the parameters
// toward the fit by at most max_step times each parameter's hand-set value (LimitStep); a rejected
// round keeps them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/calibration/risk_fit.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan::experiments {

struct LoopParameters {
  double neighbour_risk = 0.0;      // p_n
  std::vector<double> prior_scale;  // m_b, one per fitted band
  // s: crash hazard per unit of the planner's risk (RiskModelOptions::risk_scale); the planner
  // flies lambda = crash cost x s. 1 at the hand-set and the mis-set start.
  double risk_scale = 1.0;

  // "p_n 0.5; m 1 0.8 0.3" (no comma: it goes into CSV cells)
  std::string Describe() const;
};

// p_n0 of `planner_form` and m_b = 1 for each of `bands` bands.
LoopParameters HandSetParameters(const RiskModelOptions& planner_form, int bands);
// p_n = 0 and m_b = 0.
LoopParameters MisSetParameters(int bands);

// The parameters as a model-`planner` fit summary (every parameter estimated at its value), so
// that calibration::ToRiskModelOptions and PredictedCrashProbability apply to them. `options`
// gives the bands and the planner form (its model is set to planner).
calibration::FitSummary ParametersAsModel(const LoopParameters& p,
                                          const calibration::FitOptions& options);
// The planner's risk options for the parameters: p_n, and m_b times the hand-set prior of every
// metre (calibration::ToRiskModelOptions with `hand_set` as the fallback). False with *error
// when the options are invalid.
bool ParametersToRiskOptions(const LoopParameters& p, const calibration::FitOptions& options,
                             const RiskModelOptions& hand_set, RiskModelOptions* out,
                             std::string* error);
// The parameters of a model-`planner` fit: estimates, and hand-set values for parameters the data
// cannot identify. False without an estimate.
bool ParametersFromFit(const calibration::FitSummary& fit, const LoopParameters& hand_set,
                       LoopParameters* out);

// The parameters a planner's risk options correspond to: their p_n, and per band the ratio of
// their prior to the hand-set one (options.planner_form) at the band's lower edge (1 where the
// hand-set prior is 0). The inverse of ParametersToRiskOptions where no metre was clipped at 1.
LoopParameters ParametersFromRiskOptions(const RiskModelOptions& flown,
                                         const calibration::FitOptions& options);

struct ExplorationOptions {
  double factor = 2.0;     // F >= 1: each parameter times a log-uniform factor in [1/F, F]
  bool blind_legs = true;  // one band flown blind in B of every B + 1 missions (file comment)

  bool IsValid(std::string* error) const;  // names the field
};

struct ExploredMission {
  LoopParameters parameters;
  int blind_band = -1;  // the band flown with factor 0, -1 none
};

// The parameters mission `mission_index` of the loop flies around `base`; the random factors come
// from `seed` alone (same seed, same factors).
ExploredMission ExploreParameters(const LoopParameters& base, const ExplorationOptions& options,
                                  std::uint64_t seed, int mission_index);

// Moves each parameter from `from` toward `to` by at most max_step times its value in `hand_set`
// (max_step > 0), never below 0.
LoopParameters LimitStep(const LoopParameters& from, const LoopParameters& to,
                         const LoopParameters& hand_set, double max_step);

// Crash probability and number of traversals of one group of identical traversals.
struct PredictedGroup {
  double probability = 0.0;
  std::int64_t traversals = 0;
};

struct CrashPrediction {
  double expected = 0.0;  // sum of n h
  double sd = 0.0;        // sqrt(sum of n h (1 - h))
  std::int64_t low_95 = 0;
  std::int64_t high_95 = 0;
  std::int64_t observed = 0;
  bool inside = false;  // low_95 <= observed <= high_95
  std::string method = "poisson-binomial (exact convolution); central 95 %";
};

// The Poisson-binomial predictive interval of the crash count of `groups` (file comment), with
// `observed` placed against it.
CrashPrediction PredictCrashes(const std::vector<PredictedGroup>& groups, std::int64_t observed);
// Appends the groups of `records` under `model` (aggregated with AggregationEdges(model.options))
// and adds their crashes to *observed, so that missions flown with different parameters can be
// predicted together. False with *error for invalid records.
bool AppendPredictedGroups(const calibration::FitSummary& model,
                           const std::vector<calibration::TraversalRecord>& records,
                           std::vector<PredictedGroup>* groups, std::int64_t* observed,
                           std::string* error);
// The groups of `records` under `model` (aggregated with AggregationEdges(model.options)), and
// the observed crashes among them. False with *error for invalid records.
bool PredictRecordCrashes(const calibration::FitSummary& model,
                          const std::vector<calibration::TraversalRecord>& records,
                          CrashPrediction* out, std::string* error);

struct RoundDecision {
  bool accepted = false;
  std::string reason;  // "accepted: observed 4; predicted 3.2; 95 % interval [1 7]" or why not
};
RoundDecision JudgeRound(const calibration::FitSummary& fit, const CrashPrediction& own_missions);

}  // namespace riskplan::experiments
