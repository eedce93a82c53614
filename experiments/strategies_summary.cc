// The summary of `riskplan experiment strategies` (strategies_experiment.cc), from its CSVs alone:
// per strategy the failure rate and per-goal means, where the flown paths came from (the staged
// pipeline's stages), and the claims of thesis fig. 6.2 as paired comparisons over the goals two
// strategies both reached.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "experiments/internal/strategies.h"

namespace riskplan::experiments {
namespace {

// Per strategy, the goals table's rows keyed by (run, goal).
struct GoalRow {
  std::string outcome;
  double time = 0, energy = 0, cost = 0, expansions = 0;
};
using GoalsByStrategy = std::map<std::string, std::map<std::pair<int, int>, GoalRow>>;

GoalsByStrategy ReadGoals(const CsvTable& t) {
  GoalsByStrategy out;
  const std::vector<double> run = t.Numbers("run"), goal = t.Numbers("goal"),
                            time = t.Numbers("time_s"), energy = t.Numbers("energy_j"),
                            cost = t.Numbers("first_plan_cost"),
                            expansions = t.Numbers("expansions");
  const std::vector<std::string> strategy = t.Strings("strategy"), outcome = t.Strings("outcome");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    out[strategy[i]][{static_cast<int>(run[i]), static_cast<int>(goal[i])}] =
        GoalRow{outcome[i], time[i], energy[i], cost[i], expansions[i]};
  }
  return out;
}

enum class Direction { kLower, kHigher };

// B's measure against A's over the goals both reached: ratio of sums and the interval of the
// mean paired difference; the verdict for "B is <direction> than A".
struct Paired {
  int n = 0;
  double ratio = 0;
  Interval difference;
  std::string Text(int digits) const {
    std::ostringstream s;
    s << "x" << FormatFixed(ratio, 2) << " (diff " << FormatInterval(difference, digits)
      << ", n=" << n << ")";
    return s.str();
  }
  std::string Verdict(Direction d) const {
    if (n < 2) return "not testable here";
    const bool point = d == Direction::kLower ? difference.estimate < 0 : difference.estimate > 0;
    const bool sure = d == Direction::kLower ? difference.high < 0 : difference.low > 0;
    return sure ? "holds" : point ? "partly" : "does not hold";
  }
};

Paired Compare(const GoalsByStrategy& g, const std::string& a, const std::string& b,
               double GoalRow::*field) {
  Paired p;
  if (!g.count(a) || !g.count(b)) return p;
  std::vector<double> diffs;
  double sa = 0, sb = 0;
  for (const auto& [key, ra] : g.at(a)) {
    const auto it = g.at(b).find(key);
    if (it == g.at(b).end() || ra.outcome != "reached" || it->second.outcome != "reached") continue;
    diffs.push_back(it->second.*field - ra.*field);
    sa += ra.*field;
    sb += it->second.*field;
  }
  p.n = static_cast<int>(diffs.size());
  p.ratio = sa > 0 ? sb / sa : 0.0;
  if (p.n >= 2) p.difference = MeanInterval(diffs);
  return p;
}

// Per strategy: crashes per attempted goal, per-reached-goal means, and where the plans came from.
struct Agg {
  std::int64_t missions = 0, attempted = 0, reached = 0, crashes = 0, defect_crashes = 0;
  double max_cross_track = 0.0;
  std::map<std::string, int> crash_classes;
  std::int64_t plans = 0, staged_solved = 0, pose_paths = 0, budget_stopped = 0;
  std::vector<double> time, energy, cost, expansions;
};

// Which stage of the staged pipeline produced the flown paths. The pipeline takes the path of the
// last stage that finished inside the shared budget, so a strategy with turn costs flies a
// smoothness-priced path only when a pose-graph stage finished: this table says how often.
std::string StageTable(const std::map<std::string, Agg>& agg, bool has_stages,
                       const std::string& budget) {
  if (!has_stages) return "";
  std::vector<std::vector<std::string>> rows;
  auto share = [](std::int64_t k, std::int64_t n) {
    return n > 0 ? FormatInterval(ProportionInterval(k, n), 3) : std::string("n/a");
  };
  for (sim::Strategy s : kStrategies) {
    const std::string name(EnumToString(s));
    if (!agg.count(name) || agg.at(name).staged_solved == 0) continue;
    const Agg& a = agg.at(name);
    rows.push_back({name, std::to_string(a.plans), std::to_string(a.staged_solved),
                    share(a.pose_paths, a.staged_solved), share(a.budget_stopped, a.plans)});
  }
  if (rows.empty()) return "";
  std::string note;
  if (agg.count("smooth") && agg.at("smooth").staged_solved > 0) {
    const Agg& a = agg.at("smooth");
    const double f = static_cast<double>(a.pose_paths) / static_cast<double>(a.staged_solved);
    if (f < 0.5) {
      note = "\n`smooth` flew a pose-graph path in only " + FormatFixed(100.0 * f, 1) +
             " % of its solved plans, so at this budget it mostly flies `prior`'s paths: the "
             "smoothness claims below are then a test of the budget, not of turn costs. A larger "
             "--max-expansions lets the pose-graph stages finish.\n";
    }
  }
  return "\nWhere the flown paths came from (staged pipeline, shared budget of " + budget +
         " expansions per plan). A strategy with turn costs flies a path priced for smoothness "
         "only when a pose-graph stage finished inside the budget; otherwise it flies the "
         "cell-graph "
         "path of an earlier stage, which ignores turns (Wilson 95 % intervals):\n\n" +
         MarkdownTable({"strategy", "plans", "solved by a stage", "path from the pose graph",
                        "plans with a stage stopped by the budget"},
                       rows) +
         note;
}

}  // namespace

