// `riskplan experiment strategies`: thesis ch. 6.2.1, fig. 6.2 — the five planner strategies
// (sim/strategy.h: 2d, 3d, risk, prior, smooth) over many missions of N random goals in the
// default world. Run r is one mission seed (derived from the master seed and r): it fixes the
// goals, the camera noise and the gusts, and all five strategies fly it, so their goals are the
// same. A crash ends a mission (as in the thesis), so strategies attempt different numbers of
// goals; the comparisons of time, energy, cost and expansions are therefore paired: over the goals
// (run, index) that both strategies of a claim reached.
//
// Tables: missions.csv (one row per run x strategy) and goals.csv (one row per run x strategy x
// attempted goal). Only the latency and wall-clock columns are timing columns.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/flight_runs.h"
#include "riskplan/experiments/internal/strategies.h"

namespace riskplan::experiments {
namespace {

// The strategies named in --strategies (comma-separated), in the order of fig. 6.2's bars.
std::vector<sim::Strategy> ChosenStrategies(const std::string& list) {
  std::vector<sim::Strategy> chosen;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    sim::Strategy s;
    std::string error;
    if (!EnumFromString(name, &s, &error, "strategy")) {
      throw ExperimentError("--strategies: " + error);
    }
    chosen.push_back(s);
  }
  std::vector<sim::Strategy> ordered;
  for (sim::Strategy s : kStrategies) {
    if (std::find(chosen.begin(), chosen.end(), s) != chosen.end()) ordered.push_back(s);
  }
  if (ordered.empty()) throw ExperimentError("--strategies names no strategy");
  return ordered;
}

void RunStrategies(ExperimentContext& ctx) {
  const maps::World world = LoadWorldOrThrow(ctx.String("world"));
  const std::vector<sim::Strategy> strategies = ChosenStrategies(ctx.String("strategies"));
  FlightConfig base;
  base.planner = ctx.String("planner");
  base.goals = static_cast<int>(ctx.quick() ? std::min<std::int64_t>(ctx.Int("goals"), 2)
                                            : ctx.Int("goals"));
  base.max_expansions = ctx.Int("max-expansions");
  ApplyPresetParameters(ctx, &base);
  base.small_camera = ctx.quick();
  if (ctx.quick()) base.goal_timeout_in_seconds = 60.0;
  if (base.goals < 1) throw ExperimentError("--goals must be >= 1");
  Table& missions = ctx.table("missions", {{"mission_seed"},
                                           {"strategy"},
                                           {"planner"},
                                           {"goals"},
                                           {"status"},
                                           {"goals_reached"},
                                           {"goals_timed_out"},
                                           {"goals_attempted"},
                                           {"crashes"},
                                           {"crash_cause"},
                                           {"crash_class"},
                                           {"max_cross_track_m"},
                                           {"simulated_time_s"},
                                           {"energy_j"},
                                           {"distance_m"},
                                           {"time_per_goal_s"},
                                           {"energy_per_goal_j"},
                                           {"plans"},
                                           {"failed_plans"},
                                           {"expansions"},
                                           {"path_cost"},
                                           {"staged_plans_solved"},
                                           {"pose_path_plans"},
                                           {"budget_stopped_plans"},
                                           {"log_crashes"},
                                           {"log_goals_reached"},
                                           {"latency_median_s", true},
                                           {"latency_p95_s", true},
                                           {"cpu_time_s", true}});
  Table& goals = ctx.table("goals", {{"strategy"},
                                     {"goal"},
                                     {"outcome"},
                                     {"time_s"},
                                     {"energy_j"},
                                     {"distance_m"},
                                     {"straight_m"},
                                     {"plans"},
                                     {"expansions"},
                                     {"first_plan_cost"}});
  ctx.SetWorkUnits(static_cast<std::int64_t>(ctx.MyRuns().size() * strategies.size()));
  for (int run : ctx.MyRuns()) {
    FlightConfig c = base;
    c.seed = ctx.RunSeed(run);
    for (sim::Strategy strategy : strategies) {
      c.strategy = strategy;
      const FlightResult f = FlyMission(world, MakeFlightOptions(c));
      const sim::MissionSummary& s = f.summary;
      sim::EndRecord end;
      const bool complete = f.log.End(&end);
      const std::string name(EnumToString(strategy));
      // Which stage's path the staged pipeline flew: smoothness is priced only on a pose path.
      std::int64_t staged_solved = 0, pose_paths = 0, budget_stopped = 0;
      for (const ReplanSample& r : f.replans) {
        staged_solved += !r.path_graph.empty();
        pose_paths += r.path_graph == "pose";
        budget_stopped += r.stage_budget_exhausted;
      }
      AddRunRow(missions, run,
                {Table::Cell(std::to_string(c.seed)),
                 Table::Cell(name),
                 Table::Cell(c.planner),
                 Table::Cell(c.goals),
                 Table::Cell(std::string(EnumToString(s.status))),
                 Table::Cell(s.goals_reached),
                 Table::Cell(s.goals_timed_out),
                 Table::Cell(GoalsAttempted(s)),
                 Table::Cell(s.crashes),
                 Table::Cell(s.crash_cause.empty() ? std::string("none") : s.crash_cause),
                 Table::Cell(s.crash_attribution),
                 Table::Cell(s.max_cross_track_in_meters),
                 Table::Cell(s.simulated_time_in_seconds),
                 Table::Cell(s.energy_in_joules),
                 Table::Cell(s.distance_flown_in_meters),
                 Table::Cell(MeanTimePerReachedGoal(s)),
                 Table::Cell(MeanEnergyPerReachedGoal(s)),
                 Table::Cell(s.plans),
                 Table::Cell(s.failed_plans),
                 Table::Cell(s.expansions),
                 Table::Cell(s.path_cost),
                 Table::Cell(staged_solved),
                 Table::Cell(pose_paths),
                 Table::Cell(budget_stopped),
                 Table::Cell(static_cast<std::int64_t>(f.log.Crashes().size())),
                 Table::Cell(complete ? end.goals_reached : -1),
                 Table::Cell(s.latency_median_in_seconds),
                 Table::Cell(s.latency_p95_in_seconds),
                 Table::Cell(s.cpu_time_in_seconds)});
      for (const sim::GoalSummary& g : s.goals) {
        if (g.outcome == sim::GoalOutcome::kNotAttempted) continue;
        AddRunRow(
            goals, run,
            {Table::Cell(name), Table::Cell(g.index),
             Table::Cell(std::string(EnumToString(g.outcome))),
             Table::Cell(g.traversal_time_in_seconds), Table::Cell(g.energy_in_joules),
             Table::Cell(g.distance_flown_in_meters), Table::Cell(g.straight_distance_in_meters),
             Table::Cell(g.plans), Table::Cell(g.expansions), Table::Cell(g.first_plan_cost)});
      }
      ctx.UnitDone();
    }
  }
}

}  // namespace

Experiment MakeStrategiesExperiment() {
  Experiment e;
  e.name = "strategies";
  e.description =
      "fig. 6.2: the five strategies (2d, 3d, risk, prior, smooth) over random missions: time, "
      "energy, failures, cost, expansions";
  e.default_runs = 20;
  e.quick_runs = 2;
  e.parameters = {
      {"world", ParameterSpec::Type::kString, "default", "built-in world"},
      {"goals", ParameterSpec::Type::kInt, "25", "goals per mission (--quick: at most 2)"},
      {"planner", ParameterSpec::Type::kString, "staged",
       "search algorithm: " + riskplan::PlannerNames(riskplan::PlannerUse::kMission)},
      {"max-expansions", ParameterSpec::Type::kInt, "5000", "expansion budget of one plan"},
      {"strategies", ParameterSpec::Type::kString, "2d,3d,risk,prior,smooth",
       "the strategies to fly, comma-separated (claims that need a missing one say n/a)"},
  };
  for (ParameterSpec& p : PresetParameters()) e.parameters.push_back(std::move(p));
  e.run = RunStrategies;
  e.summarise = SummariseStrategies;
  return e;
}

}  // namespace riskplan::experiments
