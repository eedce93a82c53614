#include "riskplan/experiments/navigation_experiment.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "riskplan/core/statistics.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/grid_graph_2d.h"

namespace riskplan::experiments {
namespace {

// core/statistics.h's definitions; 0 without replans.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  return q == 0.5 ? Median(std::move(v)) : Percentile(std::move(v), q);
}

}  // namespace

bool NavigationExperimentOptions::IsValid(std::string* error) const {
  if (planners.empty()) {
    if (error) *error = "planners is empty: choose at least one";
    return false;
  }
  for (PlannerKind p : planners) {
    if (!Offers(p, PlannerUse::kReplanOnGraph)) {
      if (error) {
        *error =
            "planners: '" + std::string(TraitsOf(p).name) +
            "' does not replan on 2-D maps (valid: " + PlannerNames(PlannerUse::kReplanOnGraph) +
            ")";
      }
      return false;
    }
  }
  if (sensor_radius_in_cells < 1) {
    if (error) {
      *error = "sensor_radius_in_cells = " + std::to_string(sensor_radius_in_cells) +
               " must be >= 1 (the agent must see the cell it moves into)";
    }
    return false;
  }
  if (max_moves < 0) {
    if (error) *error = "max_moves = " + std::to_string(max_moves) + " must be >= 0 (0: default)";
    return false;
  }
  if (!replanner.stop.IsValid(error)) return false;
  return replanner.anytime.IsValid(error);
}

ReplanTimes SummarizeTimes(const std::vector<ReplanRecord>& replans) {
  ReplanTimes t;
  std::vector<double> v;
  v.reserve(replans.size());
  for (const ReplanRecord& r : replans) {
    v.push_back(r.time_in_seconds);
    t.total += r.time_in_seconds;
    t.max = std::max(t.max, r.time_in_seconds);
  }
  t.median = Quantile(v, 0.5);
  t.p95 = Quantile(v, 0.95);
  return t;
}

std::vector<PlannerRun> RunNavigation2D(const VoxelGrid& truth, const SearchQuery& query,
                                        const NavigationExperimentOptions& options) {
  using Graph = GridGraph2D<DenseRiskMap>;
  std::vector<PlannerRun> runs;
  for (PlannerKind kind : options.planners) {
    // The agent's map: every cell unknown, and unknown cells carry no risk (free space).
    DenseRiskMap believed(VoxelGrid(truth.geometry()), RiskModelOptions{});
    const Graph graph(believed, CostModelOptions::Distance(), query.start.z);
    BestFirstSearch<Graph> fresh(graph);
    ReplanVerifier verify;
    if (options.verify) {
      verify = [&](const SearchQuery& q, const SearchSummary& s) {
        const SearchSummary f = fresh.Solve(q, SearchOptions{});
        if (f.status != s.status) return false;
        if (!s.solved()) return true;
        const double tol = 1e-9 * std::max(1.0, f.cost);
        if (s.quality == ResultQuality::kExact) return std::abs(s.cost - f.cost) <= tol;
        return s.cost >= f.cost - tol && s.cost <= s.suboptimality_bound * f.cost + tol;
      };
    }
    NavigationOptions no;
    no.sensor_radius_in_cells = options.sensor_radius_in_cells;
    no.max_moves = options.max_moves;
    PlannerRun run;
    run.planner = kind;
    run.result = Navigate(
        truth, believed, graph, query,
        [&](const SearchQuery& q) {
          return MakeReplanningPlanner(kind, graph, q, options.replanner);
        },
        no, verify);
    run.times = SummarizeTimes(run.result.replans);
    for (const ReplanRecord& r : run.result.replans) {
      run.expansions += r.expansions;
      run.heap_operations += r.heap_operations;
      run.key_updates += r.key_updates;
      run.changed_cells += r.changed_cells;
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<SummaryRow> Summarize(const std::vector<PlannerTotals>& totals, PlannerKind baseline) {
  const PlannerTotals* base = nullptr;
  for (const PlannerTotals& t : totals) {
    if (t.planner == baseline) base = &t;
  }
  std::vector<SummaryRow> rows;
  const double base_median = base ? Quantile(base->replan_seconds, 0.5) : 0.0;
  for (const PlannerTotals& t : totals) {
    SummaryRow r;
    r.totals = t;
    r.median_replan_seconds = Quantile(t.replan_seconds, 0.5);
    r.p95_replan_seconds = Quantile(t.replan_seconds, 0.95);
    auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
    if (base != nullptr) {
      r.time_ratio = ratio(base->search_seconds, t.search_seconds);
      r.expansion_ratio =
          ratio(static_cast<double>(base->expansions), static_cast<double>(t.expansions));
      r.heap_ratio =
          ratio(static_cast<double>(base->heap_operations), static_cast<double>(t.heap_operations));
      r.median_replan_ratio = ratio(base_median, r.median_replan_seconds);
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string SummaryTable(const std::vector<SummaryRow>& rows, PlannerKind baseline) {
  std::ostringstream s;
  s << "planner          problems reached  replans  search_s    expansions   heap_ops  "
       "median_us   p95_us  mismatch | x_time x_exp  x_heap x_median  (ratios: "
    << EnumToString(baseline) << " / planner)\n";
  for (const SummaryRow& r : rows) {
    const PlannerTotals& t = r.totals;
    s << std::left << std::setw(16) << EnumToString(t.planner) << std::right << std::setw(9)
      << t.problems << std::setw(8) << t.reached << std::setw(9) << t.replans << std::fixed
      << std::setprecision(4) << std::setw(10) << t.search_seconds << std::setw(14) << t.expansions
      << std::setw(11) << t.heap_operations << std::setprecision(1) << std::setw(11)
      << r.median_replan_seconds * 1e6 << std::setw(9) << r.p95_replan_seconds * 1e6
      << std::setw(10) << t.mismatches << " |" << std::setw(7) << r.time_ratio << std::setw(6)
      << r.expansion_ratio << std::setw(8) << r.heap_ratio << std::setw(9) << r.median_replan_ratio
      << "\n";
  }
  return s.str();
}

}  // namespace riskplan::experiments
