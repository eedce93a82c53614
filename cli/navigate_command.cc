// riskplan navigate: unknown-terrain navigation on a MovingAI 2-D map: per
// scenario and planner, an agent that knows nothing (free-space assumption) senses the true map
// within a radius after every move, replans and moves one cell, until it reaches the goal or
// proves it unreachable. Writes a CSV row per problem x planner (self-describing header), then a
// summary table of ratios against the repeated forward A* baseline. The logic lives in
// experiments/navigation_experiment.h; this file parses options and writes records.
#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "riskplan/cli/cli_support.h"
#include "riskplan/cli/commands.h"
#include "riskplan/cli/navigate_3d.h"
#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/map_file.h"
#include "riskplan/core/io/movingai.h"
#include "riskplan/experiments/navigation_experiment.h"
#include "riskplan/framework/run_info.h"
#include "riskplan/navigation/navigation_3d.h"

namespace riskplan::cli {
namespace {

constexpr const char* kCommand = "navigate";

struct NavigateArgs {
  std::string map;
  std::string scen;  // empty: <map>.scen
  std::vector<std::string> planners{"astar", "dstar-lite"};
  int count = 5;
  int stride = 1;
  int sensor_radius = 10;
  std::int64_t max_moves = 0;
  bool verify = false;
  std::string tie_breaking;  // empty: D* Lite's default
  std::string deferred_changes = "on";
  std::string out;
};

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

void Run(const NavigateArgs& a) {
  CheckOutputsAreNotInputs(
      kCommand, {{"--out", a.out}},
      {{"--map", a.map}, {"--scen", a.scen.empty() ? a.map + ".scen" : a.scen}});
  std::string error;
  VoxelGrid truth;
  MapFormat format;
  if (!LoadMap(a.map, &truth, &format, &error)) Fail(kCommand, kExitBadInput, error);
  if (format != MapFormat::kMovingAi2D || truth.geometry().nz() != 1) {
    Fail(kCommand, kExitBadInput,
         a.map + ": navigate runs on 2-D maps (MovingAI .map); this one is " +
             std::string(EnumToString(format)));
  }
  const std::string scen_path = a.scen.empty() ? a.map + ".scen" : a.scen;
  MovingAiScenarioFile scen;
  if (!LoadMovingAiScenarios(scen_path, &scen, &error)) Fail(kCommand, kExitBadInput, error);
  if (scen.dimensions != 2) Fail(kCommand, kExitBadInput, scen_path + ": not a 2-D scenario file");
  if (!CheckScenariosFitMap(scen, scen_path, truth.geometry(), &error)) {
    Fail(kCommand, kExitBadInput, error);
  }
  if (scen.scenarios.empty()) Fail(kCommand, kExitBadInput, scen_path + ": no scenarios");

  experiments::NavigationExperimentOptions o;
  o.planners.clear();
  for (const std::string& p : a.planners) {
    PlannerKind k{};
    if (!PlannerFromString(p, PlannerUse::kReplanOnGraph, &k, nullptr)) {
      Fail(kCommand, kExitBadInput,
           "planner '" + p + "' runs only in 3-D (--world); on 2-D maps choose from " +
               PlannerNames(PlannerUse::kReplanOnGraph));
    }
    o.planners.push_back(k);
  }
  if (std::find(o.planners.begin(), o.planners.end(), PlannerKind::kAStar) == o.planners.end()) {
    o.planners.insert(o.planners.begin(), PlannerKind::kAStar);  // the baseline
  }
  o.sensor_radius_in_cells = a.sensor_radius;
  o.max_moves = a.max_moves;
  o.verify = a.verify;
  if (!a.tie_breaking.empty()) {
    TieBreaking rule{};
    if (!EnumFromString(a.tie_breaking, &rule, &error)) {
      Fail(kCommand, kExitBadInput, "--tie-breaking: " + error);
    }
    o.replanner.dstar_tie_breaking = rule;
  }
  o.replanner.defer_distant_changes = a.deferred_changes == "on";
  if (!o.IsValid(&error)) Fail(kCommand, kExitBadInput, error);

  // The last scenarios of a MovingAI file are the longest (buckets ascend): take `count` of
  // them, `stride` apart, counting back from the end.
  std::vector<std::size_t> chosen;
  for (int i = 0; i < a.count; ++i) {
    const long idx = static_cast<long>(scen.scenarios.size()) - 1 - static_cast<long>(i) * a.stride;
    if (idx < 0) break;
    chosen.push_back(static_cast<std::size_t>(idx));
  }

  const bool to_stdout = a.out.empty() || a.out == "-";
  AtomicFileWriter writer;
  if (!to_stdout && !writer.Open(a.out, &error)) Fail(kCommand, kExitBadInput, error);
  std::ostream& out = to_stdout ? std::cout : writer.stream();
  std::vector<std::string> planner_names;
  for (PlannerKind k : o.planners) planner_names.emplace_back(EnumToString(k));
  out << experiments::RunInfoComment(experiments::CurrentRunInfo("riskplan navigate")) << "# map "
      << a.map << "\n"
      << "# map_size " << truth.geometry().nx() << " x " << truth.geometry().ny() << "\n"
      << "# scen " << scen_path << "\n"
      << "# scenarios " << chosen.size() << " (count " << a.count << ", stride " << a.stride
      << ", from the end of the file)\n"
      << "# planners " << Join(planner_names) << "\n"
      << "# baseline astar (forward A*, from scratch every replan, lazily reset state)\n"
      << "# sensor_radius_in_cells " << a.sensor_radius << " (disc, Euclidean)\n"
      << "# max_moves " << a.max_moves << " (0: 4 x cells)\n"
      << "# verify " << (a.verify ? "true" : "false") << "\n"
      << "# dstar_tie_breaking "
      << (a.tie_breaking.empty() ? EnumToString(DStarLiteOptions{}.tie_breaking) : a.tie_breaking)
      << (a.tie_breaking.empty() ? " (default)" : "") << "\n"
      << "# deferred_changes " << a.deferred_changes
      << " (dstar-lite, anytime-dstar: changed cells that stay enterable wait until the search "
         "reaches them)\n"
      << "# seed none (the experiment is deterministic)\n"
      << "# knowledge free-space assumption: unknown cells cost as free; cost model distance "
         "(1 per cell, sqrt 2 diagonal, no corner cutting)\n"
      << "# time: the searches' own timers (move + change processing + solve), microseconds\n"
      << "index,line,start_x,start_y,goal_x,goal_y,optimal,planner,outcome,moves,distance,"
         "cost_travelled,replans,expansions,heap_ops,key_updates,changed_cells,search_us_total,"
         "replan_us_median,replan_us_p95,replan_us_max,mismatches\n";

  std::vector<experiments::PlannerTotals> totals(o.planners.size());
  for (std::size_t i = 0; i < o.planners.size(); ++i) totals[i].planner = o.planners[i];
  std::int64_t mismatches = 0;
  for (std::size_t index : chosen) {
    const MovingAiScenario& s = scen.scenarios[index];
    const SearchQuery q{s.start, kAnyHeading, s.goal};
    const std::vector<experiments::PlannerRun> runs = experiments::RunNavigation2D(truth, q, o);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const experiments::PlannerRun& r = runs[i];
      const NavigationResult& n = r.result;
      out << index << ',' << s.line << ',' << s.start.x << ',' << s.start.y << ',' << s.goal.x
          << ',' << s.goal.y << ',' << FormatNumber(s.optimal) << ',' << EnumToString(r.planner)
          << ',' << EnumToString(n.outcome) << ',' << n.moves << ','
          << FormatNumber(n.distance_in_meters) << ',' << FormatNumber(n.cost_travelled) << ','
          << n.replans.size() << ',' << r.expansions << ',' << r.heap_operations << ','
          << r.key_updates << ',' << r.changed_cells << ',' << FormatNumber(r.times.total * 1e6)
          << ',' << FormatNumber(r.times.median * 1e6) << ',' << FormatNumber(r.times.p95 * 1e6)
          << ',' << FormatNumber(r.times.max * 1e6) << ',' << n.mismatches << '\n';
      experiments::PlannerTotals& t = totals[i];
      ++t.problems;
      t.reached += n.outcome == NavigationOutcome::kReachedGoal;
      t.replans += static_cast<std::int64_t>(n.replans.size());
      t.mismatches += n.mismatches;
      t.search_seconds += r.times.total;
      t.expansions += r.expansions;
      t.heap_operations += r.heap_operations;
      for (const ReplanRecord& rr : n.replans) t.replan_seconds.push_back(rr.time_in_seconds);
      mismatches += n.mismatches;
    }
    out.flush();
  }
  const std::string table = experiments::SummaryTable(
      experiments::Summarize(totals, PlannerKind::kAStar), PlannerKind::kAStar);
  out << experiments::CommentLines("summary\n" + table);
  if (!to_stdout && !writer.Commit(&error)) Fail(kCommand, kExitBadInput, error);
  (to_stdout ? std::cerr : std::cout) << table;
  if (a.verify && mismatches > 0) {
    Fail(kCommand, kExitNotSolved,
         "verify: " + std::to_string(mismatches) + " replans differ from a fresh search");
  }
}

}  // namespace

