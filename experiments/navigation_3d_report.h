// Records and ratio tables of the 3-D navigation benchmark (navigation_3d.h), shared by
// `riskplan navigate --world` and the `unknown-terrain` experiment: the CSV columns of one
// problem x planner row, and the comparison of every planner with its baseline (navigation_3d.h's
// BaselineOf: astar for D* Lite and the warm starts, the staged pipeline for the anytime ones).
// Ratios are baseline / planner, so higher is better; latency ratios compare the medians / p95 of
// all replans pooled over the problems (in shared-belief runs the replans are the same ones).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "riskplan/navigation/navigation_3d.h"

namespace riskplan::experiments {

// The columns after the problem's own (start, goal) of one problem x planner row.
std::vector<std::string> Navigation3DColumns();
// The cells of those columns; times in microseconds of thread CPU (cpu_*) and of the searches'
// own wall timers (wall_*).
std::vector<std::string> Navigation3DCells(const PlannerTrack& track);

// One planner over many problems.
struct PlannerAggregate {
  std::string planner;
  std::string baseline;  // empty: none
  int problems = 0;
  int reached = 0;
  std::int64_t replans = 0;
  std::int64_t expansions = 0;
  std::int64_t heap_operations = 0;
  std::int64_t mismatches = 0;
  std::vector<double> replan_seconds;  // every replan
};
struct RatioRow {
  PlannerAggregate planner;
  double total_seconds = 0.0, median_seconds = 0.0, p95_seconds = 0.0, max_seconds = 0.0;
  bool has_baseline = false;  // the baseline is among the aggregates
  double total_ratio = 0.0, median_ratio = 0.0, p95_ratio = 0.0;
  double expansion_ratio = 0.0, heap_ratio = 0.0;
};
std::vector<RatioRow> ComputeRatios(const std::vector<PlannerAggregate>& planners);
// Fixed-width text (the CLI's summary) and rows for a markdown table.
std::string RatioTableText(const std::vector<RatioRow>& rows);
std::vector<std::string> RatioTableHeader();
std::vector<std::vector<std::string>> RatioTableRows(const std::vector<RatioRow>& rows);

}  // namespace riskplan::experiments
