// Mission::Run: the closed loop of sim/mission.h's file comment, one physics step at a time, and
// the mission's summary.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "riskplan/core/statistics.h"
#include "riskplan/sim/internal/cell_probe.h"
#include "riskplan/sim/internal/mission_support.h"
#include "riskplan/sim/internal/phase_clock.h"
#include "riskplan/sim/mission.h"
#include "riskplan/sim/random.h"

namespace riskplan::sim {
namespace {

using internal::kCameraStream;
using internal::kWindStream;
using internal::Vec;

using Clock = std::chrono::steady_clock;

// The phases of the loop's CPU time split (TimeSplit), timed by internal::PhaseClock.
enum Phase { kPhysics, kRayCasting, kMapUpdate, kPlanning, kControl, kLogging, kNumPhases };
using LoopClock = internal::PhaseClock<kNumPhases>;
using PhaseScope = LoopClock::Scope;

// core/statistics.h's definitions; 0 for a mission without plans.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  return q == 0.5 ? Median(std::move(v)) : Percentile(std::move(v), q);
}

// The state record of a step: the vehicle, its setpoint, and the map's belief about its cell.
StateRecord MakeStateRecord(const VehicleState& now, const Setpoint& setpoint, int goal,
                            const Cell& c, const internal::CellProbe::Belief& b, double hull,
                            double power, double energy) {
  // Z-Y-X (yaw, pitch, roll) angles of the body -> world rotation.
  const Eigen::Matrix3d r = now.orientation.toRotationMatrix();
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  StateRecord s;
  s.time_s = now.time_in_seconds;
  s.x_m = now.position_in_meters.x();
  s.y_m = now.position_in_meters.y();
  s.z_m = now.position_in_meters.z();
  s.vx_mps = now.velocity_in_meters_per_second.x();
  s.vy_mps = now.velocity_in_meters_per_second.y();
  s.vz_mps = now.velocity_in_meters_per_second.z();
  s.roll_rad = roll;
  s.pitch_rad = pitch;
  s.yaw_rad = yaw;
  s.sp_x_m = setpoint.position_in_meters.x();
  s.sp_y_m = setpoint.position_in_meters.y();
  s.sp_z_m = setpoint.position_in_meters.z();
  s.sp_vx_mps = setpoint.velocity_in_meters_per_second.x();
  s.sp_vy_mps = setpoint.velocity_in_meters_per_second.y();
  s.sp_vz_mps = setpoint.velocity_in_meters_per_second.z();
  s.sp_yaw_rad = setpoint.yaw_in_radians;
  s.goal = goal;
  s.cell_x = c.x;
  s.cell_y = c.y;
  s.cell_z = c.z;
  s.known = b.known;
  s.occupancy = b.occupancy;
  s.neighbourhood = b.neighbourhood;
  s.band = b.band;
  s.risk = b.risk;
  s.hull_distance_m = hull;
  s.power_w = power;
  s.energy_j = energy;
  return s;
}

}  // namespace

