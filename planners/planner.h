// One entry point for every static planner on every graph: the CLI, the experiments and the
// simulator choose a planner by name and get a SearchSummary.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>

#include "planners/best_first_search.h"
#include "planners/bidirectional_search.h"
#include "planners/cell_graph_3d.h"
#include "planners/grid_graph_2d.h"
#include "planners/pose_graph.h"
#include "planners/staged_pipeline.h"

namespace riskplan {

enum class GraphKind { k2D, kCell, kPose };
template <>
struct EnumNames<GraphKind> {
  static constexpr std::array<std::pair<GraphKind, std::string_view>, 3> kNames{
      {{GraphKind::k2D, "2d"}, {GraphKind::kCell, "cell"}, {GraphKind::kPose, "pose"}}};
};

enum class PlannerKind {
  kDijkstra,
  kAStar,
  kWeightedAStar,
  kGreedy,
  kBidirectional,  // bidirectional A* (Dijkstra with --heuristic off is not offered separately)
  kSafest,         // Dijkstra on -log(1 - r) weights (thesis ch. 3.2)
  kStaged,         // the thesis's pipeline (Algorithm 3); ignores `graph`
};
template <>
struct EnumNames<PlannerKind> {
  static constexpr std::array<std::pair<PlannerKind, std::string_view>, 7> kNames{
      {{PlannerKind::kDijkstra, "dijkstra"},
       {PlannerKind::kAStar, "astar"},
       {PlannerKind::kWeightedAStar, "weighted-astar"},
       {PlannerKind::kGreedy, "greedy"},
       {PlannerKind::kBidirectional, "bidirectional"},
       {PlannerKind::kSafest, "safest"},
       {PlannerKind::kStaged, "staged"}}};
};

struct PlannerOptions {
  PlannerKind planner = PlannerKind::kAStar;
  GraphKind graph = GraphKind::kCell;
  Connectivity connectivity = Connectivity::k26;  // cell graph only
  int layer = 0;                                  // 2-D graph only: the altitude layer
  CostModelOptions cost;
  // Heuristic weight (alpha), risk heuristic and stop conditions; `search.algorithm` is set from
  // `planner`.
  SearchOptions search;
  PipelineOptions pipeline;

  bool IsValid(std::string* error) const;
};

template <PlanningMap Map>
class Planner {
 public:
  // `options` must be valid; check IsValid first (Solve reports kInvalidOptions otherwise).
  Planner(const Map& map, const PlannerOptions& options) : map_(&map), options_(options) {
    std::string error;
    valid_ = options_.IsValid(&error);
    if (valid_ && options_.graph == GraphKind::k2D && options_.planner != PlannerKind::kStaged &&
        options_.layer >= map.geometry().nz()) {
      valid_ = false;
      error = "layer = " + std::to_string(options_.layer) + " is above the map's top layer " +
              std::to_string(map.geometry().nz() - 1);
    }
    error_ = error;
    if (!valid_) return;
    CostModelOptions cost = options_.cost;
    if (options_.planner == PlannerKind::kSafest) cost.objective = Objective::kSafest;
    if (options_.planner == PlannerKind::kStaged) {
      staged_ = std::make_unique<StagedPipeline<Map>>(map, cost);
      return;
    }
    switch (options_.graph) {
      case GraphKind::k2D:
        g2_ = std::make_unique<GridGraph2D<Map>>(map, cost, options_.layer);
        break;
      case GraphKind::kCell:
        g3_ = std::make_unique<CellGraph3D<Map>>(map, cost, options_.connectivity);
        break;
      case GraphKind::kPose:
        gp_ = std::make_unique<PoseGraph<Map>>(map, cost);
        break;
    }
  }

  SearchSummary Solve(const SearchQuery& q) {
    if (!valid_) {
      SearchSummary s;
      s.status = SearchStatus::kInvalidOptions;
      s.message = error_;
      return s;
    }
    if (staged_) return staged_->Solve(q, options_.pipeline);
    if (g2_) return Run(*g2_, g2s_, q);
    if (g3_) return Run(*g3_, g3s_, q);
    return Run(*gp_, gps_, q);
  }

  const PlannerOptions& options() const { return options_; }

 private:
  template <class Graph, class Searches>
  SearchSummary Run(const Graph& graph, Searches& searches, const SearchQuery& q) {
    SearchOptions so = options_.search;
    switch (options_.planner) {
      case PlannerKind::kDijkstra:
      case PlannerKind::kSafest:
        so.algorithm = SearchAlgorithm::kDijkstra;
        break;
      case PlannerKind::kAStar:
        so.algorithm = SearchAlgorithm::kAStar;
        break;
      case PlannerKind::kWeightedAStar:
      case PlannerKind::kBidirectional:
        so.algorithm = so.heuristic_weight == 1.0 ? SearchAlgorithm::kAStar
                                                  : SearchAlgorithm::kWeightedAStar;
        break;
      case PlannerKind::kGreedy:
        so.algorithm = SearchAlgorithm::kGreedy;
        break;
      case PlannerKind::kStaged:
        break;
    }
    if (options_.planner == PlannerKind::kBidirectional) {
      if (!searches.second) searches.second = std::make_unique<BidirectionalSearch<Graph>>(graph);
      return searches.second->Solve(q, so);
    }
    if (!searches.first) searches.first = std::make_unique<BestFirstSearch<Graph>>(graph);
    return searches.first->Solve(q, so);
  }

  template <class Graph>
  using SearchPair =
      std::pair<std::unique_ptr<BestFirstSearch<Graph>>, std::unique_ptr<BidirectionalSearch<Graph>>>;

  const Map* map_;
  PlannerOptions options_;
  bool valid_ = false;
  std::string error_;
  std::unique_ptr<GridGraph2D<Map>> g2_;
  std::unique_ptr<CellGraph3D<Map>> g3_;
  std::unique_ptr<PoseGraph<Map>> gp_;
  SearchPair<GridGraph2D<Map>> g2s_;
  SearchPair<CellGraph3D<Map>> g3s_;
  SearchPair<PoseGraph<Map>> gps_;
  std::unique_ptr<StagedPipeline<Map>> staged_;
};

}  // namespace riskplan
