// The descriptors of the framework's own planners (planners/planner_hooks.h says what a
// descriptor holds; planners/planner_registry.h lists them). Several planners share one search
// class, so their descriptors sit together here; a new planner's descriptor goes in its own
// header.
#pragma once

#include <memory>
#include <span>
#include <type_traits>

#include "riskplan/planners/anytime_dstar.h"
#include "riskplan/planners/ara_star.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/bidirectional_search.h"
#include "riskplan/planners/dstar_lite.h"
#include "riskplan/planners/planner_hooks.h"
#include "riskplan/planners/planning_map.h"
#include "riskplan/planners/repeated_search.h"
#include "riskplan/planners/search_graph.h"
#include "riskplan/planners/staged_pipeline.h"
#include "riskplan/planners/warm_start_astar.h"

namespace riskplan {

namespace internal {

// The heuristic weight decides between A* and weighted A*.
inline SearchAlgorithm AStarForWeight(double heuristic_weight) {
  return heuristic_weight == 1.0 ? SearchAlgorithm::kAStar : SearchAlgorithm::kWeightedAStar;
}

// `Search` (BestFirstSearch or BidirectionalSearch) on the cache's graph with `algorithm`.
template <template <class> class Search, class Graph>
SearchSummary SolveWith(SearchCache<Graph>& searches, const SearchQuery& q, SearchOptions options,
                        SearchAlgorithm algorithm) {
  options.algorithm = algorithm;
  return searches.template Get<Search<Graph>>().Solve(q, options);
}

// The repeated A* from scratch, forwards (with the risk heuristic if asked) or backwards.
template <class Graph>
std::unique_ptr<ReplanningPlanner> MakeRepeatedAStar(const Graph& graph, const SearchQuery& query,
                                                     const ReplannerOptions& options,
                                                     SearchDirection direction) {
  RepeatedSearchOptions o;
  o.direction = direction;
  o.search.algorithm = SearchAlgorithm::kAStar;
  o.search.stop = options.stop;
  o.search.risk_heuristic = options.risk_heuristic && direction == SearchDirection::kForward;
  return MakeInitializedReplanner<RepeatedSearch<Graph>>(graph, query, o);
}

template <class Graph>
std::unique_ptr<ReplanningPlanner> MakeWarmStart(const Graph& graph, const SearchQuery& query,
                                                 const ReplannerOptions& options, WarmStart mode) {
  WarmStartOptions o;
  o.mode = mode;
  o.stop = options.stop;
  o.risk_heuristic = options.risk_heuristic;
  return MakeInitializedReplanner<WarmStartAStar<Graph>>(graph, query, o);
}

// The staged pipeline (thesis Algorithm 3) as a one-shot planner on a map.
template <PlanningMap Map>
class StagedOneShot final : public OneShotOnMap {
 public:
  StagedOneShot(const Map& map, const CostModelOptions& cost, const PipelineOptions& pipeline)
      : pipeline_(map, cost), options_(pipeline) {}
  SearchSummary Solve(const SearchQuery& q) override { return pipeline_.Solve(q, options_); }

 private:
  StagedPipeline<Map> pipeline_;
  PipelineOptions options_;
};

}  // namespace internal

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

struct DijkstraPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "dijkstra", .one_shot = true, .summary = "uniform-cost search"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& s, const SearchQuery& q, SearchOptions o) {
    return internal::SolveWith<BestFirstSearch>(s, q, o, SearchAlgorithm::kDijkstra);
  }
};

struct AStarPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "astar",
      .one_shot = true,
      .replanning = true,
      .summary = "A*; replanning: forward A* from scratch on every replan"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& s, const SearchQuery& q, SearchOptions o) {
    return internal::SolveWith<BestFirstSearch>(s, q, o, SearchAlgorithm::kAStar);
  }
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& o) {
    return internal::MakeRepeatedAStar(graph, q, o, SearchDirection::kForward);
  }
};

struct WeightedAStarPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "weighted-astar",
      .one_shot = true,
      .summary = "A* with the heuristic weighted by alpha (cost within alpha of the optimum)"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& s, const SearchQuery& q, SearchOptions o) {
    return internal::SolveWith<BestFirstSearch>(s, q, o,
                                                internal::AStarForWeight(o.heuristic_weight));
  }
};

