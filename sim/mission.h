// Missions (thesis ch. 6.1): the vehicle starts hovering, is given N goals one after another, and
// on reaching one (within goal_tolerance) is sent to the next; a crash ends the mission, as in the
// thesis ("the mission aborted"). One process, one thread, fixed steps: deterministic for a seed.
//
// The loop, per physics step (dt = 1 / physics_rate, default 240 Hz):
//   every depth frame (camera rate, 10 Hz): world -> Bullet scene -> depth rays (sim/sensors.h)
//       -> OctoMap update (maps::RiskOcTree::InsertScan + Finalize) -> changed cells
//       -> replanning policy (sim/replanning.h) -> maybe a new path for the follower;
//   path follower -> cascaded controller -> rotor commands -> Bullet step (sim/quadrotor.h);
//   distance sensor + contacts -> crash rule; goal check; log records (flightlog/flight_log.h).
// Planning takes no simulated time (the path is used at the frame it was planned at); its wall
// time is measured (replanning latency) but never influences the flight, so runs repeat exactly.
//
// Goals. Random goals lie on the goal layer (the planning layer containing goal_altitude, flown
// at its centre, default 2.5 m: the 2d strategy's layer, so every strategy can fly every mission),
// at least goal_clearance from any solid (exact distance, sim/obstacles.h), at least
// min_goal_separation from the previous goal, and reachable from the start in the ground truth:
// connected to it through cells of that layer whose centres are traverse_clearance from every
// solid, by 8-connected moves that cut no corner. Drawn from `seed` (goal stream).
// Explicit goals (MissionOptions::goals) are checked the same way except for reachability.
//
// Metrics (MissionSummary): per goal the traversal time, electrical energy (momentum theory,
// sim/quadrotor.h), distance flown, plans, expansions and the first plan's cost; per mission the
// totals, crashes, replanning latency (median / p95 / max, wall clock), the real-time factor and
// the wall time split between physics, ray casting, map update, planning, control and logging.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "riskplan/flightlog/flight_log.h"
#include "riskplan/maps/risk_octree.h"
#include "riskplan/maps/sensor_model.h"
#include "riskplan/maps/world.h"
#include "riskplan/sim/collision_scene.h"
#include "riskplan/sim/controller.h"
#include "riskplan/sim/crash_attribution.h"
#include "riskplan/sim/quadrotor.h"
#include "riskplan/sim/replanning.h"
#include "riskplan/sim/sensors.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::sim {

struct MissionOptions {
  Strategy strategy = Strategy::kSmooth;
  StrategyParameters strategy_parameters;
  PlannerChoice planner;

  QuadrotorOptions vehicle = QuadrotorOptions::Iris();
  ControllerOptions controller;
  PathFollowerOptions follower;
  DepthCameraOptions camera;
  DistanceSensorOptions distance_sensor;
  WindOptions wind;
  CollisionSceneOptions scene;

  // The live map: OctoMap voxel edge (the planning cell must be a multiple) and sensor model,
  // by default the reference preset's (MapSensorForPreset: hit 0.9, miss 0.45, clamping
  // 0.01-0.99).
  double map_resolution_in_meters = 1.0;
  maps::SensorModelOptions map_sensor = maps::SensorModelOptions::Reference();
  // Crash attribution (sim/crash_attribution.h): farther than this from the planned path is a
  // follower failure; < 0: half a planning cell minus the vehicle's body radius.
  double corridor_tolerance_in_meters = -1.0;
  // When a plan for a new goal or a blocked path fails, hover and turn at this rate to look
  // around until a plan succeeds (rad/s; 0: just hover).
  double scan_yaw_rate_in_radians_per_second = 0.5;

  int num_goals = 25;
  // Explicit goals (world frame); when non-empty they replace the random ones.
  std::vector<Eigen::Vector3d> goals;
  // Start position; empty: the goal-layer cell centre nearest the world's centre that has
  // goal_clearance. Yaw 0 (facing +x).
  std::optional<Eigen::Vector3d> start;
  double goal_altitude_in_meters = 2.0;
  double goal_clearance_in_meters = 1.5;
  double traverse_clearance_in_meters = 1.0;
  double min_goal_separation_in_meters = 10.0;
  double goal_tolerance_in_meters = 0.5;
  double goal_timeout_in_seconds = 180.0;

