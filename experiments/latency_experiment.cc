// `riskplan experiment latency`: the replanning latency of every planner over
// the same simulated missions. Run r is one mission seed (derived from the master seed and r):
// goals, camera noise and gusts are the same for every planner, so the missions differ only in
// how the planner replans (sim/replanning.h): the static planners (`staged`, `astar`) from scratch
// at 1 Hz, at once for a new goal or a blocked path; the incremental and warm-started ones
// (`dstar-lite`, `anytime-dstar`, `adaptive-astar`, `mpgaa`) repaired on every map update (10 Hz).
// Their paths differ, so their flights diverge after the first replans: the outcomes are reported
// side by side with the latencies.
//
// Tables: replans.csv (one row per replan: trigger, status, expansions, changed cells, latency),
// missions.csv (one row per run x planner), and, with --trajectory-rate > 0, trajectory.csv
// and obstacles.csv (positions from the flight log and the world's boxes, for the demo's plots).
// Latency is wall clock (timing column): on a shared machine it carries the load; expansions do
// not.
#include <algorithm>
#include <sstream>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/flight_runs.h"
#include "riskplan/experiments/internal/strategies_measures.h"
#include "riskplan/experiments/latency_report.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/framework/verdict.h"

namespace riskplan::experiments {
namespace {

std::vector<std::string> SplitPlanners(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!sim::IsPlannerName(item)) {
      throw ExperimentError("--planners: unknown planner '" + item +
                            "' (valid: " + sim::ValidPlannerNames() + ")");
    }
    if (std::find(out.begin(), out.end(), item) != out.end()) {
      throw ExperimentError("--planners: '" + item + "' appears twice");
    }
    out.push_back(item);
  }
  if (out.empty()) throw ExperimentError("--planners: no planner in '" + text + "'");
  return out;
}

