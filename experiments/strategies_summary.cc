// The summary of `riskplan experiment strategies` (strategies_experiment.cc), from its CSVs alone:
// per strategy the failure rates (per attempted goal, per mission, per km flown), the crash
// classes, per-goal means and one realised cost shared by all strategies; where the flown paths
// came from (the staged pipeline's stages); and the claims of thesis fig. 6.2 as verdicts
// (framework/verdict.h) on paired comparisons over every goal two strategies both attempted
// (experiments/internal/strategies_measures.h says how unreached goals count).
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "riskplan/experiments/flight_runs.h"
#include "riskplan/experiments/internal/strategies.h"
#include "riskplan/experiments/internal/strategies_measures.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/framework/verdict.h"
#include "riskplan/sim/mission.h"

namespace riskplan::experiments {
namespace {

// Per strategy, from missions.csv.
struct Agg {
  std::int64_t missions = 0, crashed_missions = 0, attempted = 0, reached = 0, crashes = 0,
               defect_crashes = 0;
  double km = 0.0, max_cross_track = 0.0;
  std::map<std::string, int> crash_classes;
  std::int64_t plans = 0, staged_solved = 0, pose_paths = 0, budget_stopped = 0;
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
  const AttemptsByStrategy attempts = ReadAttempts(goal_table);
  std::map<std::string, Agg> agg;
  const std::vector<std::string> strategy = m.Strings("strategy");
  const std::vector<double> attempted = m.Numbers("goals_attempted"),
                            reached = m.Numbers("goals_reached"), crashes = m.Numbers("crashes"),
                            distance = m.Numbers("distance_m");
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
      ++a.crashed_missions;
      ++a.crash_classes[crash_class[i]];
      a.defect_crashes += crash_class[i] == "planner" || crash_class[i] == "follower";
    }
    a.max_cross_track = std::max(a.max_cross_track, cross[i]);
    a.attempted += static_cast<std::int64_t>(attempted[i]);
    a.reached += static_cast<std::int64_t>(reached[i]);
    a.crashes += static_cast<std::int64_t>(crashes[i]);
    a.km += distance[i] / 1000.0;
    a.plans += static_cast<std::int64_t>(plans[i]);
    a.staged_solved += static_cast<std::int64_t>(staged_solved[i]);
    a.pose_paths += static_cast<std::int64_t>(pose_paths[i]);
    a.budget_stopped += static_cast<std::int64_t>(budget_stopped[i]);
  }
  // The goal timeout of the runs: the simulator's default, 60 s with --quick.
  const auto quick = m.meta.find("quick");
  const double timeout = quick != m.meta.end() && quick->second == "1"
                             ? 60.0
                             : sim::MissionOptions{}.goal_timeout_in_seconds;
  const RealisedCostWeights base_weights;