  double physics_rate_in_hertz = 240.0;
  // State records per second of simulated time; 0: every physics step.
  double log_rate_in_hertz = 20.0;
  // Every random stream (camera noise, gusts, goals) is derived from this seed; the seeds inside
  // camera and wind are ignored.
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
  double CorridorTolerance() const;
};

// The sensor model each risk preset flies with: reference -> SensorModelOptions::Reference(),
// thesis -> OctoMap's defaults.
maps::SensorModelOptions MapSensorForPreset(RiskPreset preset);

enum class MissionStatus {
  kCompleted,  // every goal reached or timed out, no crash
  kCrashed,
  kInvalid,    // bad input (Create failed)
  kLeftWorld,  // the vehicle went more than kLeftWorldMarginInMeters beyond the world's bounds
};
enum class GoalOutcome { kReached, kTimedOut, kCrashed, kNotAttempted, kLeftWorld };

// How far beyond the world's bounds (any axis, m) the vehicle may go before the flight ends as
// left-world: nothing is modelled out there (no obstacles, no planning grid), so flying on would
// only run to the goal time-out.
inline constexpr double kLeftWorldMarginInMeters = 5.0;

}  // namespace riskplan::sim

namespace riskplan {
template <>
struct EnumNames<sim::MissionStatus> {
  static constexpr std::array<std::pair<sim::MissionStatus, std::string_view>, 4> kNames{
      {{sim::MissionStatus::kCompleted, "completed"},
       {sim::MissionStatus::kCrashed, "crashed"},
       {sim::MissionStatus::kInvalid, "invalid"},
       {sim::MissionStatus::kLeftWorld, "left-world"}}};
};
template <>
struct EnumNames<sim::GoalOutcome> {
  static constexpr std::array<std::pair<sim::GoalOutcome, std::string_view>, 5> kNames{
      {{sim::GoalOutcome::kReached, "reached"},
       {sim::GoalOutcome::kTimedOut, "timed-out"},
       {sim::GoalOutcome::kCrashed, "crashed"},
       {sim::GoalOutcome::kNotAttempted, "not-attempted"},
       {sim::GoalOutcome::kLeftWorld, "left-world"}}};
};
}  // namespace riskplan

namespace riskplan::sim {

struct GoalSummary {
  int index = 0;
  Eigen::Vector3d position_in_meters = Eigen::Vector3d::Zero();
  GoalOutcome outcome = GoalOutcome::kNotAttempted;
  double traversal_time_in_seconds = 0.0;
  double energy_in_joules = 0.0;
  double distance_flown_in_meters = 0.0;
  double straight_distance_in_meters = 0.0;  // from where the leg started
  int plans = 0;
  std::int64_t expansions = 0;
  double first_plan_cost = 0.0;  // 0 when no plan succeeded
};

// Seconds spent per part of the loop: CPU time of the mission's thread (so other processes on a
// shared machine do not distort it). Each depth frame's CPU time is shared out among the parts
// in proportion to their wall time within the frame (sim/internal/phase_clock.h says why); the
// loop's untimed bookkeeping belongs to no part, so Total() is a little below the mission's CPU.
struct TimeSplit {
  double physics = 0.0;      // motors, forces, Bullet step, contacts
  double ray_casting = 0.0;  // depth frames
  double map_update = 0.0;   // OctoMap insertion + Finalize (risk layer, changed cells)
  double planning = 0.0;     // replanning policy
  double control = 0.0;      // follower + controller
  double logging = 0.0;      // map beliefs + flight-log records
  double Total() const { return physics + ray_casting + map_update + planning + control + logging; }
};

struct MissionSummary {
  MissionStatus status = MissionStatus::kCompleted;
  std::string message;
  std::vector<GoalSummary> goals;
  int goals_reached = 0;
  int goals_timed_out = 0;
  int crashes = 0;
  std::string crash_cause;
  // The crash's class (sim/crash_attribution.h); "none" without a crash.
  std::string crash_attribution = "none";
  bool crash_is_defect = false;
  // The largest distance from the planned path while following one, and the tolerance.
  double max_cross_track_in_meters = 0.0;
  double corridor_tolerance_in_meters = 0.0;
  // Plans the expansion budget stopped before a path was found.
  int budget_stopped_plans = 0;
  double simulated_time_in_seconds = 0.0;
  double energy_in_joules = 0.0;
  double distance_flown_in_meters = 0.0;
  int plans = 0;
  int failed_plans = 0;
  std::int64_t expansions = 0;
  double path_cost = 0.0;  // sum of the goals' first plan costs
  // Planning latency, wall clock.
  double latency_median_in_seconds = 0.0;
  double latency_p95_in_seconds = 0.0;
  double latency_max_in_seconds = 0.0;
  double wall_time_in_seconds = 0.0;
  double cpu_time_in_seconds = 0.0;   // of the mission's thread and its ray-cast helpers
  double real_time_factor = 0.0;      // simulated / wall time
  double cpu_real_time_factor = 0.0;  // simulated / CPU time: the speed on one dedicated core
  TimeSplit time_split;
  std::int64_t depth_frames = 0;
  std::int64_t rays_cast = 0;
  std::int64_t changed_cells = 0;
  // Scan rays inserted into the map, and those of them whose free voxels were all clamped free
  // already, so that only their endpoint was updated (maps::RiskOcTree::InsertStatistics).
  std::int64_t scan_rays = 0;
  std::int64_t scan_rays_through_clamped_free = 0;