MissionSummary Mission::Run(FlightLogWriter* log,
                            const std::function<void(const MissionProgress&)>& progress,
                            double progress_interval) {
  const auto wall_start = Clock::now();
  const double cpu_start = ThreadCpuSeconds();
  const MissionOptions& o = options_;
  MissionSummary summary;
  if (ran_) {
    summary.status = MissionStatus::kInvalid;
    summary.message = "a mission flies once (its map and planner keep the first flight's state)";
    return summary;
  }
  ran_ = true;
  LoopClock phases;
  double helper_ray_casting = 0.0;  // the depth camera's helper threads, CPU seconds
  const double dt = 1.0 / o.physics_rate_in_hertz;
  const GridGeometry& g = map_->geometry();

  WindOptions wind = o.wind;
  wind.seed = Rng::DeriveSeed(o.seed, kWindStream);
  DepthCameraOptions camera_options = o.camera;
  camera_options.seed = Rng::DeriveSeed(o.seed, kCameraStream);
  DepthCamera camera(camera_options);
  Quadrotor quad(scene_.get(), o.vehicle, wind, start_, 0.0);
  CascadedController controller(o.controller, o.vehicle, o.scene.gravity_in_meters_per_second2);
  PathFollowerOptions follower_options = o.follower;
  follower_options.max_up_speed_in_meters_per_second =
      o.controller.max_up_speed_in_meters_per_second;
  follower_options.max_down_speed_in_meters_per_second =
      o.controller.max_down_speed_in_meters_per_second;
  follower_options.view_half_angle_in_radians =
      std::min(std::numbers::pi, 0.5 * o.camera.horizontal_fov_in_radians);
  PathFollower follower(follower_options);
  follower.Hold(start_);

  summary.goals.resize(goals_.size());
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    summary.goals[i].index = static_cast<int>(i);
    summary.goals[i].position_in_meters = goals_[i];
  }

  // Physics steps are counted in integers so event times do not drift with rounding.
  const std::int64_t steps_per_frame =
      std::max<std::int64_t>(1, std::llround(o.physics_rate_in_hertz / o.camera.rate_in_hertz));
  const std::int64_t steps_per_log =
      o.log_rate_in_hertz > 0
          ? std::max<std::int64_t>(1, std::llround(o.physics_rate_in_hertz / o.log_rate_in_hertz))
          : 1;
  const std::int64_t steps_per_progress =
      std::max<std::int64_t>(1, std::llround(progress_interval * o.physics_rate_in_hertz));
  const std::int64_t steps_per_goal =
      std::llround(o.goal_timeout_in_seconds * o.physics_rate_in_hertz);

  std::vector<double> latencies;
  DepthFrame frame;
  int goal = 0;
  std::int64_t goal_start_step = 0;
  double goal_start_energy = 0.0, goal_start_distance = 0.0;
  Eigen::Vector3d leg_start = start_;
  double energy = 0.0, distance = 0.0;
  Setpoint setpoint;
  setpoint.position_in_meters = start_;
  Cell last_cell{-1, -1, -1};
  bool crashed = false;
  bool left_world = false;
  const Eigen::Vector3d world_lo =
      obstacles_.bounds_min_in_meters - Eigen::Vector3d::Constant(kLeftWorldMarginInMeters);
  const Eigen::Vector3d world_hi =
      obstacles_.bounds_max_in_meters + Eigen::Vector3d::Constant(kLeftWorldMarginInMeters);

  const internal::CellProbe probe(*map_, world_, strategy_, o);

  // Crash attribution (sim/crash_attribution.h).
  const double corridor = o.CorridorTolerance();
  summary.corridor_tolerance_in_meters = corridor;
  bool path_legal = true;  // the path being flown, when it was planned
  // The path flown before the current one: until the vehicle is back within the tolerance of the
  // current path, it is still inside cells the previous plan made legal (a new plan seldom starts
  // in the direction the vehicle is moving, and it cannot turn on the spot), and a failed plan
  // stops the vehicle on it.
  std::vector<Eigen::Vector3d> previous_path;

  policy_->SetGoal(goals_[0]);
  std::int64_t step = 0;
  auto end_goal = [&](GoalOutcome outcome) {
    GoalSummary& gs = summary.goals[static_cast<std::size_t>(goal)];
    gs.outcome = outcome;
    gs.traversal_time_in_seconds = static_cast<double>(step - goal_start_step) * dt;
    gs.energy_in_joules = energy - goal_start_energy;
    gs.distance_flown_in_meters = distance - goal_start_distance;
    gs.straight_distance_in_meters = (goals_[static_cast<std::size_t>(goal)] - leg_start).norm();
    if (outcome == GoalOutcome::kReached) ++summary.goals_reached;
    if (outcome == GoalOutcome::kTimedOut) ++summary.goals_timed_out;
    if (log) {
      PhaseScope timer(&phases, kLogging);
      log->Write(GoalEventRecord{static_cast<double>(step) * dt, goal,
                                 std::string(EnumToString(outcome)), gs.traversal_time_in_seconds,
                                 gs.energy_in_joules, gs.distance_flown_in_meters, gs.plans,
                                 gs.expansions, gs.first_plan_cost});
    }
  };

  while (true) {
    const double t = static_cast<double>(step) * dt;
    const VehicleState& state = quad.state();

    // Sensing, mapping and planning at the camera rate.
    if (step % steps_per_frame == 0) {
      phases.Settle();  // one read of the CPU clock per frame
      {
        const double helpers_before = camera.HelperCpuSeconds();
        {
          PhaseScope timer(&phases, kRayCasting);
          camera.Capture(*scene_, state.position_in_meters, state.orientation, t, &frame);
        }
        helper_ray_casting += camera.HelperCpuSeconds() - helpers_before;
      }
      std::vector<CellId> changed;
      {
        PhaseScope timer(&phases, kMapUpdate);
        map_->InsertScan(frame.ToScan());
        changed = map_->Finalize();
      }
      ++summary.depth_frames;
      summary.changed_cells += static_cast<std::int64_t>(changed.size());
      std::optional<PlanResult> plan;
      const ReplanInput input{t, state.position_in_meters, state.velocity_in_meters_per_second,
                              changed};
      {
        PhaseScope timer(&phases, kPlanning);
        plan = policy_->OnMapUpdate(input);
      }
      if (plan && plan_observer_) plan_observer_(goal, input, *plan);
      if (plan) {
        GoalSummary& gs = summary.goals[static_cast<std::size_t>(goal)];
        ++summary.plans;
        ++gs.plans;
        gs.expansions += plan->summary.expansions;
        summary.expansions += plan->summary.expansions;
        latencies.push_back(plan->wall_time_in_seconds);
        if (plan->summary.status == SearchStatus::kBudgetExhausted) ++summary.budget_stopped_plans;
        if (plan->summary.solved() || plan->partial) {
          if (gs.first_plan_cost == 0.0 && plan->summary.solved()) {
            gs.first_plan_cost = plan->summary.cost;
          }
          path_legal = probe.LegalWhenPlanned(plan->cells);
          if (follower.path().size() >= 2) previous_path = follower.path();
          follower.SetPath(plan->waypoints);
        } else {
          ++summary.failed_plans;
          // A blocked path or a new goal without a path: stop, look around, and wait for the
          // next plan (a plan failing at the rate keeps the current path, or the scan).
          if (plan->trigger != PlanTrigger::kRate && !follower.scanning()) {
            if (follower.path().size() >= 2) previous_path = follower.path();
            path_legal = true;  // holding where it is
            follower.HoldAndScan(state.position_in_meters, o.scan_yaw_rate_in_radians_per_second);
          }
        }
        if (log) {
          PhaseScope timer(&phases, kLogging);
          log->Write(PlanRecord{t, goal, std::string(EnumToString(plan->trigger)),
                                std::string(EnumToString(plan->summary.status)), plan->summary.cost,
                                plan->summary.expansions, static_cast<int>(plan->cells.size()),
                                static_cast<int>(plan->waypoints.size()), plan->start_repaired,
                                plan->goal_repaired, plan->wall_time_in_seconds});
        }
      }
    }

    // Control.
    {
      PhaseScope timer(&phases, kControl);
      setpoint = follower.Update(state, dt);
      quad.SetThrustCommands(controller.Update(state, setpoint, dt));
    }
    // Physics.
    const Eigen::Vector3d before = state.position_in_meters;
    double hull = 0.0;
    CrashCause cause = CrashCause::kNone;
    {
      PhaseScope timer(&phases, kPhysics);
      quad.Step(dt);
      hull = HullDistanceInMeters(*scene_, quad.state().position_in_meters,
                                  o.vehicle.body_radius_in_meters);
      cause = CheckCrash(o.distance_sensor, hull, quad.InContact());
    }
    ++step;
    const VehicleState& now = quad.state();
    double cross_track = 0.0;
    {
      PhaseScope timer(&phases, kControl);
      cross_track = follower.CrossTrackDistance(now.position_in_meters);
      if (!previous_path.empty()) {
        if (cross_track <= corridor) {
          previous_path.clear();  // back on the current path
        } else {
          cross_track =
              std::min(cross_track, DistanceToPolyline(previous_path, now.position_in_meters));
        }
      }
      if (follower.path().size() >= 2) {
        summary.max_cross_track_in_meters =
            std::max(summary.max_cross_track_in_meters, cross_track);
      }
    }
    const double power = quad.ElectricalPowerInWatts();
    energy += power * dt;
    distance += (now.position_in_meters - before).norm();

    // Traversals and state records.
    if (log) {
      PhaseScope timer(&phases, kLogging);
      const Cell c = probe.CellOf(now.position_in_meters);
      const bool new_cell = !(c == last_cell);
      const bool log_state = step % steps_per_log == 0 || cause != CrashCause::kNone;
      if (new_cell || log_state) {
        const internal::CellProbe::Belief b = probe.Believed(c);
        if (new_cell && b.inside) {
          log->Write(CellRecord{now.time_in_seconds, goal, c.x, c.y, c.z, b.known, b.occupancy,
                                b.neighbourhood, g.Center(c).z - g.origin().z, b.band, b.risk,
                                probe.TrulyOccupied(c)});
        }
        if (log_state) {
          log->Write(MakeStateRecord(now, setpoint, goal, c, b, hull, power, energy));
        }
      }
      last_cell = c;
    }

    if (cause != CrashCause::kNone) {
      crashed = true;
      ++summary.crashes;
      summary.crash_cause = std::string(EnumToString(cause));
      const NearestObstacle n = Nearest(obstacles_, now.position_in_meters);
      CrashFacts facts;
      facts.path_legal = path_legal;
      facts.cross_track_in_meters = cross_track;
      facts.corridor_tolerance_in_meters = corridor;
      facts.obstacle_observed = probe.ObstacleObserved(now.position_in_meters, n);
      const CrashClass crash_class = AttributeCrash(facts);
      summary.crash_attribution = std::string(EnumToString(crash_class));
      summary.crash_is_defect = IsDefect(crash_class);
      if (log) {
        PhaseScope timer(&phases, kLogging);
        log->Write(CrashRecord{now.time_in_seconds, goal, summary.crash_cause,
                               now.position_in_meters.x(), now.position_in_meters.y(),
                               now.position_in_meters.z(), hull, n.what, summary.crash_attribution,
                               facts.obstacle_observed, path_legal, cross_track});
      }
      summary.message = "crashed (" + summary.crash_cause + ", " + summary.crash_attribution +
                        ") near " + n.what + " at (" + Vec(now.position_in_meters) +
                        ") on the way to goal " + std::to_string(goal);
      end_goal(GoalOutcome::kCrashed);
      break;
    }
    // Out of the world (NaN included): the flight ends here with its own status.
    const Eigen::Vector3d& p = now.position_in_meters;
    if (!((p.array() >= world_lo.array()).all() && (p.array() <= world_hi.array()).all())) {
      left_world = true;
      std::ostringstream m;
      m << "left the world at (" << Vec(p) << "), more than " << kLeftWorldMarginInMeters
        << " m beyond its bounds (" << Vec(obstacles_.bounds_min_in_meters) << ") .. ("
        << Vec(obstacles_.bounds_max_in_meters) << "), on the way to goal " << goal;
      summary.message = m.str();
      end_goal(GoalOutcome::kLeftWorld);
      break;
    }

    // Goals.
    const bool reached = (now.position_in_meters - goals_[static_cast<std::size_t>(goal)]).norm() <
                         o.goal_tolerance_in_meters;
    const bool timed_out = step - goal_start_step >= steps_per_goal;
    if (reached || timed_out) {
      end_goal(reached ? GoalOutcome::kReached : GoalOutcome::kTimedOut);
      ++goal;
      if (goal >= static_cast<int>(goals_.size())) break;
      goal_start_step = step;
      goal_start_energy = energy;
      goal_start_distance = distance;
      leg_start = now.position_in_meters;
      policy_->SetGoal(goals_[static_cast<std::size_t>(goal)]);
    }

    if (progress && step % steps_per_progress == 0) {
      MissionProgress p;
      p.simulated_time_in_seconds = now.time_in_seconds;
      p.wall_time_in_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
      p.goal = goal;
      p.num_goals = static_cast<int>(goals_.size());
      p.goals_reached = summary.goals_reached;
      progress(p);
    }
  }

  phases.Settle();
  TimeSplit& split = summary.time_split;
  split.physics = phases.seconds(kPhysics);
  split.ray_casting = phases.seconds(kRayCasting) + helper_ray_casting;
  split.map_update = phases.seconds(kMapUpdate);
  split.planning = phases.seconds(kPlanning);
  split.control = phases.seconds(kControl);
  split.logging = phases.seconds(kLogging);
  summary.status = crashed      ? MissionStatus::kCrashed
                   : left_world ? MissionStatus::kLeftWorld
                                : MissionStatus::kCompleted;
  summary.simulated_time_in_seconds = static_cast<double>(step) * dt;
  summary.energy_in_joules = energy;
  summary.distance_flown_in_meters = distance;
  summary.rays_cast = camera.rays_cast();
  for (const GoalSummary& gs : summary.goals) summary.path_cost += gs.first_plan_cost;
  summary.latency_median_in_seconds = Quantile(latencies, 0.5);
  summary.latency_p95_in_seconds = Quantile(latencies, 0.95);
  summary.latency_max_in_seconds =
      latencies.empty() ? 0.0 : *std::max_element(latencies.begin(), latencies.end());
  summary.wall_time_in_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  summary.real_time_factor = summary.wall_time_in_seconds > 0
                                 ? summary.simulated_time_in_seconds / summary.wall_time_in_seconds
                                 : 0.0;
  summary.cpu_time_in_seconds = ThreadCpuSeconds() - cpu_start + camera.HelperCpuSeconds();
  summary.scan_rays = map_->insert_statistics().rays;
  summary.scan_rays_through_clamped_free = map_->insert_statistics().rays_through_clamped_free;
  summary.cpu_real_time_factor =
      summary.cpu_time_in_seconds > 0
          ? summary.simulated_time_in_seconds / summary.cpu_time_in_seconds
          : 0.0;
  if (log) {
    log->Write(EndRecord{
        summary.simulated_time_in_seconds, std::string(EnumToString(summary.status)),
        summary.goals_reached, static_cast<int>(goals_.size()), summary.crashes, energy, distance,
        summary.expansions, summary.plans, summary.wall_time_in_seconds, summary.real_time_factor,
        summary.cpu_time_in_seconds, summary.cpu_real_time_factor});
  }
  return summary;
}

}  // namespace riskplan::sim