void RunLatency(ExperimentContext& ctx) {
  const maps::World world = LoadWorldOrThrow(ctx.String("world"));
  const std::vector<std::string> planners = SplitPlanners(ctx.String("planners"));
  FlightConfig base;
  if (!EnumFromString(ctx.String("strategy"), &base.strategy, nullptr)) {
    throw ExperimentError("--strategy: unknown strategy '" + ctx.String("strategy") +
                          "' (valid: " + EnumValidValues<sim::Strategy>() + ")");
  }
  base.goals = static_cast<int>(ctx.quick() ? std::min<std::int64_t>(ctx.Int("goals"), 2)
                                            : ctx.Int("goals"));
  if (base.goals < 1) throw ExperimentError("--goals must be >= 1");
  base.max_expansions = ctx.Int("max-expansions");
  ApplyPresetParameters(ctx, &base);
  base.small_camera = ctx.quick();
  if (ctx.quick()) base.goal_timeout_in_seconds = 60.0;
  base.replan_rate_in_hertz = ctx.Double("replan-rate");
  if (!(base.replan_rate_in_hertz >= 0.0) || base.replan_rate_in_hertz > 100.0) {
    throw ExperimentError("--replan-rate must be in [0, 100] Hz (0: each planner's default)");
  }
  const double trajectory_rate = ctx.Double("trajectory-rate");
  if (!(trajectory_rate >= 0.0) || trajectory_rate > 100.0) {
    throw ExperimentError("--trajectory-rate must be in [0, 100] Hz");
  }
  Table& replans = ctx.table("replans", {{"planner"},
                                         {"goal"},
                                         {"time_s"},
                                         {"trigger"},
                                         {"status"},
                                         {"expansions"},
                                         {"changed_cells"},
                                         {"cost"},
                                         {"start_repaired"},
                                         {"latency_s", true}});
  Table& missions = ctx.table("missions", {{"mission_seed"},
                                           {"planner"},
                                           {"strategy"},
                                           {"goals"},
                                           {"status"},
                                           {"goals_reached"},
                                           {"goals_attempted"},
                                           {"crashes"},
                                           {"crash_class"},
                                           {"max_cross_track_m"},
                                           {"budget_stopped_plans"},
                                           {"simulated_time_s"},
                                           {"time_per_goal_s"},
                                           {"energy_per_goal_j"},
                                           {"plans"},
                                           {"failed_plans"},
                                           {"expansions"},
                                           {"latency_median_s", true},
                                           {"latency_p95_s", true},
                                           {"latency_max_s", true},
                                           {"cpu_time_s", true},
                                           {"planning_cpu_s", true}});
  Table* trajectory = nullptr;
  if (trajectory_rate > 0.0) {
    trajectory = &ctx.table("trajectory", {{"planner"}, {"time_s"}, {"x_m"}, {"y_m"}, {"z_m"}});
  }
  ctx.SetWorkUnits(static_cast<std::int64_t>(ctx.MyRuns().size() * planners.size()));
  for (int run : ctx.MyRuns()) {
    FlightConfig c = base;
    c.seed = ctx.RunSeed(run);
    for (const std::string& planner : planners) {
      c.planner = planner;
      const FlightResult f = FlyMission(world, MakeFlightOptions(c));
      const sim::MissionSummary& s = f.summary;
      for (const ReplanSample& r : f.replans) {
        AddRunRow(replans, run,
                  {Table::Cell(planner), Table::Cell(r.goal), Table::Cell(r.time_in_seconds),
                   Table::Cell(r.trigger), Table::Cell(r.status), Table::Cell(r.expansions),
                   Table::Cell(r.changed_cells), Table::Cell(r.cost),
                   Table::Cell(r.start_repaired ? 1 : 0), Table::Cell(r.latency_in_seconds)});
      }
      AddRunRow(missions, run,
                {Table::Cell(std::to_string(c.seed)),
                 Table::Cell(planner),
                 Table::Cell(std::string(EnumToString(c.strategy))),
                 Table::Cell(c.goals),
                 Table::Cell(std::string(EnumToString(s.status))),
                 Table::Cell(s.goals_reached),
                 Table::Cell(GoalsAttempted(s)),
                 Table::Cell(s.crashes),
                 Table::Cell(s.crash_attribution),
                 Table::Cell(s.max_cross_track_in_meters),
                 Table::Cell(s.budget_stopped_plans),
                 Table::Cell(s.simulated_time_in_seconds),
                 Table::Cell(MeanTimePerReachedGoal(s)),
                 Table::Cell(MeanEnergyPerReachedGoal(s)),
                 Table::Cell(s.plans),
                 Table::Cell(s.failed_plans),
                 Table::Cell(s.expansions),
                 Table::Cell(s.latency_median_in_seconds),
                 Table::Cell(s.latency_p95_in_seconds),
                 Table::Cell(s.latency_max_in_seconds),
                 Table::Cell(s.cpu_time_in_seconds),
                 Table::Cell(s.time_split.planning)});
      if (trajectory != nullptr) {
        AddTrajectoryRows(*trajectory, run, planner, f.log, trajectory_rate);
        if (planner == planners.front()) {
          AddObstacleRows(ctx.table("obstacles", ObstacleColumns()), run, f.log);
        }
      }
      ctx.UnitDone();
    }
  }
}

