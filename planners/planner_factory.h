// The factories of the planner registry (planners/planner_registry.h), on any SearchGraph:
//   * OneShotSearches<Graph>::Solve(kind, query, options): the one-shot searches of a kind
//     (Planner<Map> in planners/planner.h adds the staged pipeline, which builds its own graphs);
//   * MakeReplanningPlanner(kind, graph, query, options): every planner with D* Lite's interface
//     behind ReplanningPlanner, for the navigation agents, the simulator's policies and the
//     experiments.
// Both return nothing for a kind whose traits do not offer that form (kInvalidOptions / nullptr).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <type_traits>

#include "riskplan/planners/anytime_dstar.h"
#include "riskplan/planners/ara_star.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/bidirectional_search.h"
#include "riskplan/planners/dstar_lite.h"
#include "riskplan/planners/planner_registry.h"
#include "riskplan/planners/repeated_search.h"
#include "riskplan/planners/search_graph.h"
#include "riskplan/planners/staged_pipeline.h"
#include "riskplan/planners/warm_start_astar.h"

namespace riskplan {

// The one-shot searches of one graph, created on first use and kept for later queries.
template <SearchGraph Graph>
class OneShotSearches {
 public:
  explicit OneShotSearches(const Graph& graph) : graph_(&graph) {}

  // `options.algorithm` is set from `kind`; the graph must carry the kind's objective (safest:
  // Objective::kSafest).
  SearchSummary Solve(PlannerKind kind, const SearchQuery& q, SearchOptions options) {
    switch (kind) {
      case PlannerKind::kDijkstra:
      case PlannerKind::kSafest:
        options.algorithm = SearchAlgorithm::kDijkstra;
        break;
      case PlannerKind::kAStar:
        options.algorithm = SearchAlgorithm::kAStar;
        break;
      case PlannerKind::kWeightedAStar:
      case PlannerKind::kBidirectional:
        options.algorithm = options.heuristic_weight == 1.0 ? SearchAlgorithm::kAStar
                                                            : SearchAlgorithm::kWeightedAStar;
        break;
      case PlannerKind::kGreedy:
        options.algorithm = SearchAlgorithm::kGreedy;
        break;
      default: {
        SearchSummary s;
        s.status = SearchStatus::kInvalidOptions;
        s.message =
            "planner '" + std::string(TraitsOf(kind).name) +
            "' is not a one-shot search on a graph (valid: " + PlannerNames(PlannerUse::kOneShot) +
            ")";
        return s;
      }
    }
    if (kind == PlannerKind::kBidirectional) {
      if (!bidirectional_) bidirectional_ = std::make_unique<BidirectionalSearch<Graph>>(*graph_);
      return bidirectional_->Solve(q, options);
    }
    if (!best_first_) best_first_ = std::make_unique<BestFirstSearch<Graph>>(*graph_);
    return best_first_->Solve(q, options);
  }

 private:
  const Graph* graph_;
  std::unique_ptr<BestFirstSearch<Graph>> best_first_;
  std::unique_ptr<BidirectionalSearch<Graph>> bidirectional_;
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

// The staged pipeline (thesis Algorithm 3) behind the replanning interface: from scratch on every
// Solve, every stage of the anytime schedule on the pose graph, no fallback (an exact last stage
// that finds no path proves there is none). Map changes need no notice: it reads the map anew.
template <PlanningMap Map>
class StagedReplanner final : public ReplanningPlanner {
 public:
  StagedReplanner(const Map& map, const CostModelOptions& cost, const SearchQuery& query,
                  const AnytimeOptions& anytime)
      : pipeline_(map, cost), query_(query) {
    options_.alpha_schedule = anytime.weight_schedule;
    options_.pose_graph_max_alpha = anytime.weight_schedule.front();
    options_.max_total_expansions = anytime.stop.max_expansions;
    options_.fallback_2d = false;
  }
  SearchSummary Solve() override { return pipeline_.Solve(query_, options_); }
  void MoveStart(const Cell& cell, int heading) override {
    query_.start = cell;
    query_.start_heading = heading;
  }
  void NotifyCellsChanged(std::span<const CellId>) override {}
  const SearchQuery& query() const override { return query_; }

 private:
  StagedPipeline<Map> pipeline_;
  SearchQuery query_;
  PipelineOptions options_;
};

// Options of the planners built by MakeReplanningPlanner.
struct ReplannerOptions {
  // Expansion / time budget of each replan (0: none).
  StopCondition stop;
  // The anytime planners' schedule; the others search exactly.
  AnytimeOptions anytime;
  // D* Lite's order among keys with equal first components; unset: DStarLiteOptions' default.
  std::optional<TieBreaking> dstar_tie_breaking;
  // The risk heuristic of eq. 5.8 (not admissible) in the heuristic of the repeated forward A*,
  // Adaptive A* and MPGAA*, as in the one-shot A*. The others ignore it: the backward searches'
  // heuristics have no risk term (planners/heuristics.h), and ARA*'s bound needs an admissible
  // heuristic.
  bool risk_heuristic = false;

  // The anytime planners' options: the schedule, with the replan's stop condition.
  AnytimeOptions AnytimeWithStop() const {
    AnytimeOptions o = anytime;
    o.stop = stop;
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

// The replanning form of `kind` on `graph` (which must outlive it), initialised for `query`;
// nullptr when the kind has none (TraitsOf(kind).replanning is false).
template <SearchGraph Graph>
std::unique_ptr<ReplanningPlanner> MakeReplanningPlanner(PlannerKind kind, const Graph& graph,
                                                         const SearchQuery& query,
                                                         const ReplannerOptions& options) {
  switch (kind) {
    case PlannerKind::kAStar:
    case PlannerKind::kBackwardAStar: {
      RepeatedSearchOptions o;
      o.direction =
          kind == PlannerKind::kAStar ? SearchDirection::kForward : SearchDirection::kBackward;
      o.search.algorithm = SearchAlgorithm::kAStar;
      o.search.stop = options.stop;
      o.search.risk_heuristic = options.risk_heuristic && kind == PlannerKind::kAStar;
      return MakeInitializedReplanner<RepeatedSearch<Graph>>(graph, query, o);
    }
    case PlannerKind::kDStarLite: {
      DStarLiteOptions o;
      o.stop = options.stop;
      if (options.dstar_tie_breaking) o.tie_breaking = *options.dstar_tie_breaking;
      return MakeInitializedReplanner<DStarLite<Graph>>(graph, query, o);
    }
    case PlannerKind::kAdaptiveAStar:
    case PlannerKind::kMultipathAStar: {
      WarmStartOptions o;
      o.mode = kind == PlannerKind::kAdaptiveAStar ? WarmStart::kAdaptive : WarmStart::kMultipath;
      o.stop = options.stop;
      o.risk_heuristic = options.risk_heuristic;
      return MakeInitializedReplanner<WarmStartAStar<Graph>>(graph, query, o);
    }
    case PlannerKind::kAraStar:
      return MakeInitializedReplanner<AraStar<Graph>>(graph, query, options.AnytimeWithStop());
    case PlannerKind::kAnytimeDStar:
      return MakeInitializedReplanner<AnytimeDStar<Graph>>(graph, query, options.AnytimeWithStop());
    case PlannerKind::kStaged: {
      using Map = std::remove_cvref_t<decltype(graph.map())>;
      return std::make_unique<StagedReplanner<Map>>(graph.map(), graph.cost(), query,
                                                    options.AnytimeWithStop());
    }
    default:
      return nullptr;
  }
}

}  // namespace riskplan
