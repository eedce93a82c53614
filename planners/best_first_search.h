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
// values equal up to rounding noise tie exactly and the tie-breaking rule decides among them; the
// returned cost is then within a relative 2^-32 of the optimum (expansions match warthog's on
// the MovingAI maps, docs/PERFORMANCE.md).
// Planner lifecycle (OMPL): construct on a graph, Solve any number of times (state is reset
// lazily, by generation stamps), Clear to release memory.
#pragma once

#include <utility>
#include <vector>

#include "planners/internal/endpoints.h"
#include "planners/internal/improvement.h"
#include "planners/internal/open_list.h"
#include "planners/internal/stop_checker.h"
#include "planners/search_options.h"
#include "planners/search_state.h"
#include "planners/search_summary.h"

namespace riskplan {

template <class Graph>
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
    Run(query, options, &s, watch);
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
  void Run(const SearchQuery& q, const SearchOptions& o, SearchSummary* s, const StopWatch& watch) {
    const HeuristicOptions hopt = o.Heuristic();
    const auto h = graph_->MakeHeuristic(q.goal, hopt, /*reverse=*/false);
    const bool greedy = o.algorithm == SearchAlgorithm::kGreedy;
    const bool exact =
        o.algorithm == SearchAlgorithm::kDijkstra || o.algorithm == SearchAlgorithm::kAStar ||
        (o.algorithm == SearchAlgorithm::kWeightedAStar && o.heuristic_weight == 1.0);
    const bool reopen = exact;
    const double g_weight = greedy ? 0.0 : 1.0;
    const CellId goal = graph_->map().geometry().Id(q.goal);

    state_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    open_.Clear();
    graph_->ForEachVertexAt(q.start, q.start_heading, [&](VertexId v) {
      bool fresh;
      SearchNode& n = state_.Touch(v, &fresh);
      n.g = 0.0;
      n.h = h(v);
      open_.Push({internal::OrderKey(n.h), internal::TieKey(o.tie_breaking, 0.0), v});
      ++s->heap_pushes;
    });

    internal::StopChecker stop(o.stop, watch);
    if (stop.CancelledAtStart(s)) return;
    while (!open_.Empty()) {
      // The top stays in the heap until the first improved successor replaces it (ReplaceTop:
      // one sift instead of a pop's and a push's), or is popped after the expansion.
      const internal::OpenEntry top = open_.Top();
      ++s->heap_pops;
      SearchNode& node = const_cast<SearchNode&>(state_.Get(top.v));
      // Stale: g improved since the push (so f dropped), or already expanded without re-opening.
      if (top.f > internal::OrderKey(g_weight * node.g + node.h) ||
          (!reopen && state_.Closed(top.v))) {
        open_.Pop();
        continue;
      }
      if (graph_->CellIdOf(top.v) == goal) {
        Finish(top.v, o, exact, s);
        return;
      }
      if (stop.ShouldStop(s->expansions, s)) return;
      state_.Close(top.v);
      ++s->expansions;
      if (o.record_expanded) s->expanded.push_back(top.v);
      const double g = node.g;
      bool top_in_heap = true;
      graph_->ForEachSuccessor(top.v, [&](VertexId w, double c) {
        const double ng = g + c;
        bool fresh;
        SearchNode& m = state_.Touch(w, &fresh);
        if (fresh) m.h = h(w);
        if (!internal::Improves(ng, m.g)) return;  // see internal/improvement.h
        if (state_.Closed(w)) {
          if (!reopen) return;
          ++s->reopened;
        }
        m.g = ng;
        m.parent = top.v;
        state_.Reopen(w);
        const internal::OpenEntry e{internal::OrderKey(g_weight * ng + m.h),
                                    internal::TieKey(o.tie_breaking, ng), w};
        if (top_in_heap) {
          open_.ReplaceTop(e);
          top_in_heap = false;
        } else {
          open_.Push(e);
        }
        ++s->heap_pushes;
        ++s->generated;
      });
      if (top_in_heap) open_.Pop();
    }
    s->status = SearchStatus::kNoPath;
    s->message = "the goal is not reachable from the start";
  }

  void Finish(VertexId goal_vertex, const SearchOptions& o, bool exact, SearchSummary* s) {
    std::vector<VertexId> rev;
    for (VertexId v = goal_vertex; v != kInvalidVertex; v = state_.Get(v).parent) rev.push_back(v);
    internal::FillPath(*graph_, std::vector<VertexId>(rev.rbegin(), rev.rend()), s);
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
  internal::OpenList open_;
};

}  // namespace riskplan
