// The side-by-side table of the latency experiment (latency_experiment.cc), shared with
// `riskplan demo`, which prints it: per planner the mission outcomes, traversal time, energy,
// replanning latency (median / p95 / max over every replan) and expansions per replan.
#pragma once

#include <string>
#include <vector>

#include "riskplan/framework/experiment.h"

namespace riskplan::experiments {

// Per planner, in the order of first appearance in `missions`. `replans` and `missions` are the
// latency experiment's tables (replans.csv, missions.csv).
struct PlannerLatency {
  std::string planner;
  int missions = 0, completed = 0, crashed = 0;
  int defect_crashes = 0;     // crash classes planner and follower (sim/crash_attribution.h)
  std::string crash_classes;  // "class x count" of every crash
  int goals_attempted = 0, goals_reached = 0;
  double time_per_goal_s = 0, energy_per_goal_kj = 0;  // mean over the reached goals' missions
  std::int64_t replans = 0;
  std::int64_t budget_stopped_replans = 0;  // replans the expansion budget stopped
  double latency_median_ms = 0, latency_p95_ms = 0, latency_max_ms = 0;
  double expansions_median = 0, expansions_p95 = 0, expansions_mean = 0;
};
std::vector<PlannerLatency> SummarisePlanners(const CsvTable& missions, const CsvTable& replans);
std::string PlannerLatencyMarkdown(const std::vector<PlannerLatency>& planners);

}  // namespace riskplan::experiments
