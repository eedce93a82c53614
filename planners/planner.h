// One entry point for every one-shot planner (planner_registry.h) on every graph: the CLI, the
// experiments and the simulator choose a planner by name and get a SearchSummary.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>

#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/grid_graph_2d.h"
#include "riskplan/planners/planner_factory.h"
#include "riskplan/planners/planner_hooks.h"
#include "riskplan/planners/planner_registry.h"
#include "riskplan/planners/pose_graph.h"
#include "riskplan/planners/staged_pipeline.h"

namespace riskplan {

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
  // Whether the graphs these options build on a map of geometry g can index their vertices
  // (32-bit ids: the pose graph, also built by the planners with their own graphs such as the
  // staged pipeline, has ten per cell).
  bool FitsMap(const GridGeometry& g, std::string* error) const {
    if (graph == GraphKind::kPose || TraitsOf(planner).own_graphs) {
      return PoseGraph<PlanningMapArchetype>::Fits(g, error);
    }
    return graph == GraphKind::kCell ? CellGraph3D<PlanningMapArchetype>::Fits(g, error)
                                     : GridGraph2D<PlanningMapArchetype>::Fits(g, error);
  }
};

template <PlanningMap Map>
class Planner {
 public:
  // `options` must be valid; check IsValid first (Solve reports kInvalidOptions otherwise).
  Planner(const Map& map, const PlannerOptions& options) : map_(&map), options_(options) {
    std::string error;
    valid_ = options_.IsValid(&error) && options_.FitsMap(map.geometry(), &error);
    const PlannerTraits& traits = TraitsOf(options_.planner);
    if (valid_ && options_.graph == GraphKind::k2D && !traits.own_graphs &&
        options_.layer >= map.geometry().nz()) {
      valid_ = false;
      error = "layer = " + std::to_string(options_.layer) + " is above the map's top layer " +
              std::to_string(map.geometry().nz() - 1);
    }
    error_ = error;
    if (!valid_) return;
    CostModelOptions cost = options_.cost;
    if (traits.safest_objective) cost.objective = Objective::kSafest;
    if (traits.own_graphs) {
      own_ = VisitPlanner(options_.planner, [&]<class P>() -> std::unique_ptr<OneShotOnMap> {
        if constexpr (P::kTraits.one_shot && P::kTraits.own_graphs) {
          return P::MakeOnMap(map, cost, options_.pipeline);
        } else {
          return nullptr;  // not one-shot: IsValid refused it
        }
      });
      return;
    }
    switch (options_.graph) {
      case GraphKind::k2D:
        g2_ = std::make_unique<GridGraph2D<Map>>(map, cost, options_.layer);
        g2s_ = std::make_unique<OneShotSearches<GridGraph2D<Map>>>(*g2_);
        break;
      case GraphKind::kCell:
        g3_ = std::make_unique<CellGraph3D<Map>>(map, cost, options_.connectivity);
        g3s_ = std::make_unique<OneShotSearches<CellGraph3D<Map>>>(*g3_);
        break;
      case GraphKind::kPose:
        gp_ = std::make_unique<PoseGraph<Map>>(map, cost);
        gps_ = std::make_unique<OneShotSearches<PoseGraph<Map>>>(*gp_);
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
    if (own_) return own_->Solve(q);
    if (g2s_) return g2s_->Solve(options_.planner, q, options_.search);
    if (g3s_) return g3s_->Solve(options_.planner, q, options_.search);
    return gps_->Solve(options_.planner, q, options_.search);
  }

  const PlannerOptions& options() const { return options_; }

 private:
  const Map* map_;
  PlannerOptions options_;
  bool valid_ = false;
  std::string error_;
  std::unique_ptr<GridGraph2D<Map>> g2_;
  std::unique_ptr<CellGraph3D<Map>> g3_;
  std::unique_ptr<PoseGraph<Map>> gp_;
  std::unique_ptr<OneShotSearches<GridGraph2D<Map>>> g2s_;
  std::unique_ptr<OneShotSearches<CellGraph3D<Map>>> g3s_;
  std::unique_ptr<OneShotSearches<PoseGraph<Map>>> gps_;
  std::unique_ptr<OneShotOnMap> own_;  // a planner with its own graphs
};

}  // namespace riskplan
