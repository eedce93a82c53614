// The seam between a mission and its planner: a replanning policy, called on every map update
// (each depth frame, after the OctoMap's Finalize) with the cells whose risk changed. It decides
// whether to plan, plans, and returns the path to fly.
//
// Two policies, chosen by the planner's traits (planners/planner_registry.h, PlannerUse::kMission):
// * a one-shot planner (planners/planner.h: the staged pipeline or any single search) run from
//   scratch at a fixed rate (1 Hz) -- the thesis's and the reference
//   implementation's policy --, immediately for a new goal, and, optionally, as soon as a changed
//   cell makes the path ahead illegal;
// * a replanning planner without a one-shot form (incremental, warm-started or anytime:
//   dstar-lite, anytime-dstar, adaptive-astar, mpgaa, ara, backward-astar) repaired on every map
//   update: a new goal starts a search; then MoveStart + NotifyCellsChanged + Solve.
// Another policy implements ReplanningPolicy and adds its name to MakeReplanningPolicy.
//
// A search that the expansion budget stops finds no path to the goal. What the vehicle then flies:
// * adaptive-astar and mpgaa learn from the stopped search (RTAA*'s update,
//   planners/warm_start_astar.h) and return the partial path along their search tree to the open
//   vertex of smallest f; the vehicle flies it, as a real-time search moves its agent, and the
//   next repair starts there with what the stopped one learned;
// * astar keeps the path it is flying while that is a complete path to the goal and still legal
//   ahead (a plan at the rate); otherwise (a new goal, a blocked path, or a partial path flown)
//   it runs a memoryless A* of the same heuristic and budget and flies the partial path to that
//   search's best open vertex. Both searches' expansions count in the plan's.
// * every other planner returns no path: the mission holds and scans (sim/mission_run.cc).
//
// Endpoint repair (both directions): when the vehicle's own cell is illegal (its believed risk is
// above the ceiling -- it flew close to a newly seen wall) the plan starts from the nearest legal
// cell within `repair_radius_in_cells` (the path then begins with the vehicle's position); an
// illegal goal cell is replaced the same way by the nearest legal cell to it, and the plan says so.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "riskplan/maps/risk_octree.h"
#include "riskplan/planners/planner.h"
#include "riskplan/planners/search_summary.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::sim {

enum class PlanTrigger {
  kNewGoal,      // the first plan for a goal
  kRate,         // the fixed rate came round
  kPathBlocked,  // a changed cell made the path ahead illegal
  kMapUpdate,    // an incremental policy repairs on every map update
};

}  // namespace riskplan::sim

namespace riskplan {
template <>
struct EnumNames<sim::PlanTrigger> {
  static constexpr std::array<std::pair<sim::PlanTrigger, std::string_view>, 4> kNames{
      {{sim::PlanTrigger::kNewGoal, "new-goal"},
       {sim::PlanTrigger::kRate, "rate"},
       {sim::PlanTrigger::kPathBlocked, "path-blocked"},
       {sim::PlanTrigger::kMapUpdate, "map-update"}}};
};
}  // namespace riskplan

