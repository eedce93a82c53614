// The closed loop of the `calibration` experiment, as library calls: a mission
// flown through the simulator's API (sim/mission.h) with given risk parameters, its traversal
// records read back from its flight log (the same reader `riskplan calibrate` uses), and the fit
// of training records into the planner's p_n and height prior.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/calibration/risk_fit.h"
#include "riskplan/framework/experiment.h"
#include "riskplan/maps/world.h"
#include "riskplan/planners/risk_model.h"
#include "riskplan/sim/mission.h"

namespace riskplan::experiments {

// What shapes a mission of the experiment besides its seed and risk parameters.
struct LoopSettings {
  sim::Strategy strategy = sim::Strategy::kPrior;
  int goals = 5;
  double cruise_speed_in_meters_per_second = 3.0;
  double gust_sigma_in_meters_per_second = 1.0;
  double goal_timeout_in_seconds = 120.0;
  // The stated cost of one crash, metres of flight: the strategy's risk_weight, so that the
  // planner flies lambda = crash_cost x risk_scale (sim/strategy.h).
  double crash_cost = 500.0;
  std::int64_t max_expansions = 5000;
  // Every mission flies RiskModelOptions::obstacle_clearance (StrategyParameters).
  bool obstacle_clearance = true;
};

// The mission's options: the strategy's defaults, or `risk`'s p_n and height prior when non-null
// (the same substitution as `riskplan fly --risk-params`). Throws ExperimentError naming the
// field on invalid settings.
sim::MissionOptions LoopMissionOptions(const LoopSettings& settings, std::uint64_t seed,
                                       const RiskModelOptions* risk);

struct LoopMission {
  sim::MissionSummary summary;
  std::vector<calibration::TraversalRecord> records;  // flight id = `flight`
  std::vector<std::string> messages;                  // the log reader's remarks
  // The log's crash record (empty and NaN without a crash): what was hit, at what altitude, how
  // far from the planned path; the class is summary.crash_attribution.
  std::string crash_nearest;
  double crash_altitude_in_meters = std::numeric_limits<double>::quiet_NaN();
  double crash_cross_track_in_meters = std::numeric_limits<double>::quiet_NaN();
  // Per reached goal: sums over the goals reached (traversal time, energy, distance).
  int goals_attempted = 0;
  double reached_time_in_seconds = 0.0;
  double reached_energy_in_joules = 0.0;
  double reached_distance_in_meters = 0.0;
};

// Flies one mission. The flight log goes to a temporary file (removed afterwards) and is read back
// into records. Throws ExperimentError for bad input (Mission::Create's message) and
// std::runtime_error when the log cannot be written or read.
LoopMission FlyLoopMission(const maps::World& world, const sim::MissionOptions& options,
                           std::int64_t flight);

// The risk options the strategy of `settings` flies with its defaults (its preset, p_n and prior;
// strategy risk: the prior averaged over altitude): the hand-set values calibration starts from.
RiskModelOptions StrategyRiskOptions(const LoopSettings& settings);

// "0,3,6" -> {0, 3, 6}; throws ExperimentError naming `field` when not increasing numbers.
std::vector<double> ParseBands(const std::string& text, const std::string& field);

// The planner's parameters from a fit (calibration::ToRiskModelOptions); parameters the data
// cannot identify keep `fallback`'s values (one note each). With `upper_limits`, every
// identifiable parameter takes its 95% upper limit instead of the estimate (a cautious reading).
// False without a usable estimate (*error says why).
bool FittedRiskOptions(const calibration::FitSummary& fit, const RiskModelOptions& fallback,
                       bool upper_limits, RiskModelOptions* out, std::vector<std::string>* notes,
                       std::string* error);

// "0:0.2 3:0.1" (band edge: probability) for CSV cells.
std::string DescribePrior(const HeightPrior& prior);

// The summary of the calibration experiment (calibration_summary.cc).
SummaryOutput SummariseCalibration(const SummaryInput& input);

}  // namespace riskplan::experiments
