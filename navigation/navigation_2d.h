// Navigation in unknown terrain: an agent that starts knowing nothing of the map, senses the true
// map within a radius after every move, replans with one of the replanning searches, and moves one
// cell along its path, until it reaches the goal or its (optimistic) map proves the goal
// unreachable.
//
// * The agent's map is a DenseRiskMap whose unknown cells carry the risk model's height prior:
//   with HeightPrior::Zero() that is the free-space assumption. Unknown space is never more
//   expensive than the truth, so "no path in the agent's map" proves there is none.
// * Sensing (SenseBall) copies the true occupancy of every cell within the radius (Euclidean, in
//   cells; a disc in the 2-D graph's layer, a ball otherwise) into the agent's map, and
//   DenseRiskMap::Finalize() gives the cells whose risk changed: the change feed of the
//   incremental searches.
// * Every replanning search has D* Lite's interface; ReplanningPlanner (planner_factory.h) erases
//   the type so a run can compare any subset (MakeReplanningPlanner).
//
// All of it is header-only and on the planners' graph concept: the `riskplan navigate` command,
// the benchmarks and the tests share it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/planner_factory.h"

namespace riskplan {

// Copies the true occupancy of every cell within `radius_in_cells` of `center` into `believed`
// and returns the cells whose risk changed (sorted). `layer_only`: a disc in center's layer.
inline std::vector<CellId> SenseBall(const VoxelGrid& truth, DenseRiskMap& believed,
                                     const Cell& center, int radius_in_cells, bool layer_only) {
  const GridGeometry& g = truth.geometry();
  const int r = radius_in_cells;
  const int zr = layer_only ? 0 : r;
  for (int dz = -zr; dz <= zr; ++dz)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (dx * dx + dy * dy + dz * dz > r * r) continue;
        const Cell c{center.x + dx, center.y + dy, center.z + dz};
        if (!g.Contains(c)) continue;
        const CellId id = g.Id(c);
        const bool known = truth.IsKnown(id);
        if (known == believed.IsKnown(id) &&
            (!known || truth.Occupancy(id) == believed.grid().Occupancy(id))) {
          continue;
        }
        if (known) {
          believed.SetKnown(id, truth.Occupancy(id));
        } else {
          believed.SetUnknown(id);
        }
      }
  return believed.Finalize();
}

struct NavigationOptions {
  int sensor_radius_in_cells = 10;
  // Give up after this many moves (0: 4 x the number of cells of the graph's domain).
  std::int64_t max_moves = 0;
};

// Figures of one replan (one Solve) of a navigation run.
struct ReplanRecord {
  SearchStatus status = SearchStatus::kNoPath;
  double time_in_seconds = 0.0;
  std::int64_t expansions = 0;
  std::int64_t heap_operations = 0;
  std::int64_t key_updates = 0;
  std::int64_t changed_cells = 0;
  double cost = 0.0;
};

enum class NavigationOutcome { kReachedGoal, kUnreachable, kInvalidStart, kMoveLimit, kFailed };
template <>
struct EnumNames<NavigationOutcome> {
  static constexpr std::array<std::pair<NavigationOutcome, std::string_view>, 5> kNames{
      {{NavigationOutcome::kReachedGoal, "reached-goal"},
       {NavigationOutcome::kUnreachable, "unreachable"},
       {NavigationOutcome::kInvalidStart, "invalid-start"},
       {NavigationOutcome::kMoveLimit, "move-limit"},
       {NavigationOutcome::kFailed, "failed"}}};
};

struct NavigationResult {
  NavigationOutcome outcome = NavigationOutcome::kFailed;
  std::string message;
  std::int64_t moves = 0;
  double distance_in_meters = 0.0;  // travelled
  double cost_travelled = 0.0;      // sum of the edge costs of the moves, on the map as sensed
  std::vector<ReplanRecord> replans;
  // The poses visited, start first (heading kAnyHeading on graphs without headings).
  std::vector<std::pair<Cell, int>> trajectory;
  std::int64_t mismatches = 0;  // replans whose cost differed from the verifier's
};

// Called after every Solve with the agent's current query and the planner's answer; returns
// false on a mismatch (--verify: compare with a fresh search).
using ReplanVerifier = std::function<bool(const SearchQuery&, const SearchSummary&)>;

// Runs one navigation. `graph` is built on `believed`; `make_planner()` is called once after the
// first sensing, with the start's query.
template <class Graph>
NavigationResult Navigate(
    const VoxelGrid& truth, DenseRiskMap& believed, const Graph& graph, const SearchQuery& query,
    const std::function<std::unique_ptr<ReplanningPlanner>(const SearchQuery&)>& make_planner,
    const NavigationOptions& options, const ReplanVerifier& verify = nullptr) {
  NavigationResult result;
  // A graph of one altitude layer (GridGraph2D) senses a disc in it, the others a ball.
  constexpr bool layer_only = requires(const Graph& g) { g.layer(); };
  const std::int64_t max_moves = options.max_moves > 0
                                     ? options.max_moves
                                     : 4 * static_cast<std::int64_t>(graph.NumVertices());
  SenseBall(truth, believed, query.start, options.sensor_radius_in_cells, layer_only);
  std::unique_ptr<ReplanningPlanner> planner = make_planner(query);
  result.trajectory.push_back({query.start, query.start_heading});
  const double resolution = truth.geometry().resolution();
  for (;;) {
    const SearchQuery current = planner->query();
    const SearchSummary s = planner->Solve();
    ReplanRecord r;
    r.status = s.status;
    r.time_in_seconds = s.time_in_seconds;
    r.expansions = s.expansions;
    r.heap_operations = s.HeapOperations();
    r.key_updates = s.key_updates;
    r.changed_cells = s.changed_cells;
    r.cost = s.cost;
    result.replans.push_back(r);
    if (verify && !verify(current, s)) ++result.mismatches;
    if (!s.solved()) {
      result.outcome = s.status == SearchStatus::kNoPath         ? NavigationOutcome::kUnreachable
                       : s.status == SearchStatus::kInvalidStart ? NavigationOutcome::kInvalidStart
                                                                 : NavigationOutcome::kFailed;
      result.message = s.message;
      return result;
    }
    if (s.vertices.size() < 2) {
      result.outcome = NavigationOutcome::kReachedGoal;
      return result;
    }
    if (result.moves >= max_moves) {
      result.outcome = NavigationOutcome::kMoveLimit;
      result.message = "gave up after " + std::to_string(max_moves) + " moves";
      return result;
    }
    // One move along the path, priced on the current map.
    const VertexId from = s.vertices[0], to = s.vertices[1];
    double edge = std::numeric_limits<double>::infinity();
    graph.ForEachSuccessor(from, [&](VertexId v, double c) {
      if (v == to) edge = std::min(edge, c);
    });
    result.cost_travelled += edge;
    const Cell a = s.path[0], b = s.path[1];
    result.distance_in_meters +=
        resolution * std::sqrt(double((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                                      (b.z - a.z) * (b.z - a.z)));
    ++result.moves;
    int heading = kAnyHeading;
    if constexpr (Graph::kHasHeadings) heading = Graph::HeadingOf(to);
    result.trajectory.push_back({b, heading});
    planner->MoveStart(b, heading);
    const std::vector<CellId> changed =
        SenseBall(truth, believed, b, options.sensor_radius_in_cells, layer_only);
    planner->NotifyCellsChanged(changed);
  }
}

}  // namespace riskplan
