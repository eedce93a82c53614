// The summary of `riskplan experiment unknown-terrain` (unknown_terrain_experiment.cc): ratio
// tables of every planner against its baseline, pooled over the runs, and the claims of the
// targets. Computed from the CSVs alone.
#include "riskplan/experiments/internal/unknown_terrain_summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "riskplan/experiments/navigation_3d_report.h"

namespace riskplan::experiments {
namespace {

// Per planner, from a row table (a row per run x planner) and its replans table.
std::vector<PlannerAggregate> Aggregate(const CsvTable& rows, const CsvTable& replans,
                                        const std::string& time_column, bool three_d) {
  std::vector<PlannerAggregate> out;
  std::map<std::string, std::size_t> index;
  auto entry = [&](const std::string& planner) -> PlannerAggregate& {
    auto it = index.find(planner);
    if (it != index.end()) return out[it->second];
    PlannerAggregate a;
    a.planner = planner;
    PlannerKind p{};
    if (three_d && PlannerFromString(planner, PlannerUse::kReplan, &p, nullptr) &&
        BaselineOf(p) != p) {
      a.baseline = std::string(EnumToString(BaselineOf(p)));
    } else if (!three_d && planner != "astar") {
      a.baseline = "astar";
    }
    index[planner] = out.size();
    out.push_back(a);
    return out.back();
  };
  const std::vector<std::string> planners = rows.Strings("planner");
  const std::vector<std::string> outcome = rows.Strings("outcome");
  const std::vector<double> mismatches = rows.Numbers("mismatches");
  for (std::size_t i = 0; i < planners.size(); ++i) {
    PlannerAggregate& a = entry(planners[i]);
    ++a.problems;
    a.reached += outcome[i] == "reached-goal";
    a.mismatches += static_cast<std::int64_t>(mismatches[i]);
  }
  const std::vector<std::string> rp = replans.Strings("planner");
  const std::vector<double> ex = replans.Numbers("expansions");
  const std::vector<double> heap = replans.Numbers("heap_ops");
  const std::vector<double> us = replans.Numbers(time_column);
  for (std::size_t i = 0; i < rp.size(); ++i) {
    PlannerAggregate& a = entry(rp[i]);
    ++a.replans;
    a.expansions += static_cast<std::int64_t>(ex[i]);
    a.heap_operations += static_cast<std::int64_t>(heap[i]);
    a.replan_seconds.push_back(us[i] * 1e-6);
  }
  return out;
}

const RatioRow* Find(const std::vector<RatioRow>& rows, const std::string& planner) {
  for (const RatioRow& r : rows) {
    if (r.planner.planner == planner && r.has_baseline) return &r;
  }
  return nullptr;
}

void AddRatioClaim(SummaryOutput& out, const std::vector<RatioRow>& rows,
                   const std::string& planner, const std::string& claim, double RatioRow::*field,
                   double target, const std::string& reason) {
  const RatioRow* r = Find(rows, planner);
  if (r == nullptr) {
    out.claims.push_back({claim, planner + " or its baseline was not run", "not testable here"});
    return;
  }
  const double x = r->*field;
  out.claims.push_back({claim,
                        FormatFixed(x, 2) + "x (target >= " + FormatFixed(target, 0) + "x; " +
                            std::to_string(r->planner.replans) + " replans, " +
                            std::to_string(r->planner.problems) + " problems)",
                        x >= target ? "holds" : "does not hold (" + reason + ")"});
}

}  // namespace

SummaryOutput SummariseUnknownTerrain(const SummaryInput& input) {
  SummaryOutput out;
  std::ostringstream md;
  const CsvTable& nav2d = input.tables.at("nav2d");
  const CsvTable& nav3d = input.tables.at("nav3d");
  const CsvTable& rep3d = input.tables.at("replans3d");
  const auto r2 = ComputeRatios(Aggregate(nav2d, input.tables.at("replans2d"), "search_us", false));
  const auto r3 = ComputeRatios(Aggregate(nav3d, rep3d, "cpu_us", true));
  md << "### 2-D: MovingAI maps, free-space assumption, sensing radius "
     << input.parameters.at("sensor-radius")
     << " cells; each planner drives its own agent; times: the searches' own timers\n\n"
     << MarkdownTable(RatioTableHeader(), RatioTableRows(r2)) << "\n### 3-D: world `"
     << input.parameters.at("world")
     << "`, pose graph, full cost model (smooth strategy), the flights' depth camera into an "
        "OctoMap; every planner replans on the same map updates; times: thread CPU per replan\n\n"
     << MarkdownTable(RatioTableHeader(), RatioTableRows(r3));
  // Why a repair costs what it costs: the change feed per update, D* Lite's lookaheads.
  const std::vector<std::string> planner = rep3d.Strings("planner");
  const std::vector<double> changed = rep3d.Numbers("changed_cells");
  const std::vector<double> rhs = rep3d.Numbers("rhs_updates");
  const std::vector<double> cost = rep3d.Numbers("cost");
  const std::vector<double> run = rep3d.Numbers("run");
  const std::vector<double> step = rep3d.Numbers("step");
  std::vector<double> d_changed, d_rhs;
  std::map<std::pair<double, double>, double> astar_cost;
  for (std::size_t i = 0; i < planner.size(); ++i) {
    if (planner[i] == "astar") astar_cost[{run[i], step[i]}] = cost[i];
  }
  std::int64_t compared = 0, differing = 0;
  for (std::size_t i = 0; i < planner.size(); ++i) {
    if (planner[i] != "dstar-lite" || step[i] == 0) continue;
    d_changed.push_back(changed[i]);
    d_rhs.push_back(rhs[i]);
    const auto it = astar_cost.find({run[i], step[i]});
    if (it == astar_cost.end()) continue;
    ++compared;
    differing += std::abs(cost[i] - it->second) > 1e-9 * std::max(1.0, it->second);
  }
  if (!d_changed.empty()) {
    md << "\nD* Lite's repairs (3-D): changed cells per map update median "
       << FormatFixed(Median(d_changed), 0) << " (p95 "
       << FormatFixed(Percentile(d_changed, 0.95), 0) << "), one-step lookaheads per repair median "
       << FormatFixed(Median(d_rhs), 0) << " (p95 " << FormatFixed(Percentile(d_rhs, 0.95), 0)
       << ").\n";
  }
  out.markdown = md.str();

  AddRatioClaim(out, r2, "dstar-lite",
                "2-D: D* Lite at least 30x less total search time than repeated forward A*",
                &RatioRow::total_ratio, 30.0,
                "on open maps A* with the free-space assumption is cheap and a repair's fixed "
                "costs do not shrink with it");
  AddRatioClaim(out, r2, "dstar-lite", "2-D: D* Lite at least 50x fewer expansions",
                &RatioRow::expansion_ratio, 50.0, "likewise");
  AddRatioClaim(out, r3, "dstar-lite",
                "3-D pose graph: median per-replan latency of D* Lite at most 1/10 of A* from "
                "scratch on the same replans",
                &RatioRow::median_ratio, 10.0,
                "a sensor update changes many cells, ten pose vertices each");
  AddRatioClaim(out, r3, "dstar-lite",
                "3-D pose graph: p95 per-replan latency of D* Lite at most 1/5",
                &RatioRow::p95_ratio, 5.0,
                "the hard replans are those whose changes reach the search's interior");
  AddRatioClaim(out, r3, "anytime-dstar",
                "3-D: Anytime D* median per-replan latency at most 1/20 of the staged pipeline "
                "from scratch",
                &RatioRow::median_ratio, 20.0,
                "after frames below AnytimeOptions::restart_min_changed_cells it repairs at "
                "the final weight as D* Lite does, whose cost follows the frame's changed cells");
  out.claims.push_back({"3-D: D* Lite's path costs equal A*'s on every replan",
                        std::to_string(differing) + " of " + std::to_string(compared) +
                            " replans differ by more than 1e-9 relative",
                        compared == 0    ? "not testable here"
                        : differing == 0 ? "holds"
                                         : "does not hold"});
  const std::string plot = "unknown_terrain.png";
  if (RunPlotScript("unknown_terrain.py",
                    {"--replans2d", input.tables.at("replans2d").path, "--replans3d", rep3d.path,
                     "--out", input.out_dir + "/" + plot})) {
    out.plots.push_back(plot);
  }
  return out;
}

}  // namespace riskplan::experiments
