// The staged pipeline of thesis ch. 5.3 (Algorithm 3): searches with a decreasing overestimation
// factor alpha under one shared expansion budget; the cell graph (distance + risk, "search3D")
// while alpha > pose_graph_max_alpha, the pose-lifted graph (+ smoothness, "search4D") below when
// the cost model prices turns (without turn costs every stage stays on the cell graph); if no
// stage finds a path, a 2-D search at the highest altitude layer ("search2d": climb, cross,
// descend). The result is the path of the last stage that found one. Every stage restarts from
// scratch, as in the thesis and the reference implementation (incremental reuse between stages is
// ARA*).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/grid_graph_2d.h"
#include "riskplan/planners/pose_graph.h"

namespace riskplan {

struct PipelineOptions {
  // Decreasing alpha per stage (each >= 1).
  std::vector<double> alpha_schedule{8.0, 4.0, 2.0, 1.0};
  // Stages with alpha <= this use the pose-lifted graph (the thesis switches below 2), when the
  // cost model prices turns. Without turn costs the pose graph prices exactly what the cell graph
  // does, with ten times the vertices, so the pipeline stays on the cell graph -- the thesis's own
  // reason for search3D at large alpha ("no point in doing the smoothness transformation").
  double pose_graph_max_alpha = 2.0;
  // true: lift below pose_graph_max_alpha even without turn costs (the behaviour before the rule
  // above; only the number of expansions differs).
  bool lift_without_turn_costs = false;
  // Shared by all stages (the reference's max_iterations); 0: no limit.
  std::int64_t max_total_expansions = 0;
  double max_time_in_seconds = 0.0;
  // 2-D fallback at the top layer when no stage found a path; its own budget (0: no limit).
  bool fallback_2d = true;
  std::int64_t fallback_max_expansions = 0;
  bool risk_heuristic = false;

  // Thesis Algorithm 3: alpha 8, 4, 2, 1 (halving), pose graph at alpha <= 2.
  static PipelineOptions Thesis() { return PipelineOptions{}; }
  // PX4-Avoidance global_planner: alpha 2.0, 1.25, 1.0625 (excess over 1 divided by 4), smooth
  // search from alpha <= 1.5, 2000 expansions shared by all stages (design.md section 3).
  static PipelineOptions Reference() {
    PipelineOptions o;
    o.alpha_schedule = {2.0, 1.25, 1.0625};
    o.pose_graph_max_alpha = 1.5;
    o.max_total_expansions = 2000;
    return o;
  }
  bool IsValid(std::string* error) const;
};

template <PlanningMap Map>
class StagedPipeline {
 public:
  StagedPipeline(const Map& map, const CostModelOptions& cost)
      : map_(&map),
        cost_(cost),
        cell_cost_(WithoutTurns(cost)),
        cell_graph_(map, cell_cost_, Connectivity::k10),
        pose_graph_(map, cost),
        top_layer_graph_(map, cell_cost_, map.geometry().nz() - 1),
        cell_search_(cell_graph_),
        pose_search_(pose_graph_),
        layer_search_(top_layer_graph_) {}

  SearchSummary Solve(const SearchQuery& q, const PipelineOptions& o) {
    StopWatch watch;
    SearchSummary result;
    std::string error;
    if (!o.IsValid(&error)) {
      result.status = SearchStatus::kInvalidOptions;
      result.message = error;
      return result;
    }
    if (!internal::ValidateQuery(pose_graph_, q, &result)) return result;
    bool found = false;
    SearchStatus last_failure = SearchStatus::kNoPath;
    std::string last_message;
    for (double alpha : o.alpha_schedule) {
      std::int64_t remaining = 0;
      if (o.max_total_expansions > 0) {
        remaining = o.max_total_expansions - result.expansions;
        if (remaining <= 0) break;
      }
      SearchOptions so;
      so.algorithm = alpha == 1.0 ? SearchAlgorithm::kAStar : SearchAlgorithm::kWeightedAStar;
      so.heuristic_weight = alpha;
      so.risk_heuristic = o.risk_heuristic;
      so.stop.max_expansions = remaining;
      if (o.max_time_in_seconds > 0.0) {
        so.stop.max_time_in_seconds = o.max_time_in_seconds - watch.Seconds();
        if (so.stop.max_time_in_seconds <= 0.0) break;
      }
      const bool pose =
          alpha <= o.pose_graph_max_alpha && (o.lift_without_turn_costs || HasTurnCosts(cost_));
      SearchSummary stage = pose ? pose_search_.Solve(q, so) : cell_search_.Solve(q, so);
      Record(pose ? "pose" : "cell", alpha, stage, &result);
      if (stage.solved()) {
        found = true;
        TakePath(stage, pose, alpha, o, &result);
      } else {
        last_failure = stage.status;
        last_message = stage.message;
        if (stage.status == SearchStatus::kNoPath) break;  // lower alpha cannot help
      }
      if (stage.status != SearchStatus::kSolved && stage.status != SearchStatus::kNoPath) break;
    }
    if (!found && o.fallback_2d) found = Fallback(q, o, &result);
    if (!found) {
      result.status = last_failure;
      result.message = last_message.empty() ? "no stage found a path" : last_message;
    }
    result.time_in_seconds = watch.Seconds();
    return result;
  }