// Planners whose median replan spent the whole expansion budget and that mostly found no path:
// their latency is the price of an exhausted budget, not of a solved search, and they mostly
// hover until the goal times out.
std::string BudgetNote(const std::vector<PlannerLatency>& planners, const CsvTable& replans,
                       const std::map<std::string, std::string>& parameters) {
  const auto it = parameters.find("max-expansions");
  if (it == parameters.end()) return "";
  const double budget = std::stod(it->second);
  std::map<std::string, std::pair<std::int64_t, std::int64_t>> solved;  // planner: solved, all
  const std::vector<std::string> planner = replans.Strings("planner"),
                                 status = replans.Strings("status");
  for (std::size_t i = 0; i < planner.size(); ++i) {
    auto& [k, n] = solved[planner[i]];
    k += status[i] == "solved";
    ++n;
  }
  std::ostringstream s;
  for (const PlannerLatency& p : planners) {
    const auto& [k, n] = solved[p.planner];
    // The staged pipeline also spends its budget, but returns an earlier stage's path.
    if (budget <= 0 || p.expansions_median < budget || 2 * k >= n) continue;
    s << (s.tellp() == 0 ? "\n" : "") << "- `" << p.planner
      << "`: the median replan used the whole budget of " << it->second << " expansions; " << k
      << " of " << n << " replans (" << FormatFixed(n > 0 ? 100.0 * k / n : 0.0, 2)
      << " %) found a path, and it reached " << p.goals_reached << " of " << p.goals_attempted
      << " goals. Its latency is the cost of an exhausted budget, not of a solved search.\n";
  }
  if (s.tellp() == 0) return "";
  return s.str() +
         "\nA forward search on the pose-lifted graph (A* from scratch, or warm-started by "
         "Adaptive A* and MPGAA*, all with the risk heuristic of eq. 5.8) needs more than this "
         "budget toward some goals. A stopped Adaptive A* or MPGAA* search raises the heuristic "
         "of the vertices it closed (RTAA*'s update) and the vehicle flies its partial path to "
         "the best open vertex; A* flies a memoryless search's partial path (sim/replanning.h). "
         "D* Lite and Anytime D* repair a backward search instead. A larger --max-expansions "
         "lets the forward searches finish.";
}

// Planning CPU per mission and per goal reached, per planner: the mission thread's CPU time in
// the replanning policy (planning_cpu_s), or, in folders written before that column existed, the
// summed wall-clock latency of the mission's replans. Expansions are the machine-independent
// twin. Then D* Lite against staged: the paired ratio over the runs both flew, and when the
// repair is worth it, from these figures and the per-replan latency.
struct PlanningCpu {
  std::map<int, double> cpu_by_run, expansions_by_run;
  double cpu = 0, expansions = 0, reached = 0, replans = 0;
  int missions = 0;
};

