// 3-D navigation in unknown terrain: in a world of maps/worlds
// (the built-in `default`), an agent that knows nothing senses with the flights' depth camera, its
// map is a maps::RiskOcTree updated by its frames (Finalize() gives the exact changed cells), and
// after every map update every chosen planner
// replans on the pose-lifted graph with the full cost model of the thesis's `smooth` strategy
// (sim/strategy.h: c_h 1, c_u 5, c_d 1, quadratic turn costs, lambda 500, p_n 0.1, ceiling 0.2,
// the reference height prior for unknown cells); the agent moves one cell, until it reaches the
// goal or its map shows no path.
//
// Shared belief ("shadow replay"). The first planner of the list drives the agent; every other
// planner sees exactly the same sequence of map updates and start moves and replans after each of
// them on the same map (MoveStart + NotifyCellsChanged + Solve, or from scratch). So the planners
// are compared replan for replan on identical problems -- the latency ratios are paired, and
// exact planners must return the driver's cost at every step -- and the (expensive) sensing and
// map update is done once per step. The cost is that only the driver's route is flown: distance
// and cost travelled are the driver's for every planner. `own_agents` instead gives every planner
// its own agent and map (then the routes can differ where optimal paths tie).
//
// Sensor. The flights' depth camera (sim/sensors.h: a pinhole camera of W x H pixels, the
// structured-light depth noise and the dropouts; a ray with no return clears nothing), mounted
// level on an agent at the cell centre that looks along its heading (the yaw of its last
// horizontal move; initially towards the goal), ray cast into the world's collision scene (the
// same Bullet mesh and ground plane the vehicle flies in). The camera's generator is seeded from
// the run's seed, so a seed fixes every frame.
//
// Time per replan: thread CPU time of MoveStart + NotifyCellsChanged + Solve (robust to other
// processes on a shared machine), and the search's own wall timer (SearchSummary).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "riskplan/maps/risk_octree.h"
#include "riskplan/maps/world.h"
#include "riskplan/navigation/navigation_2d.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/sim/collision_scene.h"
#include "riskplan/sim/sensors.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::experiments {

// The planners of the 3-D benchmark: those the registry offers for PlannerUse::kReplan (the
// replanning searches plus the thesis's staged pipeline run from scratch on every replan, the
// Anytime D* baseline).

struct Navigation3DOptions {
  // The first one drives the agent (file comment); baselines: astar for dstar-lite and the warm
  // starts, staged for anytime-dstar and ara.
  std::vector<PlannerKind> planners{PlannerKind::kAStar, PlannerKind::kDStarLite,
                                    PlannerKind::kStaged, PlannerKind::kAnytimeDStar};
  bool own_agents = false;
  double octomap_resolution_in_meters = 1.0;  // the agent's map (the mission's default)
  // The voxelised ground truth of the start and goal checks (NavigationWorld::true_risk).
  double truth_resolution_in_meters = 0.25;
  // The agent's map's sensor model: the mission's (sim/mission.h).
  maps::SensorModelOptions map_sensor = maps::SensorModelOptions::Reference();
  // The flights' camera, with their defaults; its seed is replaced by the run's.
  sim::DepthCameraOptions camera;
  // The `smooth` strategy's parameters (cell size, layers, costs, prior).
  sim::StrategyParameters strategy;
  // The schedule of ara, anytime-dstar and the staged pipeline (every stage on the pose graph).
  AnytimeOptions anytime;
  // D* Lite and Anytime D*: ReplannerOptions::defer_distant_changes.
  bool defer_distant_changes = true;
  // Check every replan against a fresh A* on the current map (exact planners: equal cost to 1e-9
  // relative; bounded ones: within their bound) and count mismatches.
  bool verify = false;
  std::int64_t max_moves = 1000;

  bool IsValid(std::string* error) const;
};

struct Problem3D {
  Cell start;
  Cell goal;
};

