// Dijkstra, A*, weighted A* and greedy best-first search (thesis ch. 3.1, 5.2.4) over any graph
// of the planners' graph concept: ForEachSuccessor, MakeHeuristic, ForEachVertexAt, CellOf,
// CellIdOf, ContainsCell, IsEnterable, AccumulateEdge, NumVertices. The algorithm holds no
// graph-specific code.
//
// f = g + h for Dijkstra (h = 0), A*, weighted A* (h = alpha * h_d + h_s); f = h for greedy.
// Exact variants re-open a vertex whose g improves after expansion, so an admissible but
// inconsistent heuristic still yields an optimal path; weighted A* does not re-open (its alpha
// bound holds with a consistent heuristic, Likhachev et al. 2003). An improvement counts only
// above a relative 1e-12 (internal/improvement.h): with a consistent heuristic no vertex is then
// re-opened on the rounding noise between equal sums of sqrt 2 and sqrt 3; Summary::reopened
// counts the re-openings. The heap orders by f rounded to a relative 2^-32 (OrderKey), so that f
// values equal up to rounding noise tie exactly and the tie-breaking rule, then the vertex id,
// decides among them; the returned cost is within a relative 2^-32 of the optimum (expansions
// match warthog's on the MovingAI maps within 0.001 %, docs/PERFORMANCE.md).
// Planner lifecycle (OMPL): construct on a graph, Solve any number of times (state is reset
// lazily, by generation stamps), Clear to release memory.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "riskplan/planners/internal/best_first_loop.h"
#include "riskplan/planners/internal/endpoints.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_state.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan {

// kRoundedKeys: see internal/best_first_loop.h (false only for the backward baseline).
template <class Graph, bool kRoundedKeys = true>
class BestFirstSearch {
 public:
  explicit BestFirstSearch(const Graph& graph) : graph_(&graph) {}

  SearchSummary Solve(const SearchQuery& query, const SearchOptions& options) {
    StopWatch watch;
    SearchSummary s;
    std::string error;
    if (!options.IsValid(&error)) {
      s.status = SearchStatus::kInvalidOptions;
      s.message = error;
      return s;
    }
    if (!internal::ValidateQuery(*graph_, query, &s)) return s;
    const CellId goal = graph_->map().geometry().Id(query.goal);
    Run(query.start, query.start_heading, query.goal, options, &s, watch,
        [&](VertexId v) { return graph_->CellIdOf(v) == goal; });
    s.time_in_seconds = watch.Seconds();
    return s;
  }

  // From every vertex at `from` to the first vertex popped among those at (to, to_heading), with
  // valid options and endpoints (the caller checked them). The backward baseline runs this on a
  // ReversedGraph: from the goal cell to the start.
  SearchSummary SolveToVertices(const Cell& from, const Cell& to, int to_heading,
                                const SearchOptions& options) {
    StopWatch watch;
    SearchSummary s;
    const CellId to_cell = graph_->map().geometry().Id(to);
    targets_.clear();
    graph_->ForEachVertexAt(to, to_heading, [&](VertexId v) { targets_.push_back(v); });
    Run(from, kAnyHeading, to, options, &s, watch, [&](VertexId v) {
      if (graph_->CellIdOf(v) != to_cell) return false;
      for (VertexId w : targets_) {
        if (w == v) return true;
      }
      return false;
    });
    s.time_in_seconds = watch.Seconds();
    return s;
  }

  void Clear() {
    state_.Release();
    open_.Release();
  }
  // The state of the last search (g-values, parents), e.g. for heuristic reuse.
  const SearchState& state() const { return state_; }

 private:
  template <class IsTarget>
  void Run(const Cell& from, int from_heading, const Cell& to, const SearchOptions& o,
           SearchSummary* s, const StopWatch& watch, IsTarget is_target) {
    const HeuristicOptions hopt = o.Heuristic();
    const auto h = graph_->MakeHeuristic(to, hopt, /*reverse=*/false);
    const bool greedy = o.algorithm == SearchAlgorithm::kGreedy;
    const bool exact =
        o.algorithm == SearchAlgorithm::kDijkstra || o.algorithm == SearchAlgorithm::kAStar ||
        (o.algorithm == SearchAlgorithm::kWeightedAStar && o.heuristic_weight == 1.0);
    internal::BestFirstRules rules;
    rules.g_weight = greedy ? 0.0 : 1.0;
    rules.reopen = exact;
    rules.tie_breaking = o.tie_breaking;

    state_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    open_.Clear();
    graph_->ForEachVertexAt(from, from_heading, [&](VertexId v) {
      internal::SeedBestFirst<kRoundedKeys>(rules, h, v, &state_, &open_, s);
    });
    internal::StopChecker stop(o.stop, watch);
    if (stop.CancelledAtStart(s)) return;
    internal::RunBestFirst<kRoundedKeys>(
        *graph_, rules, h, &state_, &open_, &stop,
        [&](VertexId v, const SearchNode&) {
          if (!is_target(v)) return false;
          Finish(v, o, exact, s);
          return true;
        },
        [&](VertexId v) {
          if (o.record_expanded) s->expanded.push_back(v);
        },
        s);
  }

  void Finish(VertexId goal_vertex, const SearchOptions& o, bool exact, SearchSummary* s) {
    internal::FillPath(*graph_, state_.PathTo(goal_vertex), s);
    s->cost = state_.Get(goal_vertex).g;
    s->status = SearchStatus::kSolved;
    if (o.risk_heuristic || o.algorithm == SearchAlgorithm::kGreedy) {
      s->quality = ResultQuality::kHeuristic;
    } else if (exact) {
      s->quality = ResultQuality::kExact;
    } else {
      s->quality = ResultQuality::kBoundedSuboptimal;
      s->suboptimality_bound = o.heuristic_weight;
    }
  }

  const Graph* graph_;
  SearchState state_;
  internal::LoopOpenList<kRoundedKeys> open_;
  std::vector<VertexId> targets_;
};

}  // namespace riskplan
