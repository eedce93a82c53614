// The repeated-search baseline: replanning from scratch after every change, with the
// search state reset lazily (generation stamps, planners/search_state.h) so a replan costs what
// it searches and nothing for clearing arrays -- the fair comparison for the incremental searches
// (design.md section 5). It has D* Lite's interface (Initialize, Solve, MoveStart,
// NotifyCellsChanged, ResetCostModel), so experiments can swap one for the other.
//
// Forward: A* (or Dijkstra) from the start vertices to the goal cell, BestFirstSearch itself.
// Backward: the same best-first search on the ReversedGraph, from the goal cell's vertices (all at
// g = 0) over predecessor edges to the start, with the graph's reverse heuristic h(start, v) (a
// lower bound of the cost FROM the start TO v); it ends when a start vertex is popped. Its path is
// read off the parent pointers, which point towards the goal. D* Lite searches in this direction,
// so the backward baseline separates the effect of the direction from that of reuse.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/internal/endpoints.h"
#include "riskplan/planners/internal/scratch_lifecycle.h"
#include "riskplan/planners/reversed_graph.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan {

enum class SearchDirection { kForward, kBackward };
template <>
struct EnumNames<SearchDirection> {
  static constexpr std::array<std::pair<SearchDirection, std::string_view>, 2> kNames{
      {{SearchDirection::kForward, "forward"}, {SearchDirection::kBackward, "backward"}}};
};

struct RepeatedSearchOptions {
  SearchDirection direction = SearchDirection::kForward;
  // Algorithm, weight and stop conditions of each search. The backward search supports kDijkstra,
  // kAStar and kWeightedAStar; its reverse heuristic has no smoothness or risk term.
  SearchOptions search;

  bool IsValid(std::string* error) const {
    if (direction == SearchDirection::kBackward && search.algorithm == SearchAlgorithm::kGreedy) {
      if (error) *error = "search.algorithm = greedy is not offered by the backward search";
      return false;
    }
    return search.IsValid(error);
  }
};

template <class Graph>
class RepeatedSearch : public internal::ScratchLifecycle<RepeatedSearchOptions> {
 public:
  explicit RepeatedSearch(const Graph& graph)
      : graph_(&graph), forward_(graph), reversed_(graph), backward_(reversed_) {}
  // backward_ points into reversed_: not copyable, not movable.
  RepeatedSearch(const RepeatedSearch&) = delete;
  RepeatedSearch& operator=(const RepeatedSearch&) = delete;

  // A search from scratch on the current graph (lazily reset state).
  SearchSummary Solve() {
    SearchSummary s;
    if (!ValidateSetup(&s)) return s;
    if (options_.direction == SearchDirection::kForward) {
      s = forward_.Solve(query_, options_.search);
    } else {
      s = SolveBackward();
    }
    s.key_updates = s.heap_pushes;  // every push gives a vertex a new key
    s.changed_cells = TakeChangedCells();
    return s;
  }
  void ResetCostModel(const Graph& graph) { ResetGraph(graph, ""); }
  void ResetGraph(const Graph& graph, const std::string& /*reason*/) {
    graph_ = &graph;
    forward_ = BestFirstSearch<Graph>(graph);
    reversed_ = ReversedGraph<Graph>(graph);
    backward_.Clear();
  }
  void Clear() {
    forward_.Clear();
    backward_.Clear();
  }

 private:
  // The forward best-first search on the reversed graph, from the goal cell to the start
  // vertices. Its path runs goal to start; the summary gets it start to goal, with the cost terms
  // summed on the graph itself in that order.
  SearchSummary SolveBackward() {
    StopWatch watch;
    SearchSummary s;
    if (!internal::ValidateQuery(*graph_, query_, &s)) return s;
    SearchOptions o = options_.search;
    o.risk_heuristic = false;  // the reverse heuristic has no risk (nor smoothness) term
    o.tie_breaking = TieBreaking::kLargerG;
    s = backward_.SolveToVertices(query_.goal, query_.start, query_.start_heading, o);
    if (s.status == SearchStatus::kSolved) {
      internal::FillPath(*graph_, std::vector<VertexId>(s.vertices.rbegin(), s.vertices.rend()),
                         &s);
    }
    s.time_in_seconds = watch.Seconds();
    return s;
  }

  const Graph* graph_;
  BestFirstSearch<Graph> forward_;
  ReversedGraph<Graph> reversed_;
  BestFirstSearch<ReversedGraph<Graph>, /*kRoundedKeys=*/false> backward_;
};

}  // namespace riskplan