  std::string BriefReport() const;
  std::string FullReport() const;
};

struct MissionProgress {
  double simulated_time_in_seconds = 0.0;
  double wall_time_in_seconds = 0.0;
  int goal = 0;  // index of the current goal
  int num_goals = 0;
  int goals_reached = 0;
};

class Mission {
 public:
  // Builds everything and checks the input: options, the start (inside the bounds, not within
  // the crash distance of a solid), explicit goals (inside the planning grid, goal_clearance from
  // every solid), and that enough random goals exist. nullptr and a message naming the cause.
  static std::unique_ptr<Mission> Create(const maps::World& world, const MissionOptions& options,
                                         std::string* error);
  ~Mission();

  // Writes the log's header (git revision, world, every option, seed) and the world and goal
  // records. `extra` header entries (e.g. the command line) come first.
  void WriteLogHeader(FlightLogWriter* log,
                      const std::vector<std::pair<std::string, std::string>>& extra) const;
  // Flies the mission to its end, once (a second call returns kInvalid). `log` may be null;
  // `progress` (may be empty) is called every `progress_interval` simulated seconds.
  MissionSummary Run(FlightLogWriter* log,
                     const std::function<void(const MissionProgress&)>& progress,
                     double progress_interval_in_seconds = 5.0);

  // Called after every plan (before the follower takes it) with the policy's input and result,
  // while map() holds the map the plan was made on: per-replan tables, checks in tests. Must not
  // change the flight (it sees const state only).
  using PlanObserver = std::function<void(int goal, const ReplanInput&, const PlanResult&)>;
  void SetPlanObserver(PlanObserver observer) { plan_observer_ = std::move(observer); }

  const maps::RiskOcTree& map() const { return *map_; }
  const std::vector<Eigen::Vector3d>& goals() const { return goals_; }
  const Eigen::Vector3d& start() const { return start_; }
  const StrategyConfig& strategy() const { return strategy_; }
  const MissionOptions& options() const { return options_; }
  const Obstacles& obstacles() const { return obstacles_; }

 private:
  Mission() = default;

  MissionOptions options_;
  maps::World world_;
  Obstacles obstacles_;
  StrategyConfig strategy_;
  std::unique_ptr<CollisionScene> scene_;
  std::unique_ptr<maps::RiskOcTree> map_;
  std::unique_ptr<ReplanningPolicy> policy_;
  std::vector<Eigen::Vector3d> goals_;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero();
  PlanObserver plan_observer_;
  bool ran_ = false;
};

// Every option of a mission as (key, value) pairs, "option.<component>.<field>", for log headers.
std::vector<std::pair<std::string, std::string>> DescribeOptions(const MissionOptions& options);

// The git revision the library was built from ("unknown" outside a git checkout).
std::string BuildRevision();

}  // namespace riskplan::sim
