// Simulated missions for the flight experiments (strategies, visual, latency) and `riskplan demo`:
// one mission (sim/mission.h) flown with its flight log captured in memory, so an experiment can
// tabulate every replan (trigger, status, expansions, wall-clock latency), read the trajectory
// back, and check the summary against the log. Missions are a pure function of options and seed
// (sim/README.md); only the latency columns are wall-clock.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "riskplan/experiments/planning_setup.h"
#include "riskplan/flightlog/flight_log.h"
#include "riskplan/framework/experiment.h"
#include "riskplan/maps/world.h"
#include "riskplan/sim/mission.h"

namespace riskplan::experiments {

// What the flight experiments vary; everything else is the simulator's default (sim/mission.h).
struct FlightConfig {
  sim::Strategy strategy = sim::Strategy::kSmooth;
  std::string planner = "staged";  // sim/replanning.h's names
  // The risk formula with its sensor model, and the cost numbers (sim/strategy.h).
  RiskPreset risk_preset = RiskPreset::kReference;
  sim::CostPreset cost_preset = sim::CostPreset::k2017;
  int goals = 25;
  std::uint64_t seed = 1;
  // Small camera (32 x 24 instead of 64 x 48) and a 60 s goal timeout: the --quick configuration.
  bool small_camera = false;
  std::int64_t max_expansions = sim::PlannerChoice{}.max_expansions;
  double goal_timeout_in_seconds = sim::MissionOptions{}.goal_timeout_in_seconds;
  // Replans per simulated second for every planner, static and incremental (0: each policy's
  // default, sim/replanning.h: static at 1 Hz, incremental on every map update).
  double replan_rate_in_hertz = 0.0;
  std::optional<Eigen::Vector3d> start;
  std::vector<Eigen::Vector3d> explicit_goals;
};

sim::MissionOptions MakeFlightOptions(const FlightConfig& config);

// One replan of a mission, as the policy reported it.
struct ReplanSample {
  int goal = 0;
  double time_in_seconds = 0.0;  // simulated
  std::string trigger;           // new-goal, rate, path-blocked, map-update
  std::string status;            // solved, budget-exhausted, no-path, ...
  std::int64_t expansions = 0;
  std::int64_t changed_cells = 0;  // cells of the map update that triggered it
  double cost = 0.0;
  bool start_repaired = false;
  double latency_in_seconds = 0.0;  // wall clock
  // Staged pipeline only (empty otherwise): the graph of the stage whose path was taken ("cell",
  // "pose" or "2d"; empty when no stage solved), and whether a stage ran out of the budget.
  std::string path_graph;
  bool stage_budget_exhausted = false;
};

struct FlightResult {
  sim::MissionSummary summary;
  std::vector<ReplanSample> replans;
  sim::FlightLog log;  // parsed back from the run's flight log
  std::vector<Eigen::Vector3d> goals;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
};

// LoadWorldOrThrow (a built-in world or a world file) is in experiments/planning_setup.h.

// Called after every plan with the mission (whose map() is the map the plan was made on), the
// goal, the policy's input and its result; it must not change the flight.
using PlanHook = std::function<void(const sim::Mission& mission, int goal,
                                    const sim::ReplanInput& input, const sim::PlanResult& result)>;

// Flies one mission. Throws ExperimentError when the options are rejected (message from
// sim::Mission::Create) and std::runtime_error when the log cannot be written or read back.
// `hook` (may be empty) sees every plan, after the ReplanSample is recorded.
FlightResult FlyMission(const maps::World& world, const sim::MissionOptions& options,
                        const PlanHook& hook = {});

// Rows of the world's boxes from the flight log (label, centre, size, yaw), for plots.
std::vector<Column> ObstacleColumns();
void AddObstacleRows(Table& table, int run, const sim::FlightLog& log);
// Positions from the flight log's state records, at most `rate_in_hertz` per simulated second,
// with `label` (strategy or planner) as the first cell: label, time_s, x_m, y_m, z_m.
void AddTrajectoryRows(Table& table, int run, const std::string& label, const sim::FlightLog& log,
                       double rate_in_hertz);

// Per-goal mean traversal time and energy over the reached goals (0 when none was reached).
double MeanTimePerReachedGoal(const sim::MissionSummary& summary);
double MeanEnergyPerReachedGoal(const sim::MissionSummary& summary);
// Goals the mission attempted: reached, timed out or crashed on.
int GoalsAttempted(const sim::MissionSummary& summary);

// The `--risk-preset` (reference | thesis) and `--cost-preset` (2017 | thesis-era) parameters
// every flight experiment declares, defaulting to FlightConfig's (reference, 2017).
std::vector<ParameterSpec> PresetParameters();
// Reads them into `config`; throws ExperimentError naming the parameter on an unknown value.
void ApplyPresetParameters(const ExperimentContext& ctx, FlightConfig* config);
// The presets a result folder was flown with, from its recorded parameters (folders written
// before the parameters existed were flown with the defaults): "risk preset `reference`, cost
// preset `2017`".
std::string PresetText(const std::map<std::string, std::string>& parameters);
// Why the flight experiments default to these presets, for the summaries.
inline constexpr const char* kPresetReason =
    "The defaults are the reference implementation's (PX4-Avoidance global_planner's cell risk "
    "and its effective 2017 costs), the model the simulator is validated on (sim/README.md); "
    "`--cost-preset thesis-era` flies the thesis's own cost numbers, `--risk-preset thesis` its "
    "ch. 5.1.3 formula.";

}  // namespace riskplan::experiments
