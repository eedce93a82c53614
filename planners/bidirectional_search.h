// Bidirectional A* (or Dijkstra) of thesis ch. 3.7 / 6.5: a forward search from the start and a
// backward search from the goal cell (all its vertices: the virtual goal vertex), expanding the
// side with the smaller open list (Pohl's cardinality rule). Each side uses its own heuristic
// (forward: to the goal; backward: from the start, MakeHeuristic(start, o, reverse = true)).
// mu is the cheapest start-goal path seen through a vertex both sides have reached; the search
// stops when mu <= max(min f forward, min f backward), which is exact for admissible heuristics
// (Pohl 1971). With alpha > 1 or the risk heuristic the result is reported as heuristic.
// SearchSummary counts the forward side's expansions and the expansions when the sides first met
// and when mu last fell, so that the work after the returned path was found can be measured.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "riskplan/planners/internal/endpoints.h"
#include "riskplan/planners/internal/improvement.h"
#include "riskplan/planners/internal/open_list.h"
#include "riskplan/planners/internal/stop_checker.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_state.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan {

template <class Graph>
class BidirectionalSearch {
 public:
  explicit BidirectionalSearch(const Graph& graph) : graph_(&graph) {}

  SearchSummary Solve(const SearchQuery& q, const SearchOptions& o) {
    StopWatch watch;
    SearchSummary s;
    std::string error;
    if (!o.IsValid(&error)) {
      s.status = SearchStatus::kInvalidOptions;
      s.message = error;
      return s;
    }
    if (o.algorithm == SearchAlgorithm::kGreedy) {
      s.status = SearchStatus::kInvalidOptions;
      s.message = "algorithm: bidirectional search needs dijkstra, astar or weighted-astar";
      return s;
    }
    if (!internal::ValidateQuery(*graph_, q, &s)) return s;
    Run(q, o, &s, watch);
    s.time_in_seconds = watch.Seconds();
    return s;
  }

  void Clear() {
    for (Side* side : {&fwd_, &bwd_}) {
      side->state.Release();
      side->open.Release();
    }
  }

 private:
  struct Side {
    SearchState state;
    internal::OpenList open;
  };

  void Run(const SearchQuery& q, const SearchOptions& o, SearchSummary* s, const StopWatch& watch) {
    const HeuristicOptions hopt = o.Heuristic();
    HeuristicOptions back_opt = hopt;
    back_opt.smoothness = false;
    back_opt.risk = false;
    const auto hf = graph_->MakeHeuristic(q.goal, hopt, /*reverse=*/false);
    const auto hb = graph_->MakeHeuristic(q.start, back_opt, /*reverse=*/true);
    const std::size_t n = static_cast<std::size_t>(graph_->NumVertices());
    const CellId goal = graph_->map().geometry().Id(q.goal);
    const double inf = std::numeric_limits<double>::infinity();
    fwd_.state.Begin(n);
    bwd_.state.Begin(n);
    fwd_.open.Clear();
    bwd_.open.Clear();
    double mu = inf;
    VertexId meet = kInvalidVertex;

    auto seed = [&](Side& side, const auto& h, VertexId v) {
      bool fresh;
      SearchNode& node = side.state.Touch(v, &fresh);
      node.g = 0.0;
      node.h = h(v);
      side.open.Push({node.h, 0.0f, v});
      ++s->heap_pushes;
    };
    graph_->ForEachVertexAt(q.start, q.start_heading, [&](VertexId v) { seed(fwd_, hf, v); });
    graph_->ForEachVertexAt(q.goal, kAnyHeading, [&](VertexId v) { seed(bwd_, hb, v); });
    // A start vertex at the goal cell is a zero-cost meeting point.
    graph_->ForEachVertexAt(q.start, q.start_heading, [&](VertexId v) {
      if (graph_->CellIdOf(v) == goal && mu > 0.0) {
        mu = 0.0;
        meet = v;
      }
    });

    internal::StopChecker stop(o.stop, watch);
    if (stop.CancelledAtStart(s)) return;
    while (!fwd_.open.Empty() && !bwd_.open.Empty()) {
      if (mu <= std::max(fwd_.open.Top().f, bwd_.open.Top().f)) break;
      if (stop.ShouldStop(s->expansions, s)) return;
      const bool forward = fwd_.open.Size() <= bwd_.open.Size();
      Side& me = forward ? fwd_ : bwd_;
      Side& other = forward ? bwd_ : fwd_;
      const internal::OpenEntry top = me.open.Pop();
      ++s->heap_pops;
      SearchNode& node = me.state.Get(top.v);
      if (top.f > node.g + node.h) continue;  // stale
      me.state.Close(top.v);
      ++s->expansions;
      if (forward) ++s->forward_expansions;
      if (o.record_expanded) s->expanded.push_back(top.v);
      const double g = node.g;
      auto relax = [&](VertexId w, double c) {
        const double ng = g + c;
        bool fresh;
        SearchNode& m = me.state.Touch(w, &fresh);
        if (fresh) m.h = forward ? hf(w) : hb(w);
        if (internal::Improves(ng, m.g)) {  // see internal/improvement.h
          if (me.state.Closed(w)) ++s->reopened;
          m.g = ng;
          m.parent = top.v;
          me.state.Reopen(w);
          me.open.Push({ng + m.h, internal::TieKey(TieBreaking::kLargerG, ng), w});
          ++s->heap_pushes;
          ++s->generated;
        }
        if (other.state.Seen(w)) {
          const double through = m.g + other.state.Get(w).g;
          if (through < mu) {
            if (meet == kInvalidVertex) s->expansions_at_first_meet = s->expansions;
            s->expansions_at_last_meet = s->expansions;
            mu = through;
            meet = w;
          }
        }
      };
      if (forward) {
        graph_->ForEachSuccessor(top.v, relax);
      } else {
        graph_->ForEachPredecessor(top.v, relax);
      }
    }
    if (meet == kInvalidVertex) {
      s->status = SearchStatus::kNoPath;
      s->message = "the goal is not reachable from the start";
      return;
    }
    std::vector<VertexId> path = fwd_.state.PathTo(meet);
    for (VertexId v = bwd_.state.Get(meet).parent; v != kInvalidVertex;
         v = bwd_.state.Get(v).parent) {
      path.push_back(v);
    }
    internal::FillPath(*graph_, std::move(path), s);
    s->status = SearchStatus::kSolved;
    const bool exact = !o.risk_heuristic && (o.algorithm != SearchAlgorithm::kWeightedAStar ||
                                             o.heuristic_weight == 1.0);
    // mu is the cost of the path through `meet` when it was found; the parents along it may have
    // improved since. Exact searches stop only once mu is optimal, so the path costs mu; otherwise
    // the path's own edges give its cost.
    s->cost = exact ? mu : s->breakdown.total;
    s->quality = exact ? ResultQuality::kExact : ResultQuality::kHeuristic;
  }

  const Graph* graph_;
  Side fwd_;
  Side bwd_;
};

}  // namespace riskplan
