// The unknown-terrain navigation experiment in 2-D: on a MovingAI map and
// scenario, every chosen replanning search drives the same agent (free-space assumption, sensing
// the true map within a radius after every move, one cell per move; navigation/navigation_2d.h),
// and per problem x planner we keep the replans' figures; the summary compares every planner with
// the repeated forward A* baseline (lazily reset state) on the same problems.
//
// Time is the searches' own timers (SearchSummary::time_in_seconds: MoveStart + change
// processing + Solve), not sensing or bookkeeping. Different planners may break ties between
// equally short paths differently, so their agents can walk different (equally justified)
// routes: the problems are the same, the replans not one for one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/navigation/navigation_2d.h"

namespace riskplan::experiments {

struct NavigationExperimentOptions {
  std::vector<PlannerKind> planners{PlannerKind::kAStar, PlannerKind::kDStarLite};
  int sensor_radius_in_cells = 10;
  std::int64_t max_moves = 0;  // 0: 4 x the cells of the map
  // Check every replan against a fresh A* on the agent's current map (exact planners: equal cost
  // to 1e-9 relative; bounded ones: within their bound) and count mismatches.
  bool verify = false;
  ReplannerOptions replanner;

  bool IsValid(std::string* error) const;
};

// Per-replan statistics of one run, in seconds.
struct ReplanTimes {
  double total = 0.0;
  double median = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};
ReplanTimes SummarizeTimes(const std::vector<ReplanRecord>& replans);

struct PlannerRun {
  PlannerKind planner = PlannerKind::kAStar;
  NavigationResult result;
  ReplanTimes times;
  std::int64_t expansions = 0;
  std::int64_t heap_operations = 0;
  std::int64_t key_updates = 0;
  std::int64_t changed_cells = 0;
};

// Runs every planner of `options` on one problem of a 2-D map (one layer, 1 m cells, unit
// distance costs as the MovingAI benchmarks price moves).
std::vector<PlannerRun> RunNavigation2D(const VoxelGrid& truth, const SearchQuery& query,
                                        const NavigationExperimentOptions& options);

// Totals per planner over many problems, and ratios baseline / planner (higher is better).
struct PlannerTotals {
  PlannerKind planner = PlannerKind::kAStar;
  int problems = 0;
  int reached = 0;
  std::int64_t replans = 0;
  std::int64_t mismatches = 0;
  double search_seconds = 0.0;
  std::int64_t expansions = 0;
  std::int64_t heap_operations = 0;
  std::vector<double> replan_seconds;  // every replan, for the median / p95 over all problems
};
struct SummaryRow {
  PlannerTotals totals;
  double median_replan_seconds = 0.0;
  double p95_replan_seconds = 0.0;
  double time_ratio = 0.0;       // baseline total search time / this planner's
  double expansion_ratio = 0.0;  // baseline expansions / this planner's
  double heap_ratio = 0.0;       // baseline heap operations / this planner's
  double median_replan_ratio = 0.0;
};
// `baseline` must be among the totals; rows in the order given.
std::vector<SummaryRow> Summarize(const std::vector<PlannerTotals>& totals, PlannerKind baseline);
std::string SummaryTable(const std::vector<SummaryRow>& rows, PlannerKind baseline);

}  // namespace riskplan::experiments