  auto mean = [](std::vector<double> v, int d) {
    return v.size() >= 2 ? FormatInterval(MeanInterval(v), d) : std::string("n/a");
  };
  std::vector<std::vector<std::string>> rows;
  std::int64_t all_defects = 0, all_crashes = 0;
  for (sim::Strategy s : kStrategies) {
    const std::string name(EnumToString(s));
    if (!agg.count(name)) continue;
    const Agg& a = agg.at(name);
    all_defects += a.defect_crashes;
    all_crashes += a.crashes;
    std::vector<double> time, energy, cost, expansions;
    if (attempts.count(name)) {
      for (const auto& [key, g] : attempts.at(name)) {
        cost.push_back(RealisedCost(g, base_weights));
        if (!g.reached()) continue;
        time.push_back(g.time_s);
        energy.push_back(g.energy_j / 1000.0);
        expansions.push_back(g.expansions);
      }
    }
    std::string classes;
    for (const auto& [k, n] : a.crash_classes) {
      classes += (classes.empty() ? "" : ", ") + k + " " + std::to_string(n);
    }
    rows.push_back(
        {name, std::to_string(a.missions), std::to_string(a.attempted), std::to_string(a.reached),
         std::to_string(a.crashes), classes.empty() ? std::string("-") : classes,
         std::to_string(a.defect_crashes), FormatFixed(a.max_cross_track, 2),
         FormatInterval(ProportionInterval(a.crashes, a.attempted), 3),
         FormatInterval(ProportionInterval(a.crashed_missions, a.missions), 2),
         FormatFixed(a.km, 2), a.km > 0 ? FormatFixed(a.crashes / a.km, 2) : std::string("n/a"),
         mean(time, 1), mean(energy, 2), mean(cost, 1), mean(expansions, 0)});
  }
  SummaryOutput out;
  std::ostringstream md;
  md << "Missions of " << input.parameters.at("goals") << " goals (fewer with --quick) in world `"
     << input.parameters.at("world") << "`, planner `" << input.parameters.at("planner") << "`, "
     << PresetText(input.parameters) << "; " << input.runs << " runs. " << kPresetReason
     << "\n\nFailure rates: crashes per attempted goal and crashed missions per mission (Wilson "
        "95 %), crashes per km flown. Time, energy and expansions are per reached goal; the "
        "realised cost is per attempted goal (mean, 95 % interval). Crash classes follow "
        "sim/crash_attribution.h; `planner` and `follower` crashes are defects of the "
        "simulator's planning or following, not risks the planner took.\n\n"
     << MarkdownTable(
            {"strategy", "missions", "goals attempted", "reached", "crashes", "crash classes",
             "defect crashes (planner, follower)", "largest distance from path (m)",
             "crashes / attempted goal", "crashed missions / mission", "km flown", "crashes / km",
             "time / reached goal (s)", "energy / reached goal (kJ)",
             "realised cost / attempted goal", "expansions / reached goal"},
            rows)
     << StageTable(agg, has_stages, input.parameters.at("max-expansions"))
     << "\n**Realised cost.** Each strategy plans in its own objective, so planned costs do not "
        "compare across strategies. Every attempted goal is scored instead by what the flight "
        "did, in one cost in the thesis's order (safety, then time, then energy): cost = w_crash "
        "[crashed] + w_timeout [timed out] + w_time time + w_energy energy, with "
     << base_weights.Text()
     << ". A crash weighs about 40 goals' flight time; a goal's energy (a few kJ) weighs a few "
        "seconds.\n\n**Pairing.** Every comparison of two strategies uses every goal (run, "
        "index) that both attempted. A goal one of them did not reach stays in: its realised "
        "cost carries the crash or timeout weight plus the time and energy it spent; its time "
        "counts as the goal timeout ("
     << FormatFixed(timeout, 0)
     << " s; it did not arrive within it); its energy and expansions are what it spent (a lower "
        "bound). Ratios are mean(B) / mean(A) over the pairs with a delta-method 95 % interval; "
        "failure rates compare as a Newcombe difference, a log-scale MOVER ratio (per goal, per "
        "mission) or a "
        "conditional-binomial rate ratio (per km), all from Wilson intervals; a claim on counts "
        "states the sample that would decide it by recomputing the interval at larger counts.\n\n"
        "**Size.** \"slightly\" higher = the ratio's interval inside [1, 1.15]; \"markedly\" "
        "higher = above 1.5; \"about a quarter\" = inside [0.1, 0.45] (so it excludes 1); "
        "\"every aspect\" = every measure significant in the thesis's direction.\n";