 private:
  static CostModelOptions WithoutTurns(CostModelOptions c) {
    c.turn = TurnCosts{};
    return c;
  }
  static bool HasTurnCosts(const CostModelOptions& c) {
    const TurnCosts& t = c.turn;
    return c.UsesTurns() &&
           (t.deg45 > 0 || t.deg90 > 0 || t.deg135 > 0 || t.deg180 > 0 || t.vertical_switch > 0);
  }

  static void Record(const char* graph, double alpha, const SearchSummary& stage,
                     SearchSummary* result) {
    StageSummary st;
    st.graph = graph;
    st.heuristic_weight = alpha;
    st.status = stage.status;
    st.cost = stage.cost;
    st.expansions = stage.expansions;
    st.time_in_seconds = stage.time_in_seconds;
    result->stages.push_back(st);
    result->expansions += stage.expansions;
    result->generated += stage.generated;
    result->heap_pushes += stage.heap_pushes;
    result->heap_pops += stage.heap_pops;
    result->reopened += stage.reopened;
  }

  void TakePath(const SearchSummary& stage, bool pose, double alpha, const PipelineOptions& o,
                SearchSummary* result) const {
    result->status = SearchStatus::kSolved;
    result->message.clear();
    result->path = stage.path;
    result->vertices = stage.vertices;
    result->cost = stage.cost;
    result->breakdown = stage.breakdown;
    // A cell-graph path ignores turn costs, so it is only bounded when there are none.
    const bool bounded = (pose || !HasTurnCosts(cost_)) && !o.risk_heuristic;
    result->quality = !bounded       ? ResultQuality::kHeuristic
                      : alpha == 1.0 ? ResultQuality::kExact
                                     : ResultQuality::kBoundedSuboptimal;
    result->suboptimality_bound = alpha;
  }

  // Climb from the start to the top layer, cross it in 2-D, descend to the goal.
  bool Fallback(const SearchQuery& q, const PipelineOptions& o, SearchSummary* result) {
    const GridGeometry& g = map_->geometry();
    const int top = g.nz() - 1;
    std::vector<Cell> path;
    for (int z = q.start.z; z <= top; ++z) path.push_back({q.start.x, q.start.y, z});
    for (const Cell& c : path) {
      if (!cell_graph_.IsEnterable(g.Id(c))) return false;
    }
    SearchOptions so;
    so.stop.max_expansions = o.fallback_max_expansions;
    const SearchSummary cross = layer_search_.Solve(
        SearchQuery{Cell{q.start.x, q.start.y, top}, kAnyHeading, Cell{q.goal.x, q.goal.y, top}},
        so);
    Record("2d", 1.0, cross, result);
    if (!cross.solved()) return false;
    path.insert(path.end(), cross.path.begin() + 1, cross.path.end());
    for (int z = top - 1; z >= q.goal.z; --z) {
      const Cell c{q.goal.x, q.goal.y, z};
      if (!cell_graph_.IsEnterable(g.Id(c))) return false;
      path.push_back(c);
    }
    // Price the assembled path on the pose graph (heading = direction of each move).
    std::vector<VertexId> vertices;
    for (std::size_t i = 0; i < path.size(); ++i) {
      int heading = 0;
      if (i > 0) {
        const Move m{path[i].x - path[i - 1].x, path[i].y - path[i - 1].y,
                     path[i].z - path[i - 1].z};
        for (int h = 0; h < kNumHeadings; ++h) {
          const Move& k = kHeadingMoves[static_cast<std::size_t>(h)];
          if (k.dx == m.dx && k.dy == m.dy && k.dz == m.dz) heading = h;
        }
      }
      vertices.push_back(PoseGraph<Map>::VertexOf(g.Id(path[i]), heading));
    }
    if (vertices.size() > 1) {
      vertices[0] = PoseGraph<Map>::VertexOf(g.Id(path[0]), PoseGraph<Map>::HeadingOf(vertices[1]));
    }
    internal::FillPath(pose_graph_, std::move(vertices), result);
    result->cost = result->breakdown.total;
    result->status = SearchStatus::kSolved;
    result->message = "found by the 2-D fallback at the top layer";
    result->quality = ResultQuality::kHeuristic;
    return true;
  }

  const Map* map_;
  CostModelOptions cost_;
  CostModelOptions cell_cost_;
  CellGraph3D<Map> cell_graph_;
  PoseGraph<Map> pose_graph_;
  GridGraph2D<Map> top_layer_graph_;
  BestFirstSearch<CellGraph3D<Map>> cell_search_;
  BestFirstSearch<PoseGraph<Map>> pose_search_;
  BestFirstSearch<GridGraph2D<Map>> layer_search_;
};

}  // namespace riskplan