std::string CpuSection(const CsvTable& missions, const CsvTable& replans,
                       const std::vector<PlannerLatency>& latency, const std::string& rate_text,
                       std::vector<ClaimCheck>* checks) {
  const bool has_cpu = missions.ColumnIndex("planning_cpu_s") >= 0;
  const std::vector<std::string> planner = missions.Strings("planner");
  const std::vector<double> run = missions.Numbers("run"),
                            reached = missions.Numbers("goals_reached"),
                            expansions = missions.Numbers("expansions"),
                            plans = missions.Numbers("plans");
  std::map<std::pair<std::string, int>, double> replan_wall;
  if (!has_cpu) {
    const std::vector<std::string> rp = replans.Strings("planner");
    const std::vector<double> rr = replans.Numbers("run"), l = replans.Numbers("latency_s");
    for (std::size_t i = 0; i < rp.size(); ++i)
      replan_wall[{rp[i], static_cast<int>(rr[i])}] += l[i];
  }
  const std::vector<double> cpu_column =
      has_cpu ? missions.Numbers("planning_cpu_s") : std::vector<double>(missions.rows.size(), 0.0);
  std::map<std::string, PlanningCpu> by;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < missions.rows.size(); ++i) {
    if (!by.count(planner[i])) order.push_back(planner[i]);
    PlanningCpu& p = by[planner[i]];
    const int r = static_cast<int>(run[i]);
    const double cpu = has_cpu ? cpu_column[i] : replan_wall[{planner[i], r}];
    p.cpu_by_run[r] = cpu;
    p.expansions_by_run[r] = expansions[i];
    p.cpu += cpu;
    p.expansions += expansions[i];
    p.reached += reached[i];
    p.replans += plans[i];
    ++p.missions;
  }
  std::vector<std::vector<std::string>> rows;
  auto per = [](double v, double n, int d) {
    return n > 0 ? FormatFixed(v / n, d) : std::string("n/a");
  };
  for (const std::string& name : order) {
    const PlanningCpu& p = by.at(name);
    rows.push_back({name, std::to_string(p.missions), FormatFixed(p.reached, 0),
                    per(p.replans, p.missions, 1), per(p.cpu, p.missions, 3),
                    per(p.cpu, p.reached, 3), per(p.expansions, p.missions, 0),
                    per(p.expansions, p.reached, 0)});
  }
  std::ostringstream s;
  s << "\n### Planning CPU per mission and per goal reached\n\n"
    << (has_cpu ? "CPU time of the mission's thread in the replanning policy"
                : "Summed wall-clock latency of the mission's replans (this folder predates the "
                  "planning CPU column)")
    << "; " << rate_text << ".\n\n"
    << MarkdownTable({"planner", "missions", "goals reached", "replans / mission",
                      "planning CPU / mission (s)", "planning CPU / goal reached (s)",
                      "expansions / mission", "expansions / goal reached"},
                     rows);
  if (!by.count("staged") || !by.count("dstar-lite")) return s.str();
  const PlanningCpu& st = by.at("staged");
  const PlanningCpu& ds = by.at("dstar-lite");
  std::vector<double> a, b, ea, eb;
  for (const auto& [r, v] : st.cpu_by_run) {
    if (!ds.cpu_by_run.count(r)) continue;
    a.push_back(v);
    b.push_back(ds.cpu_by_run.at(r));
    ea.push_back(st.expansions_by_run.at(r));
    eb.push_back(ds.expansions_by_run.at(r));
  }
  const Interval cpu_ratio = PairedRatioInterval(a, b), exp_ratio = PairedRatioInterval(ea, eb);
  checks->push_back(CheckClaim(
      "D* Lite spends less planning CPU per mission than staged, " + rate_text +
          " (ch. 3.6: is dynamic search on the pose graph practical?)",
      cpu_ratio, kLowerRatio, static_cast<std::int64_t>(a.size()), "paired missions",
      "dstar-lite / staged planning CPU, mean ratio over the runs both flew, delta method", 3));
  checks->push_back(CheckClaim("D* Lite expands fewer vertices per mission than staged", exp_ratio,
                               kLowerRatio, static_cast<std::int64_t>(ea.size()), "paired missions",
                               "dstar-lite / staged expansions, mean ratio, delta method", 3));
  const PlannerLatency* ls = nullptr;
  const PlannerLatency* ld = nullptr;
  for (const PlannerLatency& p : latency) {
    if (p.planner == "staged") ls = &p;
    if (p.planner == "dstar-lite") ld = &p;
  }
  if (ls == nullptr || ld == nullptr || ls->latency_median_ms <= 0 || ls->latency_p95_ms <= 0 ||
      st.reached <= 0 || ds.reached <= 0 || st.cpu <= 0) {
    return s.str();
  }
  const double med = ld->latency_median_ms / ls->latency_median_ms,
               p95 = ld->latency_p95_ms / ls->latency_p95_ms,
               per_goal = (ds.cpu / ds.reached) / (st.cpu / st.reached);
  s << "\n**When is D* Lite worth it** (" << rate_text << "). D* Lite's median replan took x"
    << FormatFixed(med, 2) << " staged's and its p95 x" << FormatFixed(p95, 2)
    << "; over a mission it spent x" << FormatInterval(cpu_ratio, 2) << " staged's planning CPU (x"
    << FormatFixed(per_goal, 2) << " per goal reached, x" << FormatFixed(exp_ratio.estimate, 2)
    << " the expansions), reaching " << FormatFixed(ds.reached, 0) << " goals against "
    << FormatFixed(st.reached, 0) << ". ";
  const bool faster_replan = p95 < 1.0, cheaper = per_goal < 1.0;
  if (faster_replan && cheaper) {
    s << "Here it is worth it on both counts: a repair is quicker than a fresh staged plan, and "
         "the repairs together cost less CPU per goal.";
  } else if (faster_replan) {
    s << "It is worth it where the latency of one replan bounds the reaction to a newly seen "
         "obstacle (its p95 is shorter), not where total CPU is the budget (an onboard computer "
         "shared with perception): its repairs together cost more per goal than staged's plans "
         "from scratch.";
  } else if (cheaper) {
    s << "It is worth it where total CPU is the budget (it costs less per goal), not where the "
         "latency of one replan matters (its p95 is longer).";
  } else {
    s << "At this rate it is not worth it: staged is quicker per replan (p95) and cheaper per "
         "goal reached.";
  }
  s << "\n";
  return s.str();
}