  std::vector<ClaimCheck> checks;
  auto paired = [&](const std::string& claim, const std::string& a, const std::string& b,
                    GoalMeasure measure, const ClaimRange& range,
                    const RealisedCostWeights& weights = RealisedCostWeights{}) {
    const PairedValues p = PairAttempts(attempts, a, b, measure, timeout, weights);
    std::ostringstream test;
    test << b << " / " << a << ", mean ratio over " << p.a.size()
         << " goals both attempted (unreached: " << a << " " << p.unreached_a << ", " << b << " "
         << p.unreached_b << "), delta method";
    return CheckClaim(claim, PairedRatioInterval(p.a, p.b), range,
                      static_cast<std::int64_t>(p.a.size()), "paired goals", test.str(), 3);
  };
  auto get = [&](const std::string& name) { return agg.count(name) ? agg.at(name) : Agg{}; };
  auto failure_difference = [&](const std::string& claim, const std::string& a,
                                const std::string& b, const ClaimRange& range) {
    const Agg x = get(a), y = get(b);
    const ScaledInterval effect = [x, y](double s) {
      return ProportionDifferenceInterval(s * y.crashes, s * y.attempted, s * x.crashes,
                                          s * x.attempted);
    };
    return CheckClaim(claim, effect, range, x.attempted + y.attempted, "attempted goals",
                      "crashes per attempted goal, " + b + " minus " + a + " (" +
                          std::to_string(y.crashes) + "/" + std::to_string(y.attempted) + " vs " +
                          std::to_string(x.crashes) + "/" + std::to_string(x.attempted) +
                          "), Newcombe",
                      3);
  };
  auto failure_ratio = [&](const std::string& claim, const std::string& a, const std::string& b,
                           const ClaimRange& range, const std::string& unit) {
    const Agg x = get(a), y = get(b);
    std::ostringstream test;
    if (unit == "km") {
      test << "crashes per km, " << b << " / " << a << " (" << y.crashes << " in "
           << FormatFixed(y.km, 2) << " km vs " << x.crashes << " in " << FormatFixed(x.km, 2)
           << " km), conditional binomial (Wilson)";
      const ScaledInterval effect = [x, y](double s) {
        return RateRatioInterval(s * y.crashes, s * y.km, s * x.crashes, s * x.km);
      };
      return CheckClaim(claim, effect, range, x.crashes + y.crashes, "crashes", test.str(), 3);
    }
    const bool mission = unit == "mission";
    const std::int64_t yk = mission ? y.crashed_missions : y.crashes,
                       yn = mission ? y.missions : y.attempted,
                       xk = mission ? x.crashed_missions : x.crashes,
                       xn = mission ? x.missions : x.attempted;
    test << "crashes per " << (mission ? "mission" : "attempted goal") << ", " << b << " / " << a
         << " (" << yk << "/" << yn << " vs " << xk << "/" << xn
         << "), log-scale MOVER from Wilson intervals";
    const ScaledInterval effect = [=](double s) {
      return RiskRatioInterval(s * yk, s * yn, s * xk, s * xn);
    };
    return CheckClaim(claim, effect, range, xn + yn, mission ? "missions" : "attempted goals",
                      test.str(), 3);
  };