void RegisterNavigateCommand(CLI::App& app) {
  auto args = std::make_shared<NavigateArgs>();
  CLI::App* sub = app.add_subcommand(
      "navigate",
      "Navigation in unknown terrain on a MovingAI 2-D map: per scenario and planner an agent "
      "starts knowing nothing (free-space assumption), senses the true map within a radius after "
      "every move, replans and moves one cell, until it reaches the goal or proves it "
      "unreachable. CSV per scenario x planner, then ratios against repeated forward A*.");
  auto a3 = std::make_shared<Navigate3DArgs>();
  CLI::Option* map_opt = sub->add_option("--map", args->map, "MovingAI 2-D map (.map)");
  CLI::Option* world_opt = sub->add_option(
      "--world", a3->world,
      "3-D instead: a world (built-in name such as 'default', or .yaml) navigated on the pose "
      "graph with the smooth strategy's cost model, sensing with the flights' depth camera into an "
      "OctoMap");
  map_opt->excludes(world_opt);
  world_opt->excludes(map_opt);
  sub->add_option("--scen", args->scen, "Scenario file (default: <map>.scen)");
  sub->add_option("--planners", args->planners,
                  "Replanning searches, comma-separated; astar (the baseline) is always run")
      ->delimiter(',')
      ->check(PlannerValidator(PlannerUse::kReplan));
  sub->add_option("--count", args->count, "Number of scenarios, counted back from the file's end")
      ->check(CLI::PositiveNumber);
  sub->add_option("--stride", args->stride, "Take every stride-th scenario from the end")
      ->check(CLI::PositiveNumber);
  sub->add_option("--sensor-radius", args->sensor_radius,
                  "Sensing radius in cells (1..1000; sensing costs O(radius^2) per move)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--max-moves", args->max_moves, "Give up after this many moves (0: 4 x cells)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--tie-breaking", args->tie_breaking,
                  "D* Lite's order among keys with equal first components: larger-g, smaller-g "
                  "or none (default smaller-g; the A* baseline keeps larger-g)");
  sub->add_option("--deferred-changes", args->deferred_changes,
                  "D* Lite and Anytime D*: 'on' lets a changed cell that stays enterable, and on "
                  "the pose graph a raised cell's lookaheads, wait until the search reaches the "
                  "least key they can give; 'off' processes every change when it arrives. Exact "
                  "either way (default on)")
      ->check(CLI::IsMember({"on", "off"}));
  sub->add_flag("--verify", args->verify,
                "Check every replan against a fresh A* on the agent's map; exit 1 on a mismatch");
  sub->add_option("--out", args->out,
                  "CSV file (written atomically); '-' or empty: standard output, the summary "
                  "then goes to stderr");
  // --- 3-D (--world) only ---
  std::vector<CLI::Option*> only3d{
      sub->add_option("--problems", a3->problems, "3-D: number of seeded random start/goal pairs")
          ->check(CLI::PositiveNumber),
      sub->add_option("--seed", a3->seed, "3-D: seed of the problems and the sensor's jitter"),
      sub->add_option("--start", a3->start, "3-D: start x,y,z in metres (with --goal)"),
      sub->add_option("--goal", a3->goal, "3-D: goal x,y,z in metres (with --start)"),
      sub->add_option(
          "--altitude", a3->altitude_in_meters,
          "3-D: altitude of random starts and goals, m (default 2 as the missions' goals: at 1 m "
          "the unknown cells' reference prior 0.2 (float) exceeds the 0.2 ceiling)"),
      sub->add_option("--min-distance", a3->min_distance_in_meters,
                      "3-D: least horizontal distance between random start and goal, m")
          ->check(CLI::NonNegativeNumber),
      sub->add_flag("--own-agents", a3->own_agents,
                    "3-D: one agent and map per planner instead of replanning on the first "
                    "planner's map updates"),
      sub->add_option("--octomap-resolution", a3->octomap_resolution,
                      "3-D: the agent's OctoMap resolution, m (divides the 1 m cells)"),
      sub->add_option("--truth-resolution", a3->truth_resolution,
                      "3-D: resolution of the voxelised ground truth that checks starts and "
                      "goals, m"),
      sub->add_option("--sensor-range", a3->sensor_range,
                      "3-D: the depth camera's range, m (at most 200)"),
      sub->add_option("--sensor-rays", a3->sensor_width,
                      "3-D: the depth camera's pixels per row (1..4096)")
          ->check(CLI::Range(1, 4096)),
      sub->add_option("--sensor-rows", a3->sensor_height,
                      "3-D: the depth camera's rows of pixels (1..4096); the vertical field of "
                      "view follows from the pixels' aspect")
          ->check(CLI::Range(1, 4096)),
      sub->add_option("--fov", a3->fov_h,
                      "3-D: the depth camera's horizontal field of view, degrees (0..177)"),
  };
  for (CLI::Option* opt : only3d) opt->needs(world_opt);
  sub->callback([args, a3, sub, map_opt, world_opt] {
    if (world_opt->count() == 0) {
      if (map_opt->count() == 0) Fail(kCommand, kExitBadInput, "give --map (2-D) or --world (3-D)");
      Run(*args);
      return;
    }
    if (sub->get_option("--scen")->count() + sub->get_option("--count")->count() +
            sub->get_option("--stride")->count() + sub->get_option("--sensor-radius")->count() +
            sub->get_option("--tie-breaking")->count() >
        0) {
      Fail(kCommand, kExitBadInput,
           "--scen, --count, --stride, --sensor-radius and --tie-breaking are for 2-D maps "
           "(--map), not --world");
    }
    Navigate3DArgs a = *a3;
    if (sub->get_option("--planners")->count() > 0) a.planners = args->planners;
    a.verify = args->verify;
    a.defer_changes = args->deferred_changes == "on";
    a.out = args->out;
    if (args->max_moves > 0) a.max_moves = args->max_moves;
    std::string line = "riskplan navigate";
    for (const CLI::Option* opt : sub->get_options()) {
      if (opt->count() == 0 || opt->get_name() == "--out" || opt->get_name() == "--help") continue;
      line += " " + opt->get_name();
      for (const std::string& r : opt->results()) line += " " + r;
    }
    a.command_line = line;
    RunNavigate3D(a);
  });
}

}  // namespace riskplan::cli