SummaryOutput SummariseLatency(const SummaryInput& input) {
  const CsvTable& missions = input.tables.at("missions");
  const CsvTable& replans = input.tables.at("replans");
  const std::vector<PlannerLatency> planners = SummarisePlanners(missions, replans);
  SummaryOutput out;
  std::ostringstream md;
  md << "Strategy `" << input.parameters.at("strategy") << "`, world `"
     << input.parameters.at("world") << "`, " << input.runs << " mission(s) of "
     << input.parameters.at("goals") << " goals (fewer with --quick) flown by every planner, "
     << PresetText(input.parameters) << ". " << kPresetReason
     << " Static planners replan from scratch "
        "at a fixed rate, incremental ones repair (both at once for a new goal or a blocked "
        "path); the rate is given below. Latency is wall clock over every replan (median / p95 / "
        "max); on a shared machine it includes the load.\n\n"
     << PlannerLatencyMarkdown(planners) << BudgetNote(planners, replans, input.parameters);
  const auto rate = input.parameters.find("replan-rate");
  const bool same_rate = rate != input.parameters.end() && std::stod(rate->second) > 0;
  const std::string rate_text =
      same_rate ? "every planner replanning at " + rate->second + " Hz"
                : "each planner at its own rate (static 1 Hz, incremental on every map update)";
  std::vector<ClaimCheck> checks;
  md << CpuSection(missions, replans, planners, rate_text, &checks);
  // The flight model's figures: no defect crash, and staged and D* Lite each crash on at most
  // 2 % of their attempted goals (a crash ends a mission, so crashed missions count the crashes).
  {
    int defects = 0, crashed = 0;
    const PlannerLatency* staged = nullptr;
    const PlannerLatency* dstar = nullptr;
    for (const PlannerLatency& p : planners) {
      defects += p.defect_crashes;
      crashed += p.crashed;
      if (p.planner == "staged") staged = &p;
      if (p.planner == "dstar-lite") dstar = &p;
      if (p.planner != "staged" && p.planner != "dstar-lite") continue;
      const double k = p.crashed, n = p.goals_attempted;
      checks.push_back(CheckClaim(
          "`" + p.planner + "` crashes on at most 2 % of its attempted goals (flight model)",
          ScaledInterval([k, n](double s) { return WilsonInterval(s * k, s * n); }),
          ClaimRange{0.0, 0.02}, p.goals_attempted, "attempted goals", "Wilson", 3));
    }
    if (staged != nullptr && dstar != nullptr) {
      const double k1 = dstar->crashed, n1 = dstar->goals_attempted, k2 = staged->crashed,
                   n2 = staged->goals_attempted;
      std::ostringstream test;
      test << "crashes per attempted goal, dstar-lite minus staged (" << dstar->crashed << "/"
           << dstar->goals_attempted << " vs " << staged->crashed << "/" << staged->goals_attempted
           << "), Newcombe; equivalence margin 2 points";
      checks.push_back(CheckClaim(
          "`dstar-lite` and `staged` crash at rates within 2 points of each other (flight "
          "model)",
          ScaledInterval([=](double s) {
            return ProportionDifferenceInterval(s * k1, s * n1, s * k2, s * n2);
          }),
          ClaimRange{-0.02, 0.02}, dstar->goals_attempted + staged->goals_attempted,
          "attempted goals", test.str(), 3));
    }
    checks.push_back(CheckClaim("no crash is a defect (class planner or follower; flight model)",
                                Interval{static_cast<double>(defects), static_cast<double>(defects),
                                         static_cast<double>(defects)},
                                ClaimRange{0.0, 0.0}, crashed, "crashes",
                                "a count over every planner's crashes", 0));
  }
  for (const ClaimCheck& c : checks) {
    out.claims.push_back(AsClaim(c));
  }
  out.markdown = md.str();
  // The question of the benchmark: does incremental repair cut the latency of a replan?
  const PlannerLatency* staged = nullptr;
  const PlannerLatency* dstar = nullptr;
  for (const PlannerLatency& p : planners) {
    if (p.planner == "staged") staged = &p;
    if (p.planner == "dstar-lite") dstar = &p;
  }
  if (staged != nullptr && dstar != nullptr && staged->replans > 0 && dstar->replans > 0) {
    std::ostringstream m;
    m << "median " << FormatFixed(dstar->latency_median_ms, 3) << " vs "
      << FormatFixed(staged->latency_median_ms, 3) << " ms, p95 "
      << FormatFixed(dstar->latency_p95_ms, 3) << " vs " << FormatFixed(staged->latency_p95_ms, 3)
      << " ms; replans " << dstar->replans << " vs " << staged->replans;
    out.claims.push_back(
        {"D* Lite's repair has a lower median replanning latency than the staged pipeline "
         "from scratch (not a thesis claim)",
         m.str(),
         dstar->latency_median_ms < staged->latency_median_ms ? "holds" : "does not hold"});
  }
  const std::string plot = "latency.png";
  std::vector<std::string> args{"--replans",   replans.path, "--missions",
                                missions.path, "--out",      input.out_dir + "/" + plot};
  if (input.tables.count("trajectory")) {
    args.push_back("--trajectory");
    args.push_back(input.tables.at("trajectory").path);
    args.push_back("--obstacles");
    args.push_back(input.tables.at("obstacles").path);
    args.push_back("--world-out");
    args.push_back(input.out_dir + "/trajectories.png");
  }
  if (RunPlotScript("latency.py", args)) {
    out.plots.push_back(plot);
    if (input.tables.count("trajectory")) out.plots.push_back("trajectories.png");
  }
  return out;
}

}  // namespace