  // 6.2.1: 2-D worse than 3-D in every aspect.
  const std::vector<ClaimCheck> aspects{
      paired("2d takes longer than 3d", "3d", "2d", GoalMeasure::kTime, kHigherRatio),
      paired("2d uses more energy than 3d", "3d", "2d", GoalMeasure::kEnergy, kHigherRatio),
      failure_difference("2d crashes more per goal than 3d", "3d", "2d",
                         ClaimRange{0.0, std::numeric_limits<double>::infinity()}),
      paired("2d has a higher realised cost than 3d", "3d", "2d", GoalMeasure::kRealisedCost,
             kHigherRatio),
      paired("2d expands more vertices than 3d", "3d", "2d", GoalMeasure::kExpansions,
             kHigherRatio)};
  for (const ClaimCheck& c : aspects) checks.push_back(c);
  checks.push_back(
      EveryAspect("the 2-D search is worse than the 3-D search in every aspect (6.2.1)", aspects));
  // 6.2.2: risk cuts the failure rate to about a quarter; time slightly up.
  checks.push_back(failure_ratio(
      "adding risk reduces the failure rate to about a quarter of 3d's, per attempted goal (6.2.2)",
      "3d", "risk", kAboutAQuarter, "goal"));
  checks.push_back(failure_ratio("... per km flown", "3d", "risk", kAboutAQuarter, "km"));
  checks.push_back(failure_ratio("... per mission", "3d", "risk", kAboutAQuarter, "mission"));
  checks.push_back(paired("adding risk increases the traversal time slightly (6.2.2)", "3d", "risk",
                          GoalMeasure::kTime, kSlightlyHigherRatio));
  // 6.2.3: the height prior.
  checks.push_back(paired("the height prior decreases the traversal time (6.2.3)", "risk", "prior",
                          GoalMeasure::kTime, kLowerRatio));
  checks.push_back(failure_difference(
      "the height prior decreases the failure rate, per attempted goal (6.2.3)", "risk", "prior",
      ClaimRange{-std::numeric_limits<double>::infinity(), 0.0}));
  checks.push_back(failure_ratio("... per km flown", "risk", "prior", kLowerRatio, "km"));
  checks.push_back(paired("the height prior increases the energy slightly (6.2.3)", "risk", "prior",
                          GoalMeasure::kEnergy, kSlightlyHigherRatio));
  checks.push_back(paired("the height prior decreases the overall cost (6.2.3)", "risk", "prior",
                          GoalMeasure::kRealisedCost, kLowerRatio));
  // 6.2.4: smoothness.
  checks.push_back(paired("smoothness decreases the traversal time (6.2.4)", "prior", "smooth",
                          GoalMeasure::kTime, kLowerRatio));
  checks.push_back(paired("smoothness decreases the total cost (6.2.4)", "prior", "smooth",
                          GoalMeasure::kRealisedCost, kLowerRatio));
  checks.push_back(
      paired("smoothness increases the iterations significantly (6.2.4; tested as "
             "markedly, over +50 %)",
             "prior", "smooth", GoalMeasure::kExpansions, kMarkedlyHigherRatio));
  // The flight model's own figures (not thesis claims).
  {
    const Interval n{static_cast<double>(all_defects), static_cast<double>(all_defects),
                     static_cast<double>(all_defects)};
    checks.push_back(CheckClaim("no crash is a defect (class planner or follower; flight model)", n,
                                ClaimRange{0.0, 0.0}, all_crashes, "crashes",
                                "a count over every strategy's crashes", 0));
    const Agg s = get("smooth");
    checks.push_back(CheckClaim(
        "`smooth` crashes on at most 2 % of its attempted goals (flight "
        "model)",
        ScaledInterval([s](double k) { return WilsonInterval(k * s.crashes, k * s.attempted); }),
        ClaimRange{0.0, 0.02}, s.attempted, "attempted goals", "Wilson", 3));
  }
  // The cost verdicts under every weight halved and doubled.
  struct CostClaim {
    std::string claim, a, b;
    ClaimRange range;
  };
  const std::vector<CostClaim> cost_claims{
      {"2d costs more than 3d", "3d", "2d", kHigherRatio},
      {"prior costs less than risk", "risk", "prior", kLowerRatio},
      {"smooth costs less than prior", "prior", "smooth", kLowerRatio}};
  std::vector<std::string> header{"claim"};
  std::vector<std::vector<std::string>> sens(cost_claims.size());
  std::vector<bool> stable(cost_claims.size(), true);
  const auto variants = WeightVariants();
  for (std::size_t k = 0; k < cost_claims.size(); ++k) sens[k].push_back(cost_claims[k].claim);
  Verdict base_verdict[3] = {};
  for (std::size_t v = 0; v < variants.size(); ++v) {
    header.push_back(variants[v].first);
    for (std::size_t k = 0; k < cost_claims.size(); ++k) {
      const CostClaim& cc = cost_claims[k];
      const ClaimCheck c =
          paired(cc.claim, cc.a, cc.b, GoalMeasure::kRealisedCost, cc.range, variants[v].second);
      if (v == 0) base_verdict[k] = c.verdict;
      stable[k] = stable[k] && c.verdict == base_verdict[k];
      sens[k].push_back(c.measured + ": " + VerdictName(c.verdict));
    }
  }
  md << "\nThe realised-cost verdicts with each weight halved (x0.5) and doubled (x2); ratio "
        "B / A and verdict:\n\n"
     << MarkdownTable(header, sens);
  for (std::size_t k = 0; k < cost_claims.size(); ++k) {
    md << "- " << cost_claims[k].claim << ": "
       << (stable[k] ? "the verdict is the same under every weight change"
                     : "the verdict changes with the weights (see the table)")
       << ".\n";
  }
  out.markdown = md.str();
  for (const ClaimCheck& c : checks) {
    out.claims.push_back(AsClaim(c));
  }

  const std::string plot = "strategies.png";
  if (RunPlotScript("strategies.py", {"--missions", m.path, "--goals", goal_table.path, "--out",
                                      input.out_dir + "/" + plot})) {
    out.plots.push_back(plot);
  }
  return out;
}

}  // namespace riskplan::experiments
