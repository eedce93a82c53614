#include "riskplan/experiments/calibration_loop.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "riskplan/calibration/flight_log_records.h"
#include "riskplan/core/io/temporaries.h"
#include "riskplan/flightlog/flight_log.h"
#include "riskplan/framework/experiment.h"

namespace riskplan::experiments {
namespace {

// A fresh path in the temporary directory, unique per process and call.
std::string TemporaryLogPath() {
  static std::atomic<int> counter{0};
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  return (dir / ("riskplan-calibration-" + std::to_string(getpid()) + "-" +
                 std::to_string(counter.fetch_add(1)) + ".log"))
      .string();
}

}  // namespace

sim::MissionOptions LoopMissionOptions(const LoopSettings& s, std::uint64_t seed,
                                       const RiskModelOptions* risk) {
  sim::MissionOptions o;
  o.strategy = s.strategy;
  o.num_goals = s.goals;
  o.follower.cruise_speed_in_meters_per_second = s.cruise_speed_in_meters_per_second;
  o.wind.gust_sigma_in_meters_per_second = s.gust_sigma_in_meters_per_second;
  o.goal_timeout_in_seconds = s.goal_timeout_in_seconds;
  o.planner.max_expansions = s.max_expansions;
  o.seed = seed;
  o.strategy_parameters.risk_weight = s.crash_cost;
  o.strategy_parameters.obstacle_clearance = s.obstacle_clearance;
  if (risk != nullptr) {
    o.strategy_parameters.neighbour_risk = risk->neighbour_risk;
    o.strategy_parameters.height_prior = risk->height_prior;
    o.strategy_parameters.risk_scale = risk->risk_scale;
  }
  std::string error;
  if (!o.IsValid(&error)) throw ExperimentError("invalid mission settings: " + error);
  return o;
}

LoopMission FlyLoopMission(const maps::World& world, const sim::MissionOptions& options,
                           std::int64_t flight) {
  std::string error;
  std::unique_ptr<sim::Mission> mission = sim::Mission::Create(world, options, &error);
  if (!mission)
    throw ExperimentError("mission (seed " + std::to_string(options.seed) + "): " + error);
  const std::string path = TemporaryLogPath();
  // Removed at the end of the flight, and by the signal handler if the process is ended first.
  RegisterTemporary(path);
  struct Remove {
    std::string path;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
      UnregisterTemporary(path);
    }
  } remove{path};
  LoopMission out;
  {
    std::unique_ptr<sim::FlightLogWriter> log = sim::FlightLogWriter::Open(path, &error);
    if (!log) throw std::runtime_error(error);
    mission->WriteLogHeader(log.get(), {{"program", "riskplan experiment calibration"}});
    out.summary = mission->Run(log.get(), {});
    if (!log->ok()) throw std::runtime_error(log->error());
  }
  calibration::FlightLogFileReport report;
  if (!calibration::ReadFlightLogRecords(path, flight, &out.records, &report, &error)) {
    throw std::runtime_error(error);
  }
  out.messages = report.messages;
  out.crash_nearest = report.crash_nearest;
  out.crash_altitude_in_meters = report.crash_altitude_in_meters;
  out.crash_cross_track_in_meters = report.crash_cross_track_in_meters;
  for (const sim::GoalSummary& g : out.summary.goals) {
    if (g.outcome == sim::GoalOutcome::kNotAttempted) continue;
    ++out.goals_attempted;
    if (g.outcome != sim::GoalOutcome::kReached) continue;
    out.reached_time_in_seconds += g.traversal_time_in_seconds;
    out.reached_energy_in_joules += g.energy_in_joules;
    out.reached_distance_in_meters += g.distance_flown_in_meters;
  }
  return out;
}

std::vector<double> ParseBands(const std::string& text, const std::string& field) {
  std::vector<double> bands;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) {
      throw ExperimentError("--" + field + ": '" + item + "' is not a number (in '" + text + "')");
    }
    if (!bands.empty() && !(v > bands.back())) {
      throw ExperimentError("--" + field + ": '" + text + "' must be increasing");
    }
    bands.push_back(v);
  }
  if (bands.empty()) throw ExperimentError("--" + field + ": no band edges in '" + text + "'");
  return bands;
}

RiskModelOptions StrategyRiskOptions(const LoopSettings& settings) {
  const sim::MissionOptions o = LoopMissionOptions(settings, 1, nullptr);
  return sim::MakeStrategy(settings.strategy, o.strategy_parameters).risk;
}

bool FittedRiskOptions(const calibration::FitSummary& fit, const RiskModelOptions& fallback,
                       bool upper_limits, RiskModelOptions* out, std::vector<std::string>* notes,
                       std::string* error) {
  if (!upper_limits) return calibration::ToRiskModelOptions(fit, fallback, out, notes, error);
  calibration::FitSummary cautious = fit;
  for (calibration::ParameterEstimate& p : cautious.parameters) {
    if (p.status != calibration::ParameterStatus::kNotIdentifiable && std::isfinite(p.upper_95)) {
      p.estimate = p.upper_95;
    }
  }
  if (!calibration::ToRiskModelOptions(cautious, fallback, out, notes, error)) return false;
  if (notes) notes->push_back("every identifiable parameter at its 95% upper limit");
  return true;
}

std::string DescribePrior(const HeightPrior& prior) {
  std::ostringstream s;
  for (std::size_t i = 0; i < prior.probability.size(); ++i) {
    if (i > 0) s << " ";
    // Shortest round-trip text: the summary's calibrated.yaml reads these values back.
    s << Table::Cell(prior.min_altitude_in_meters[i]) << ":" << Table::Cell(prior.probability[i]);
  }
  return s.str();
}

}  // namespace riskplan::experiments
