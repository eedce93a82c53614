// What a planner's descriptor builds. A descriptor is a struct with the planner's traits and the
// factory hooks those traits promise (planners/planner_registry.h lists the descriptors):
//
//   struct MyPlanner {
//     static constexpr PlannerTraits kTraits{.name = "my-planner", .one_shot = true, ...};
//     // one_shot, not own_graphs: one query on the caller's graph.
//     template <SearchGraph Graph>
//     static SearchSummary Solve(SearchCache<Graph>& searches, const SearchQuery& q,
//                                SearchOptions options);
//     // one_shot and own_graphs: a planner that builds its graphs on the caller's map.
//     template <PlanningMap Map>
//     static std::unique_ptr<OneShotOnMap> MakeOnMap(const Map& map, const CostModelOptions& cost,
//                                                    const PipelineOptions& pipeline);
//     // replanning: D* Lite's interface on `graph` (which outlives it), initialised for `query`.
//     template <SearchGraph Graph>
//     static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph,
//                                                             const SearchQuery& query,
//                                                             const ReplannerOptions& options);
//   };
//
// The factories (planners/planner_factory.h) call the hooks the traits name and no other; a
// missing one fails to compile there and in the contract test.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/anytime_options.h"
#include "riskplan/planners/planner_traits.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan {

// The searches of one graph, one per type, created on first use and kept for later queries (so
// the planners that run the same search share its buffers).
template <class Graph>
class SearchCache {
 public:
  explicit SearchCache(const Graph& graph) : graph_(&graph) {}

  template <class Search>
  Search& Get() {
    for (const Entry& e : entries_) {
      if (e.key == &kKey<Search>) return *static_cast<Search*>(e.search.get());
    }
    auto search = std::make_unique<Search>(*graph_);
    Search& out = *search;
    entries_.push_back(
        {&kKey<Search>, Erased(search.release(), [](void* p) { delete static_cast<Search*>(p); })});
    return out;
  }

 private:
  // One object per search type: its address is the type's key.
  template <class Search>
  static inline char kKey = 0;
  using Erased = std::unique_ptr<void, void (*)(void*)>;
  struct Entry {
    const void* key;
    Erased search;
  };
  const Graph* graph_;
  std::vector<Entry> entries_;
};

// A one-shot planner that builds its own graphs on a map, type-erased.
class OneShotOnMap {
 public:
  virtual ~OneShotOnMap() = default;
  virtual SearchSummary Solve(const SearchQuery& q) = 0;
};

// The interface every replanning search offers, type-erased.
class ReplanningPlanner {
 public:
  virtual ~ReplanningPlanner() = default;
  virtual SearchSummary Solve() = 0;
  virtual void MoveStart(const Cell& cell, int heading) = 0;
  virtual void NotifyCellsChanged(std::span<const CellId> cells) = 0;
  virtual const SearchQuery& query() const = 0;
};

template <class Planner>
class ReplanningAdapter final : public ReplanningPlanner {
 public:
  template <class Graph>
  explicit ReplanningAdapter(const Graph& graph) : planner_(graph) {}
  SearchSummary Solve() override { return planner_.Solve(); }
  void MoveStart(const Cell& cell, int heading) override { planner_.MoveStart(cell, heading); }
  void NotifyCellsChanged(std::span<const CellId> cells) override {
    planner_.NotifyCellsChanged(cells);
  }
  const SearchQuery& query() const override { return planner_.query(); }
  Planner& planner() { return planner_; }

 private:
  Planner planner_;
};

// Options of the planners built by MakeReplanningPlanner.
struct ReplannerOptions {
  // Expansion / time budget of each replan (0: none).
  StopCondition stop;
  // The anytime planners' schedule; the others search exactly.
  AnytimeOptions anytime;
  // D* Lite's order among keys with equal first components; unset: DStarLiteOptions' default.
  std::optional<TieBreaking> dstar_tie_breaking;
  // D* Lite and Anytime D*: let changed cells that stay enterable, and on the pose graph the
  // lookaheads a change raises, wait until the search reaches them
  // (DStarLiteOptions::defer_distant_changes); false processes every change at once.
  bool defer_distant_changes = true;
  // The risk heuristic of eq. 5.8 (not admissible) in the heuristic of the repeated forward A*,
  // Adaptive A* and MPGAA*, as in the one-shot A*. The others ignore it: the backward searches'
  // heuristics have no risk term (planners/heuristics.h), and ARA*'s bound needs an admissible
  // heuristic.
  bool risk_heuristic = false;

  // The anytime planners' options: the schedule, with the replan's stop condition.
  AnytimeOptions AnytimeWithStop() const {
    AnytimeOptions o = anytime;
    o.stop = stop;
    o.defer_distant_changes = defer_distant_changes;
    return o;
  }
};

// A `Planner` on `graph` behind ReplanningPlanner, initialised for `query` with `options`.
template <class Planner, class Graph, class Options>
std::unique_ptr<ReplanningPlanner> MakeInitializedReplanner(const Graph& graph,
                                                            const SearchQuery& query,
                                                            const Options& options) {
  auto p = std::make_unique<ReplanningAdapter<Planner>>(graph);
  p->planner().Initialize(query, options);
  return p;
}

}  // namespace riskplan