namespace riskplan::sim {

// What the policy sees at a map update. Positions in the world frame (ENU), metres.
struct ReplanInput {
  double time_in_seconds = 0.0;
  Eigen::Vector3d position_in_meters = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_in_meters_per_second = Eigen::Vector3d::Zero();
  // Cells (ids of the map's planning grid) whose risk changed at this update.
  std::span<const CellId> changed_cells;
};

struct PlanResult {
  PlanTrigger trigger = PlanTrigger::kRate;
  SearchSummary summary;
  // The path to fly: the centres of the path's cells from the start cell on (collinear interior
  // points dropped), preceded by the vehicle's position when the start was repaired or the path
  // is the start cell alone. Empty when the search failed.
  std::vector<Eigen::Vector3d> waypoints;
  // Planning cells of the path in the full map's grid (the summary's are the planner's view).
  std::vector<Cell> cells;
  // A search the expansion budget stopped (summary.status kBudgetExhausted) gave the partial
  // path to its best open vertex, to fly instead of holding (file comment): `waypoints` and
  // `cells` lead there and not to the goal.
  bool partial = false;
  bool start_repaired = false;
  bool goal_repaired = false;
  Cell start_cell;
  Cell goal_cell;
  double wall_time_in_seconds = 0.0;  // wall clock: not deterministic
};

class ReplanningPolicy {
 public:
  virtual ~ReplanningPolicy() = default;
  virtual std::string Name() const = 0;
  // A new goal (world frame); the next OnMapUpdate plans for it.
  virtual void SetGoal(const Eigen::Vector3d& goal_in_meters) = 0;
  // Called after every map update; a PlanResult when it planned.
  virtual std::optional<PlanResult> OnMapUpdate(const ReplanInput& input) = 0;
};

// The planning choices of a mission: the search algorithm and its budget. `planner` names a
// one-shot planner (dijkstra, astar, weighted-astar, greedy, bidirectional, safest, staged; fixed
// rate) or a replanning one (dstar-lite, anytime-dstar, adaptive-astar, mpgaa, ara,
// backward-astar; every map update).
struct PlannerChoice {
  std::string planner = "staged";
  // Expansion budget of one planning call (0: none). Staged: shared by its stages (the reference
  // uses 2000); others: the search's stop condition. Never a time limit, so runs are repeatable.
  std::int64_t max_expansions = 5000;
  double heuristic_weight = 2.0;  // weighted-astar's alpha
  // Add the risk heuristic of eq. 5.8 (p_prior(z) (h_d - 1) + risk(goal)): not admissible, but
  // with lambda 500 the distance heuristic alone is a weak guide through priced unknown space.
  bool risk_heuristic = true;
  // Fixed-rate policies: plans per second of simulated time, and whether a changed cell that
  // makes the remaining path illegal triggers a plan at once. (Incremental policies repair on
  // every map update.)
  double rate_in_hertz = 1.0;
  bool replan_when_path_blocked = true;
  // Incremental policies: repairs per second of simulated time; 0 (the default) repairs on every
  // map update. With a rate, the changed cells are collected between repairs; a new goal, and
  // (with replan_when_path_blocked) a changed cell that makes the path ahead illegal, repair at
  // once, as for the fixed-rate policies.
  double incremental_rate_in_hertz = 0.0;
  // Endpoint repair radius (file comment).
  int repair_radius_in_cells = 3;

  bool IsValid(std::string* error) const;
};
// The names MakeReplanningPolicy accepts, comma-separated (for messages and --help).
std::string ValidPlannerNames();
bool IsPlannerName(const std::string& name);

// The policy for a strategy over `map` (which must outlive it). nullptr and a message naming the
// field on bad input (an unknown planner name lists the valid ones).
std::unique_ptr<ReplanningPolicy> MakeReplanningPolicy(const maps::RiskOcTree& map,
                                                       const StrategyConfig& strategy,
                                                       const PlannerChoice& choice,
                                                       std::string* error);

// The start heading (planners/moves.h) of a search from a vehicle flying at `velocity`: up or down
// when the vertical speed exceeds twice the horizontal, else the nearest of the eight horizontal
// headings; kAnyHeading when both speeds are below 0.5 m/s (hovering).
int HeadingOfVelocity(const Eigen::Vector3d& velocity_in_meters_per_second);

// One layer of a planning map as a one-layer map (the 2d strategy), so every planner, the staged
// pipeline included, searches in 2-D. Risk, knowledge and prior are the full map's.
template <PlanningMap Map>
class LayerSlice {
 public:
  LayerSlice(const Map& map, int layer)
      : map_(&map),
        layer_(layer),
        offset_(static_cast<CellId>(map.geometry().nx()) * map.geometry().ny() * layer) {
    const GridGeometry& g = map.geometry();
    Point3 origin = g.origin();
    origin.z += layer * g.resolution();
    geometry_ = GridGeometry(g.nx(), g.ny(), 1, g.resolution(), origin);
  }
  const GridGeometry& geometry() const { return geometry_; }
  float Risk(CellId c) const { return map_->Risk(c + offset_); }
  bool IsKnown(CellId c) const { return map_->IsKnown(c + offset_); }
  double PriorRisk(int /*z*/) const { return map_->PriorRisk(layer_); }
  int layer() const { return layer_; }

 private:
  const Map* map_;
  int layer_;
  CellId offset_;
  GridGeometry geometry_;
};

}  // namespace riskplan::sim
