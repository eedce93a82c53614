#include "riskplan/experiments/flight_runs.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>

#include "riskplan/core/io/temporaries.h"
#include "riskplan/framework/experiment.h"
#include "riskplan/maps/world_file.h"

namespace riskplan::experiments {
namespace {

// A fresh path in the temporary directory, unique per process and call.
std::string TemporaryLogPath() {
  static std::atomic<int> counter{0};
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  return (dir / ("riskplan-flight-" + std::to_string(getpid()) + "-" +
                 std::to_string(counter.fetch_add(1)) + ".log"))
      .string();
}

}  // namespace

sim::MissionOptions MakeFlightOptions(const FlightConfig& c) {
  sim::MissionOptions o;
  o.strategy = c.strategy;
  o.strategy_parameters = sim::StrategyParameters::ForPresets(c.risk_preset, c.cost_preset);
  o.map_sensor = sim::MapSensorForPreset(c.risk_preset);
  o.planner.planner = c.planner;
  o.planner.max_expansions = c.max_expansions;
  if (c.replan_rate_in_hertz > 0) {
    o.planner.rate_in_hertz = c.replan_rate_in_hertz;
    o.planner.incremental_rate_in_hertz = c.replan_rate_in_hertz;
  }
  o.num_goals = c.goals;
  o.seed = c.seed;
  o.goal_timeout_in_seconds = c.goal_timeout_in_seconds;
  if (c.small_camera) {
    o.camera.width_in_pixels = 32;
    o.camera.height_in_pixels = 24;
  }
  o.start = c.start;
  o.goals = c.explicit_goals;
  std::string error;
  if (!o.IsValid(&error)) throw ExperimentError("invalid mission settings: " + error);
  return o;
}

FlightResult FlyMission(const maps::World& world, const sim::MissionOptions& options,
                        const PlanHook& hook) {
  std::string error;
  std::unique_ptr<sim::Mission> mission = sim::Mission::Create(world, options, &error);
  if (!mission) {
    throw ExperimentError("mission (world " + world.name + ", seed " +
                          std::to_string(options.seed) + "): " + error);
  }
  FlightResult out;
  out.goals = mission->goals();
  out.start = mission->start();
  const sim::Mission& flown = *mission;
  mission->SetPlanObserver([&](int goal, const sim::ReplanInput& in, const sim::PlanResult& r) {
    ReplanSample s;
    s.goal = goal;
    s.time_in_seconds = in.time_in_seconds;
    s.trigger = std::string(EnumToString(r.trigger));
    s.status = std::string(EnumToString(r.summary.status));
    s.expansions = r.summary.expansions;
    s.changed_cells = static_cast<std::int64_t>(in.changed_cells.size());
    s.cost = r.summary.solved() ? r.summary.cost : 0.0;
    s.start_repaired = r.start_repaired;
    s.latency_in_seconds = r.wall_time_in_seconds;
    for (const StageSummary& st : r.summary.stages) {
      if (st.status == SearchStatus::kSolved) s.path_graph = st.graph;
      if (st.status == SearchStatus::kBudgetExhausted) s.stage_budget_exhausted = true;
    }
    out.replans.push_back(std::move(s));
    if (hook) hook(flown, goal, in, r);
  });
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
  {
    std::unique_ptr<sim::FlightLogWriter> log = sim::FlightLogWriter::Open(path, &error);
    if (!log) throw std::runtime_error(error);
    mission->WriteLogHeader(log.get(), {{"program", "riskplan experiment"}});
    out.summary = mission->Run(log.get(), {});
    if (!log->ok()) throw std::runtime_error(log->error());
  }
  if (!sim::ReadFlightLog(path, &out.log, &error)) throw std::runtime_error(error);
  return out;
}

std::vector<Column> ObstacleColumns() {
  return {{"label"}, {"cx_m"}, {"cy_m"}, {"cz_m"}, {"sx_m"}, {"sy_m"}, {"sz_m"}, {"yaw_rad"}};
}

void AddObstacleRows(Table& table, int run, const sim::FlightLog& log) {
  for (const sim::BoxRecord& b : log.Boxes()) {
    AddRunRow(
        table, run,
        {Table::Cell(b.label), Table::Cell(b.cx_m), Table::Cell(b.cy_m), Table::Cell(b.cz_m),
         Table::Cell(b.sx_m), Table::Cell(b.sy_m), Table::Cell(b.sz_m), Table::Cell(b.yaw_rad)});
  }
}

void AddTrajectoryRows(Table& table, int run, const std::string& label, const sim::FlightLog& log,
                       double rate_in_hertz) {
  double next = -1.0;
  for (const sim::StateRecord& st : log.States()) {
    if (st.time_s + 1e-9 < next) continue;
    next = st.time_s + 1.0 / rate_in_hertz;
    AddRunRow(table, run,
              {Table::Cell(label), Table::Cell(st.time_s), Table::Cell(st.x_m), Table::Cell(st.y_m),
               Table::Cell(st.z_m)});
  }
}

double MeanTimePerReachedGoal(const sim::MissionSummary& s) {
  double sum = 0.0;
  int n = 0;
  for (const sim::GoalSummary& g : s.goals) {
    if (g.outcome != sim::GoalOutcome::kReached) continue;
    sum += g.traversal_time_in_seconds;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

double MeanEnergyPerReachedGoal(const sim::MissionSummary& s) {
  double sum = 0.0;
  int n = 0;
  for (const sim::GoalSummary& g : s.goals) {
    if (g.outcome != sim::GoalOutcome::kReached) continue;
    sum += g.energy_in_joules;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

int GoalsAttempted(const sim::MissionSummary& s) {
  int n = 0;
  for (const sim::GoalSummary& g : s.goals) n += g.outcome != sim::GoalOutcome::kNotAttempted;
  return n;
}

std::vector<ParameterSpec> PresetParameters() {
  const FlightConfig defaults;
  return {
      {"risk-preset", ParameterSpec::Type::kString, std::string(EnumToString(defaults.risk_preset)),
       "cell-risk formula and map sensor model: " + EnumValidValues<RiskPreset>() +
           " (reference: PX4-Avoidance's global_planner; thesis: ch. 5.1.3)"},
      {"cost-preset", ParameterSpec::Type::kString, std::string(EnumToString(defaults.cost_preset)),
       "distance and turn costs: " + EnumValidValues<sim::CostPreset>() +
           " (2017: c_u 5, smooth 20, switch 3; thesis-era: c_u 3, smooth 10, switch 1)"},
  };
}

void ApplyPresetParameters(const ExperimentContext& ctx, FlightConfig* config) {
  std::string error;
  if (!EnumFromString(ctx.String("risk-preset"), &config->risk_preset, &error, "risk preset")) {
    throw ExperimentError("--risk-preset: " + error);
  }
  if (!EnumFromString(ctx.String("cost-preset"), &config->cost_preset, &error, "cost preset")) {
    throw ExperimentError("--cost-preset: " + error);
  }
}

std::string PresetText(const std::map<std::string, std::string>& parameters) {
  const FlightConfig defaults;
  auto value = [&](const std::string& name, std::string_view fallback) {
    const auto it = parameters.find(name);
    return it == parameters.end() ? std::string(fallback) : it->second;
  };
  return "risk preset `" + value("risk-preset", EnumToString(defaults.risk_preset)) +
         "`, cost preset `" + value("cost-preset", EnumToString(defaults.cost_preset)) + "`";
}

}  // namespace riskplan::experiments