struct GreedyPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "greedy",
      .one_shot = true,
      .summary = "greedy best-first search on the heuristic alone"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& s, const SearchQuery& q, SearchOptions o) {
    return internal::SolveWith<BestFirstSearch>(s, q, o, SearchAlgorithm::kGreedy);
  }
};

// Bidirectional A* (Dijkstra with --heuristic off is not offered separately).
struct BidirectionalPlanner {
  static constexpr PlannerTraits kTraits{.name = "bidirectional",
                                         .one_shot = true,
                                         .summary = "bidirectional A* (Pohl's cardinality rule)"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& s, const SearchQuery& q, SearchOptions o) {
    return internal::SolveWith<BidirectionalSearch>(s, q, o,
                                                    internal::AStarForWeight(o.heuristic_weight));
  }
};

// Dijkstra on -log(1 - r) weights (thesis ch. 3.2); the caller's graph carries that objective.
struct SafestPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "safest",
      .one_shot = true,
      .safest_objective = true,
      .summary = "Dijkstra on -log(1 - r) weights: the path most likely to survive"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& s, const SearchQuery& q, SearchOptions o) {
    return internal::SolveWith<BestFirstSearch>(s, q, o, SearchAlgorithm::kDijkstra);
  }
};

struct BackwardAStarPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "backward-astar",
      .replanning = true,
      .summary = "A* from the goal, from scratch on every replan"};
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& o) {
    return internal::MakeRepeatedAStar(graph, q, o, SearchDirection::kBackward);
  }
};

struct DStarLitePlanner {
  static constexpr PlannerTraits kTraits{
      .name = "dstar-lite",
      .replanning = true,
      .incremental = true,
      .summary = "D* Lite: repairs the previous search after map changes"};
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& options) {
    DStarLiteOptions o;
    o.stop = options.stop;
    if (options.dstar_tie_breaking) o.tie_breaking = *options.dstar_tie_breaking;
    o.defer_distant_changes = options.defer_distant_changes;
    return MakeInitializedReplanner<DStarLite<Graph>>(graph, q, o);
  }
};

// GAA*: heuristic reuse.
struct AdaptiveAStarPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "adaptive-astar",
      .replanning = true,
      .incremental = true,
      .summary = "generalised adaptive A*: reuses the heuristic learned by earlier searches"};
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& o) {
    return internal::MakeWarmStart(graph, q, o, WarmStart::kAdaptive);
  }
};

// MPGAA*: heuristic and path reuse.
struct MultipathAStarPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "mpgaa",
      .replanning = true,
      .incremental = true,
      .summary = "multipath adaptive A*: reuses heuristics and the previous path"};
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& o) {
    return internal::MakeWarmStart(graph, q, o, WarmStart::kMultipath);
  }
};

// Anytime, from scratch per replan.
struct AraStarPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "ara",
      .replanning = true,
      .anytime = true,
      .summary = "ARA*: the anytime schedule, from scratch on every replan"};
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& o) {
    return MakeInitializedReplanner<AraStar<Graph>>(graph, q, o.AnytimeWithStop());
  }
};

// Anytime and incremental.
struct AnytimeDStarPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "anytime-dstar",
      .replanning = true,
      .incremental = true,
      .anytime = true,
      .summary = "Anytime D*: the anytime schedule, repaired after map changes"};
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& o) {
    return MakeInitializedReplanner<AnytimeDStar<Graph>>(graph, q, o.AnytimeWithStop());
  }
};

// The thesis's pipeline (Algorithm 3) on its own cell and pose graphs.
struct StagedPlanner {
  static constexpr PlannerTraits kTraits{
      .name = "staged",
      .one_shot = true,
      .replanning = true,
      .anytime = true,
      .graphs = GraphBit(GraphKind::kCell) | GraphBit(GraphKind::kPose),
      .own_graphs = true,
      .summary = "the staged pipeline: decreasing alpha on the cell graph, then the pose graph"};
  template <PlanningMap Map>
  static std::unique_ptr<OneShotOnMap> MakeOnMap(const Map& map, const CostModelOptions& cost,
                                                 const PipelineOptions& pipeline) {
    return std::make_unique<internal::StagedOneShot<Map>>(map, cost, pipeline);
  }
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& o) {
    using Map = std::remove_cvref_t<decltype(graph.map())>;
    return std::make_unique<StagedReplanner<Map>>(graph.map(), graph.cost(), q,
                                                  o.AnytimeWithStop());
  }
};

}  // namespace riskplan
