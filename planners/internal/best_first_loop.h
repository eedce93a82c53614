// The one best-first loop (planners-internal): pop the best open entry, skip it if stale, stop at
// a target, expand it and relax its successors. BestFirstSearch (forward, and backward on a
// ReversedGraph) and the warm-started A* (Adaptive A*, MPGAA*) run it; they differ only in how
// they seed it, what counts as a target and the rules below.
#pragma once

#include <type_traits>

#include "riskplan/planners/internal/improvement.h"
#include "riskplan/planners/internal/open_list.h"
#include "riskplan/planners/internal/stop_checker.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_state.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::internal {

// How the loop keys its open list and treats a closed vertex whose g improves.
struct BestFirstRules {
  double g_weight = 1.0;  // f = g_weight * g + h: 1 for the A* family, 0 for greedy search
  bool reopen = true;     // re-open such a vertex (exact searches); otherwise skip it
  TieBreaking tie_breaking = TieBreaking::kLargerG;
};

// kRoundedKeys: order by OrderKey(f) (f rounded to a relative 2^-32, so that priorities equal up
// to rounding noise tie and tie_breaking decides), packed with the tie into a RoundedOpenEntry,
// and keep the expanded entry in the heap until its first improved successor replaces it (one
// sift instead of a pop's and a push's). Otherwise order by f as computed (OpenEntry) and pop the
// entry before expanding it: the keys of the backward and warm-started searches, whose recorded
// expansions depend on them.
template <bool kRoundedKeys>
using LoopOpenList = std::conditional_t<kRoundedKeys, RoundedOpenList, OpenList>;

// An entry's first key for priority f, comparable with the `f` of the loop's entries.
template <bool kRoundedKeys>
auto LoopKey(double f) {
  if constexpr (kRoundedKeys) {
    return OrderedBits(OrderKey(f));
  } else {
    return f;
  }
}

// The tie of the loop's entries for a vertex of cost-so-far g, under the rule it was made with.
template <bool kRoundedKeys>
class LoopTie {
 public:
  explicit LoopTie(TieBreaking rule) : rule_(rule), code_(rule) {}
  auto operator()(double g) const {
    if constexpr (kRoundedKeys) {
      return code_(g);
    } else {
      return TieKey(rule_, g);
    }
  }

 private:
  TieBreaking rule_;
  TieCode code_;
};

template <bool kRoundedKeys>
typename LoopOpenList<kRoundedKeys>::value_type LoopEntry(double f, double g, VertexId v,
                                                          const LoopTie<kRoundedKeys>& tie) {
  if constexpr (kRoundedKeys) {
    return {LoopKey<true>(f), v, tie(g)};
  } else {
    return {f, tie(g), v};
  }
}

// Makes v a source: g = 0, h = h(v), pushed with key h(v).
template <bool kRoundedKeys, class H>
void SeedBestFirst(const BestFirstRules& rules, const H& h, VertexId v, SearchState* state,
                   LoopOpenList<kRoundedKeys>* open, SearchSummary* s) {
  bool fresh;
  SearchNode& n = state->Touch(v, &fresh);
  n.g = 0.0;
  n.h = h(v);
  open->Push(LoopEntry<kRoundedKeys>(n.h, 0.0, v, LoopTie<kRoundedKeys>(rules.tie_breaking)));
  ++s->heap_pushes;
}

// Runs until at_target(v, node) returns true for a popped, non-stale vertex (it has then filled
// the summary), a stop condition fires, or the open list empties (status kNoPath).
// on_expand(v) is called for every expanded vertex. h(v) gives a fresh vertex's heuristic.
template <bool kRoundedKeys, class Graph, class H, class AtTarget, class OnExpand>
void RunBestFirst(const Graph& graph, const BestFirstRules& rules, const H& h, SearchState* state,
                  LoopOpenList<kRoundedKeys>* open, StopChecker* stop, AtTarget&& at_target,
                  OnExpand&& on_expand, SearchSummary* s) {
  const LoopTie<kRoundedKeys> tie(rules.tie_breaking);
  while (!open->Empty()) {
    const auto top = open->Top();
    ++s->heap_pops;
    SearchNode& node = state->Get(top.v);
    // Stale: g improved since the push (so f dropped), or already expanded without re-opening.
    if (top.f > LoopKey<kRoundedKeys>(rules.g_weight * node.g + node.h) ||
        (!rules.reopen && state->Closed(top.v))) {
      open->Pop();
      continue;
    }
    bool top_in_heap = true;
    if constexpr (!kRoundedKeys) {
      open->Pop();
      top_in_heap = false;
    }
    if (at_target(top.v, node)) return;
    if (stop->ShouldStop(s->expansions, s)) return;
    state->Close(top.v);
    ++s->expansions;
    on_expand(top.v);
    const double g = node.g;
    graph.ForEachSuccessor(top.v, [&](VertexId w, double c) {
      const double ng = g + c;
      bool fresh;
      SearchNode& m = state->Touch(w, &fresh);
      if (fresh) m.h = h(w);
      if (!Improves(ng, m.g)) return;  // see internal/improvement.h
      if (state->Closed(w)) {
        if (!rules.reopen) return;
        ++s->reopened;
      }
      m.g = ng;
      m.parent = top.v;
      state->Reopen(w);
      const auto e = LoopEntry<kRoundedKeys>(rules.g_weight * ng + m.h, ng, w, tie);
      if (top_in_heap) {
        open->ReplaceTop(e);
        top_in_heap = false;
      } else {
        open->Push(e);
      }
      ++s->heap_pushes;
      ++s->generated;
    });
    if (top_in_heap) open->Pop();
  }
  s->status = SearchStatus::kNoPath;
  s->message = "the goal is not reachable from the start";
}

}  // namespace riskplan::internal