std::vector<PlannerLatency> SummarisePlanners(const CsvTable& missions, const CsvTable& replans) {
  std::vector<PlannerLatency> out;
  auto find = [&](const std::string& name) -> PlannerLatency& {
    for (PlannerLatency& p : out) {
      if (p.planner == name) return p;
    }
    out.push_back({});
    out.back().planner = name;
    return out.back();
  };
  const std::vector<std::string> planner = missions.Strings("planner"),
                                 status = missions.Strings("status"),
                                 crash_class = missions.Strings("crash_class");
  const std::vector<double> reached = missions.Numbers("goals_reached"),
                            attempted = missions.Numbers("goals_attempted"),
                            time = missions.Numbers("time_per_goal_s"),
                            energy = missions.Numbers("energy_per_goal_j");
  std::vector<double> time_weight(missions.rows.size());
  for (std::size_t i = 0; i < missions.rows.size(); ++i) {
    PlannerLatency& p = find(planner[i]);
    ++p.missions;
    p.completed += status[i] == "completed";
    p.crashed += status[i] == "crashed";
    if (status[i] == "crashed") {
      p.defect_crashes += crash_class[i] == "planner" || crash_class[i] == "follower";
      p.crash_classes += (p.crash_classes.empty() ? "" : ", ") + crash_class[i];
    }
    p.goals_attempted += static_cast<int>(attempted[i]);
    p.goals_reached += static_cast<int>(reached[i]);
    // Sums weighted by the goals reached, divided below: the mean over all reached goals.
    p.time_per_goal_s += time[i] * reached[i];
    p.energy_per_goal_kj += energy[i] * reached[i] / 1000.0;
  }
  for (PlannerLatency& p : out) {
    if (p.goals_reached > 0) {
      p.time_per_goal_s /= p.goals_reached;
      p.energy_per_goal_kj /= p.goals_reached;
    }
  }
  const std::vector<std::string> rp = replans.Strings("planner"),
                                 replan_status = replans.Strings("status");
  const std::vector<double> latency = replans.Numbers("latency_s"),
                            expansions = replans.Numbers("expansions");
  for (PlannerLatency& p : out) {
    std::vector<double> l, e;
    for (std::size_t i = 0; i < replans.rows.size(); ++i) {
      if (rp[i] != p.planner) continue;
      l.push_back(latency[i] * 1000.0);
      e.push_back(expansions[i]);
      p.budget_stopped_replans += replan_status[i] == "budget-exhausted";
    }
    p.replans = static_cast<std::int64_t>(l.size());
    if (l.empty()) continue;
    p.latency_median_ms = Median(l);
    p.latency_p95_ms = Percentile(l, 0.95);
    p.latency_max_ms = *std::max_element(l.begin(), l.end());
    p.expansions_median = Median(e);
    p.expansions_p95 = Percentile(e, 0.95);
    double sum = 0;
    for (double v : e) sum += v;
    p.expansions_mean = sum / static_cast<double>(e.size());
  }
  return out;
}