// The ground truth of a world and what is derived from it once: the collision scene the camera's
// rays hit, the planning grid, and the true risk of every planning cell (endpoint checks).
class NavigationWorld {
 public:
  static std::unique_ptr<NavigationWorld> Create(const maps::World& world,
                                                 const Navigation3DOptions& options,
                                                 std::string* error);
  const maps::World& world() const { return world_; }
  const sim::CollisionScene& scene() const { return *scene_; }
  const GridGeometry& grid() const { return grid_; }
  const sim::StrategyConfig& strategy() const { return strategy_; }
  const DenseRiskMap& true_risk() const { return *true_risk_; }

  // False with a message naming `what` ("start", "goal") when c is outside the planning grid,
  // unknown in the truth, inside an obstacle or above the risk ceiling in the true map.
  bool CheckEndpoint(const Cell& c, const std::string& what, std::string* error) const;
  // False with a message when the goal cannot be reached from the start in the true map.
  bool CheckReachable(const Problem3D& p, std::string* error) const;
  // `count` seeded random problems: start and goal at layer `layer`, at least
  // `min_distance_in_meters` apart horizontally, both valid and connected in the true map.
  std::vector<Problem3D> RandomProblems(int count, int layer, double min_distance_in_meters,
                                        std::uint64_t seed) const;

 private:
  maps::World world_;
  std::unique_ptr<sim::CollisionScene> scene_;
  GridGeometry grid_;
  sim::StrategyConfig strategy_;
  std::unique_ptr<DenseRiskMap> true_risk_;
};

// One replan of one planner.
struct ReplanSample {
  SearchStatus status = SearchStatus::kNoPath;
  double cpu_seconds = 0.0;   // thread CPU: MoveStart + NotifyCellsChanged + Solve
  double wall_seconds = 0.0;  // the search's own timer
  std::int64_t expansions = 0;
  std::int64_t heap_operations = 0;
  std::int64_t key_updates = 0;
  std::int64_t rhs_updates = 0;     // one-step lookaheads (incremental searches)
  std::int64_t changed_cells = 0;   // of the map update before this replan
  std::int64_t weight_changes = 0;  // anytime searches: iterations that changed the weight
  std::int64_t rekeyed = 0;         // anytime searches: OPEN entries re-keyed at those changes
  double cost = 0.0;
  bool mismatch = false;
};

struct PlannerTrack {
  PlannerKind planner = PlannerKind::kAStar;
  std::vector<ReplanSample> replans;
  std::int64_t mismatches = 0;
  // Own-agent runs: this planner's outcome (in shared runs, the driver's).
  NavigationOutcome outcome = NavigationOutcome::kFailed;
  std::string message;
  std::int64_t moves = 0;
  double distance_in_meters = 0.0;
  double cost_travelled = 0.0;
};

struct Navigation3DResult {
  std::vector<PlannerTrack> planners;  // in the options' order
  // The driver's (shared belief) trajectory: cells and headings, start first.
  std::vector<std::pair<Cell, int>> trajectory;
  double sensing_cpu_seconds = 0.0;  // ray casting + InsertScan + Finalize, all frames
  std::int64_t frames = 0;
};

// Runs one problem. `seed` drives the camera's noise and dropouts. The endpoints must have passed
// CheckEndpoint (else the planners report invalid-start / invalid-goal).
Navigation3DResult RunNavigation3D(const NavigationWorld& world, const Problem3D& problem,
                                   const Navigation3DOptions& options, std::uint64_t seed);

// Median / p95 / max / total of a track's per-replan CPU (or wall) times, seconds.
struct TimeStats {
  double total = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};
TimeStats CpuTimes(const PlannerTrack& track);
TimeStats WallTimes(const PlannerTrack& track);
double NearestRankPercentile(std::vector<double> v, double p);  // p in [0, 1]; 0 when empty

// The baseline a planner is compared with: staged for the anytime ones, else astar.
PlannerKind BaselineOf(PlannerKind p);

}  // namespace riskplan::experiments
