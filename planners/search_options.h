// Options shared by the searches: the algorithm, its heuristic weighting and the stop conditions.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>

#include "riskplan/core/enum_names.h"
#include "riskplan/core/types.h"
#include "riskplan/planners/heuristics.h"
#include "riskplan/planners/moves.h"

namespace riskplan {

enum class SearchAlgorithm {
  kDijkstra,       // no heuristic
  kAStar,          // admissible heuristic, exact
  kWeightedAStar,  // alpha * h_d + h_s, within alpha of optimal (eq. 5.9)
  kGreedy,         // best-first on h alone, no guarantee
};
template <>
struct EnumNames<SearchAlgorithm> {
  static constexpr std::array<std::pair<SearchAlgorithm, std::string_view>, 4> kNames{
      {{SearchAlgorithm::kDijkstra, "dijkstra"},
       {SearchAlgorithm::kAStar, "astar"},
       {SearchAlgorithm::kWeightedAStar, "weighted-astar"},
       {SearchAlgorithm::kGreedy, "greedy"}}};
};

// Which of the open vertices with equal f a best-first search expands first. On grids many
// vertices tie on f (every cell of the parallelogram spanned by the optimal octile paths);
// preferring the larger g walks towards the goal, preferring the smaller g widens the front.
// Every choice returns an optimal path (with an exact algorithm); only the work differs.
enum class TieBreaking {
  kLargerG,   // deepest first
  kSmallerG,  // shallowest first
  kNone,      // the heap's order among equal f (no second key)
};
template <>
struct EnumNames<TieBreaking> {
  static constexpr std::array<std::pair<TieBreaking, std::string_view>, 3> kNames{
      {{TieBreaking::kLargerG, "larger-g"},
       {TieBreaking::kSmallerG, "smaller-g"},
       {TieBreaking::kNone, "none"}}};
};

// Composable stop conditions (OMPL's PlannerTerminationCondition), polled every
// `poll_interval_in_expansions` expansions; 0 means "no limit".
struct StopCondition {
  std::int64_t max_expansions = 0;
  double max_time_in_seconds = 0.0;
  const std::atomic<bool>* cancel = nullptr;
  int poll_interval_in_expansions = 256;

  bool IsValid(std::string* error) const;
};

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::kAStar;
  // alpha of eq. 5.9, used by kWeightedAStar; >= 1.
  double heuristic_weight = 1.0;
  // Add the smoothness lower bound where the graph models headings (admissible).
  bool smoothness_heuristic = true;
  // Add the risk heuristic of eq. 5.8 (not admissible: the result becomes heuristic).
  bool risk_heuristic = false;
  // Order among equal f. Larger g is the default: docs/PERFORMANCE.md measures the three.
  TieBreaking tie_breaking = TieBreaking::kLargerG;
  StopCondition stop;
  // Keep the expanded vertices in the Summary, for pictures of the search.
  bool record_expanded = false;

  bool IsValid(std::string* error) const;
  HeuristicOptions Heuristic() const;
};

// A deadline tracker for StopCondition.
class StopWatch {
 public:
  StopWatch() : start_(std::chrono::steady_clock::now()) {}
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace riskplan

namespace riskplan {

// One planning query. A goal is a cell (any heading there); a start may fix the heading the
// vehicle arrives with (pose-lifted graph), or leave it free (kAnyHeading: the first move pays no
// turn cost).
struct SearchQuery {
  Cell start;
  int start_heading = kAnyHeading;
  Cell goal;
};

}  // namespace riskplan