std::string PlannerLatencyMarkdown(const std::vector<PlannerLatency>& planners) {
  std::vector<std::vector<std::string>> rows;
  for (const PlannerLatency& p : planners) {
    rows.push_back(
        {p.planner,
         std::to_string(p.completed) + " completed, " + std::to_string(p.crashed) + " crashed" +
             (p.crashed > 0 ? " (" + p.crash_classes + ")" : ""),
         std::to_string(p.goals_reached) + "/" + std::to_string(p.goals_attempted),
         FormatFixed(p.time_per_goal_s, 1), FormatFixed(p.energy_per_goal_kj, 2),
         std::to_string(p.replans),
         FormatFixed(p.replans > 0 ? 100.0 * p.budget_stopped_replans / p.replans : 0.0, 1),
         FormatFixed(p.latency_median_ms, 3), FormatFixed(p.latency_p95_ms, 3),
         FormatFixed(p.latency_max_ms, 2), FormatFixed(p.expansions_median, 0),
         FormatFixed(p.expansions_p95, 0), FormatFixed(p.expansions_mean, 0)});
  }
  return MarkdownTable(
      {"planner", "missions", "goals reached/attempted", "time / goal (s)", "energy / goal (kJ)",
       "replans", "stopped by the budget (%)", "latency median (ms)", "p95 (ms)", "max (ms)",
       "expansions median", "p95", "mean"},
      rows);
}

Experiment MakeLatencyExperiment() {
  Experiment e;
  e.name = "latency";
  e.description =
      "replanning latency of every planner (static from scratch vs incremental) over the same "
      "simulated missions: CDF, median/p95/max, expansions, outcomes";
  e.default_runs = 10;
  e.quick_runs = 1;
  e.parameters = {
      {"world", ParameterSpec::Type::kString, "default", "built-in world"},
      {"strategy", ParameterSpec::Type::kString, "smooth",
       "planner strategy: " + EnumValidValues<sim::Strategy>()},
      {"planners", ParameterSpec::Type::kString,
       "staged,astar,dstar-lite,anytime-dstar,adaptive-astar,mpgaa",
       "comma-separated planners, of: " + PlannerNames(PlannerUse::kMission)},
      {"goals", ParameterSpec::Type::kInt, "10", "goals per mission (--quick: at most 2)"},
      {"max-expansions", ParameterSpec::Type::kInt, "5000", "expansion budget of one replan"},
      {"replan-rate", ParameterSpec::Type::kDouble, "0",
       "replans per simulated second for every planner, static and incremental (0: static ones "
       "at 1 Hz, incremental ones on every map update, 10 Hz)"},
      {"trajectory-rate", ParameterSpec::Type::kDouble, "0",
       "positions per simulated second into trajectory.csv (0: none)"},
  };
  for (ParameterSpec& p : PresetParameters()) e.parameters.push_back(std::move(p));
  e.run = RunLatency;
  e.summarise = SummariseLatency;
  return e;
}

}  // namespace riskplan::experiments
