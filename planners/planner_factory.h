// The factories of the planner registry (planners/planner_registry.h), on any SearchGraph. Each
// calls the hook of the kind's descriptor (planners/planner_hooks.h):
//   * OneShotSearches<Graph>::Solve(kind, query, options): the one-shot searches of a kind
//     (Planner<Map> in planners/planner.h adds the planners that build their own graphs);
//   * MakeReplanningPlanner(kind, graph, query, options): every planner with D* Lite's interface
//     behind ReplanningPlanner, for the navigation agents, the simulator's policies and the
//     experiments.
// Both return nothing for a kind whose traits do not offer that form (kInvalidOptions / nullptr).
#pragma once

#include <memory>
#include <string>

#include "riskplan/planners/planner_hooks.h"
#include "riskplan/planners/planner_registry.h"
#include "riskplan/planners/search_graph.h"

namespace riskplan {

// Whether descriptor P answers one query on the caller's graph (its Solve hook).
template <class P>
inline constexpr bool kSolvesOnGraph = P::kTraits.one_shot && !P::kTraits.own_graphs;

// The one-shot searches of one graph, created on first use and kept for later queries.
template <SearchGraph Graph>
class OneShotSearches {
 public:
  explicit OneShotSearches(const Graph& graph) : searches_(graph) {}

  // `options.algorithm` is set from `kind`; the graph must carry the kind's objective (safest:
  // Objective::kSafest).
  SearchSummary Solve(PlannerKind kind, const SearchQuery& q, const SearchOptions& options) {
    return VisitPlanner(kind, [&]<class P>() {
      if constexpr (kSolvesOnGraph<P>) {
        return P::Solve(searches_, q, options);
      } else {
        SearchSummary s;
        s.status = SearchStatus::kInvalidOptions;
        s.message =
            "planner '" + std::string(P::kTraits.name) +
            "' is not a one-shot search on a graph (valid: " + PlannerNames(PlannerUse::kOneShot) +
            ")";
        return s;
      }
    });
  }

 private:
  SearchCache<Graph> searches_;
};

// The replanning form of descriptor P on `graph` (which must outlive it), initialised for
// `query`; nullptr when P has none (P::kTraits.replanning is false).
template <class P, SearchGraph Graph>
std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& query,
                                                 const ReplannerOptions& options) {
  if constexpr (P::kTraits.replanning) {
    return P::MakeReplanner(graph, query, options);
  } else {
    return nullptr;
  }
}

// The replanning form of `kind` on `graph` (which must outlive it), initialised for `query`;
// nullptr when the kind has none (TraitsOf(kind).replanning is false).
template <SearchGraph Graph>
std::unique_ptr<ReplanningPlanner> MakeReplanningPlanner(PlannerKind kind, const Graph& graph,
                                                         const SearchQuery& query,
                                                         const ReplannerOptions& options) {
  return VisitPlanner(kind, [&]<class P>() { return MakeReplanner<P>(graph, query, options); });
}

}  // namespace riskplan
