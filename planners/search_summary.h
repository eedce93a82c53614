// What every search returns: a status naming the cause, the path, its cost breakdown, counters and
// timings (Ceres' Solver::Summary).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/core/enum_names.h"
#include "riskplan/core/types.h"
#include "riskplan/planners/cost_model.h"

namespace riskplan {

enum class SearchStatus {
  kSolved,
  kInvalidOptions,
  kInvalidStart,     // outside the map or its risk exceeds the ceiling
  kInvalidGoal,      // likewise
  kNoPath,           // the whole reachable graph was searched
  kBudgetExhausted,  // expansion budget
  kTimeLimit,
  kCancelled,
};
template <>
struct EnumNames<SearchStatus> {
  static constexpr std::array<std::pair<SearchStatus, std::string_view>, 8> kNames{
      {{SearchStatus::kSolved, "solved"},
       {SearchStatus::kInvalidOptions, "invalid-options"},
       {SearchStatus::kInvalidStart, "invalid-start"},
       {SearchStatus::kInvalidGoal, "invalid-goal"},
       {SearchStatus::kNoPath, "no-path"},
       {SearchStatus::kBudgetExhausted, "budget-exhausted"},
       {SearchStatus::kTimeLimit, "time-limit"},
       {SearchStatus::kCancelled, "cancelled"}}};
};

// How good the returned path is guaranteed to be.
enum class ResultQuality { kNone, kExact, kBoundedSuboptimal, kHeuristic };
template <>
struct EnumNames<ResultQuality> {
  static constexpr std::array<std::pair<ResultQuality, std::string_view>, 4> kNames{
      {{ResultQuality::kNone, "none"},
       {ResultQuality::kExact, "exact"},
       {ResultQuality::kBoundedSuboptimal, "bounded"},
       {ResultQuality::kHeuristic, "heuristic"}}};
};

// Figures of one stage of the staged pipeline.
struct StageSummary {
  std::string graph;  // "cell", "pose", "2d"
  double heuristic_weight = 1.0;
  SearchStatus status = SearchStatus::kNoPath;
  double cost = 0.0;
  std::int64_t expansions = 0;
  double time_in_seconds = 0.0;
  // Anytime D*: OPEN entries re-keyed because this stage's weight differs from the last one's
  // (the size of OPEN at that moment); 0 when the weight was kept.
  std::int64_t rekeyed = 0;
};

struct SearchSummary {
  SearchStatus status = SearchStatus::kNoPath;
  std::string message;  // why, for anything but kSolved
  ResultQuality quality = ResultQuality::kNone;
  double suboptimality_bound = 1.0;  // for kBoundedSuboptimal

  std::vector<Cell> path;          // start cell ... goal cell
  std::vector<VertexId> vertices;  // the graph's vertices along the path
  double cost = 0.0;               // the objective value of the path
  CostBreakdown breakdown;

  std::int64_t expansions = 0;
  std::int64_t generated = 0;  // successors whose g improved
  std::int64_t heap_pushes = 0;
  std::int64_t heap_pops = 0;
  std::int64_t reopened = 0;  // expanded vertices whose g improved again
  // Incremental and warm-started searches (planners/dstar_lite.h and friends); 0 elsewhere.
  std::int64_t heap_updates = 0;   // in-place key changes and removals (decrease/increase-key)
  std::int64_t key_updates = 0;    // times a vertex received a new key (insert or re-key)
  std::int64_t rhs_updates = 0;    // one-step lookahead (rhs) recomputations over successors
  std::int64_t changed_cells = 0;  // cells of the change feed processed by this repair
  // Of changed_cells, those whose processing waited for the search to reach them, and the batches
  // of waiting cells this Solve processed (D* Lite and Anytime D*: defer_distant_changes).
  std::int64_t deferred_cells = 0;
  std::int64_t deferred_processed = 0;
  // Source cells whose lookahead recomputation waited the same way (on the pose graph).
  std::int64_t deferred_lookaheads = 0;
  // Anytime D*; 0 elsewhere. `rekeyed` is part of heap_updates.
  std::int64_t weight_changes = 0;  // iterations that began with a weight other than the last one
  std::int64_t rekeyed = 0;         // OPEN entries re-keyed at those weight changes
  // Bidirectional search (planners/bidirectional_search.h); 0 elsewhere.
  std::int64_t forward_expansions = 0;        // of `expansions`, the forward side's
  std::int64_t expansions_at_first_meet = 0;  // when the two sides first met (mu finite)
  std::int64_t expansions_at_last_meet = 0;   // when mu last fell: the returned path was found
  bool reinitialized = false;  // the search state was discarded and rebuilt; `note` says why
  std::string note;            // why it was re-initialised, or other facts of a solved run
  double time_in_seconds = 0.0;
  std::vector<StageSummary> stages;
  std::vector<VertexId> expanded;  // when SearchOptions::record_expanded

  bool solved() const { return status == SearchStatus::kSolved; }
  std::int64_t HeapOperations() const { return heap_pushes + heap_pops + heap_updates; }
  std::string BriefReport() const;
  std::string FullReport() const;
};

}  // namespace riskplan