SummaryOutput SummariseStrategies(const SummaryInput& input) {
  const CsvTable& m = input.tables.at("missions");
  const CsvTable& goal_table = input.tables.at("goals");
  const GoalsByStrategy goals = ReadGoals(goal_table);
  std::map<std::string, Agg> agg;
  const std::vector<std::string> strategy = m.Strings("strategy");
  const std::vector<double> attempted = m.Numbers("goals_attempted"),
                            reached = m.Numbers("goals_reached"), crashes = m.Numbers("crashes");
  // Older result folders have no stage columns: the stage table is then left out.
  const bool has_stages = m.ColumnIndex("pose_path_plans") >= 0;
  const std::vector<double> plans = m.Numbers("plans"),
                            staged_solved = has_stages ? m.Numbers("staged_plans_solved")
                                                       : std::vector<double>(m.rows.size(), 0.0),
                            pose_paths = has_stages ? m.Numbers("pose_path_plans")
                                                    : std::vector<double>(m.rows.size(), 0.0),
                            budget_stopped = has_stages ? m.Numbers("budget_stopped_plans")
                                                        : std::vector<double>(m.rows.size(), 0.0);
  // Older result folders have no crash classes.
  const bool has_classes = m.ColumnIndex("crash_class") >= 0;
  const std::vector<std::string> crash_class =
      has_classes ? m.Strings("crash_class") : std::vector<std::string>(m.rows.size(), "n/a");
  const std::vector<double> cross =
      has_classes ? m.Numbers("max_cross_track_m") : std::vector<double>(m.rows.size(), 0.0);
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    Agg& a = agg[strategy[i]];
    ++a.missions;
    if (crashes[i] > 0) {
      ++a.crash_classes[crash_class[i]];
      a.defect_crashes += crash_class[i] == "planner" || crash_class[i] == "follower";
    }
    a.max_cross_track = std::max(a.max_cross_track, cross[i]);
    a.attempted += static_cast<std::int64_t>(attempted[i]);
    a.reached += static_cast<std::int64_t>(reached[i]);
    a.crashes += static_cast<std::int64_t>(crashes[i]);
    a.plans += static_cast<std::int64_t>(plans[i]);
    a.staged_solved += static_cast<std::int64_t>(staged_solved[i]);
    a.pose_paths += static_cast<std::int64_t>(pose_paths[i]);
    a.budget_stopped += static_cast<std::int64_t>(budget_stopped[i]);
  }
  for (const auto& [name, rows] : goals) {
    for (const auto& [key, r] : rows) {
      if (r.outcome != "reached") continue;
      agg[name].time.push_back(r.time);
      agg[name].energy.push_back(r.energy / 1000.0);
      agg[name].cost.push_back(r.cost);
      agg[name].expansions.push_back(r.expansions);
    }
  }
  std::vector<std::vector<std::string>> rows;
  std::map<std::string, Interval> failure;
  for (sim::Strategy s : kStrategies) {
    const std::string name(EnumToString(s));
    if (!agg.count(name)) continue;
    const Agg& a = agg.at(name);
    failure[name] = ProportionInterval(a.crashes, a.attempted);
    auto mean = [](const std::vector<double>& v, int d) {
      return v.size() >= 2 ? FormatInterval(MeanInterval(v), d) : std::string("n/a");
    };
    std::string classes;
    for (const auto& [k, n] : a.crash_classes) {
      classes += (classes.empty() ? "" : ", ") + k + " " + std::to_string(n);
    }
    rows.push_back({name, std::to_string(a.missions), std::to_string(a.attempted),
                    std::to_string(a.reached), std::to_string(a.crashes),
                    classes.empty() ? std::string("-") : classes, FormatFixed(a.max_cross_track, 2),
                    FormatInterval(failure[name], 3), mean(a.time, 1), mean(a.energy, 2),
                    mean(a.cost, 0), mean(a.expansions, 0)});
  }
  SummaryOutput out;
  std::ostringstream md;
  md << "Missions of " << input.parameters.at("goals") << " goals (fewer with --quick) in world `"
     << input.parameters.at("world") << "`, planner `" << input.parameters.at("planner") << "`; "
     << input.runs << " runs. Failure rate = crashes per attempted goal (Wilson 95 %); "
     << "time, energy, cost and expansions are per reached goal (mean, 95 % interval). Cost is "
     << "the first plan's cost in each strategy's own objective, so it compares like with like "
     << "only between strategies of the same cost model (2d/3d: distance only).\n\n"
     << MarkdownTable({"strategy", "missions", "goals attempted", "reached", "crashes",
                       "crash classes (planner and follower are defects)",
                       "largest distance from path (m)", "failure rate", "time / goal (s)",
                       "energy / goal (kJ)", "cost / goal", "expansions / goal"},
                      rows)
     << StageTable(agg, has_stages, input.parameters.at("max-expansions"))
     << "\nPaired comparisons below use the goals both strategies reached (same run, same "
        "goal): `xR` is the ratio of the sums, `diff` the mean paired difference.\n";
  out.markdown = md.str();

  auto paired_claim = [&](const std::string& text, const std::string& a, const std::string& b,
                          double GoalRow::*field, Direction d, int digits) {
    const Paired p = Compare(goals, a, b, field);
    out.claims.push_back({text, b + " vs " + a + ": " + p.Text(digits), p.Verdict(d)});
  };
  auto failure_text = [&](const std::string& name) {
    return failure.count(name) ? FormatInterval(failure.at(name), 3) : std::string("n/a");
  };
  // 2-D worse than 3-D in every measure.
  paired_claim("2-D takes longer than 3-D (fig. 6.2)", "3d", "2d", &GoalRow::time,
               Direction::kHigher, 1);
  paired_claim("2-D uses more energy than 3-D (fig. 6.2)", "3d", "2d", &GoalRow::energy,
               Direction::kHigher, 0);
  paired_claim("2-D costs more than 3-D (fig. 6.2; same objective)", "3d", "2d", &GoalRow::cost,
               Direction::kHigher, 1);
  paired_claim("2-D needs more expansions than 3-D (fig. 6.2)", "3d", "2d", &GoalRow::expansions,
               Direction::kHigher, 0);
  {
    const Interval f2 = failure.count("2d") ? failure.at("2d") : Interval{};
    const Interval f3 = failure.count("3d") ? failure.at("3d") : Interval{};
    out.claims.push_back({"2-D fails more often than 3-D (fig. 6.2)",
                          "2d " + failure_text("2d") + " vs 3d " + failure_text("3d"),
                          f2.low > f3.high            ? "holds"
                          : f2.estimate > f3.estimate ? "partly"
                                                      : "does not hold"});
  }
  // Risk: failure rate to about a quarter, time slightly up.
  {
    const Interval f3 = failure.count("3d") ? failure.at("3d") : Interval{};
    const Interval fr = failure.count("risk") ? failure.at("risk") : Interval{};
    const double ratio = f3.estimate > 0 ? fr.estimate / f3.estimate : 0.0;
    std::string verdict;
    if (f3.estimate <= 0) {
      verdict = "not testable here (3d never crashed)";
    } else if (fr.high < f3.low && ratio >= 0.125 && ratio <= 0.5) {
      verdict = "holds";
    } else if (fr.estimate < f3.estimate) {
      verdict = "partly (lower, but not clearly about a quarter)";
    } else {
      verdict = "does not hold";
    }
    out.claims.push_back({"adding risk cuts the failure rate to about a quarter (fig. 6.2)",
                          "risk " + failure_text("risk") + " vs 3d " + failure_text("3d") +
                              ": ratio " + FormatFixed(ratio, 2),
                          verdict});
  }
  paired_claim("adding risk raises the traversal time slightly (fig. 6.2)", "3d", "risk",
               &GoalRow::time, Direction::kHigher, 1);
  // Height prior.
  paired_claim("the height prior lowers the traversal time (fig. 6.2)", "risk", "prior",
               &GoalRow::time, Direction::kLower, 1);
  {
    const Interval fr = failure.count("risk") ? failure.at("risk") : Interval{};
    const Interval fp = failure.count("prior") ? failure.at("prior") : Interval{};
    out.claims.push_back({"the height prior lowers the failure rate (fig. 6.2)",
                          "prior " + failure_text("prior") + " vs risk " + failure_text("risk"),
                          fp.high < fr.low            ? "holds"
                          : fp.estimate < fr.estimate ? "partly"
                                                      : "does not hold"});
  }
  paired_claim("the height prior raises the energy slightly (fig. 6.2)", "risk", "prior",
               &GoalRow::energy, Direction::kHigher, 0);
  paired_claim("the height prior lowers the total cost (fig. 6.2; objectives differ)", "risk",
               "prior", &GoalRow::cost, Direction::kLower, 1);
  // Smoothness.
  paired_claim("smoothness lowers the traversal time (fig. 6.2)", "prior", "smooth", &GoalRow::time,
               Direction::kLower, 1);
  paired_claim("smoothness lowers the cost (fig. 6.2; objectives differ)", "prior", "smooth",
               &GoalRow::cost, Direction::kLower, 1);
  paired_claim("smoothness raises the iterations markedly (fig. 6.2)", "prior", "smooth",
               &GoalRow::expansions, Direction::kHigher, 0);

  const std::string plot = "strategies.png";
  if (RunPlotScript("strategies.py", {"--missions", m.path, "--goals", goal_table.path, "--out",
                                      input.out_dir + "/" + plot})) {
    out.plots.push_back(plot);
  }
  return out;
}

}  // namespace riskplan::experiments
