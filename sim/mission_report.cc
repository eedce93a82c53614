// What a mission writes about itself: the flight log's header and world records, its options as
// (key, value) pairs, and the summary's reports.
#include <iomanip>
#include <sstream>

#include "riskplan/revision.h"  // generated: cmake/RiskplanRevision.cmake
#include "riskplan/sim/internal/mission_support.h"
#include "riskplan/sim/mission.h"

namespace riskplan::sim {

using internal::E;
using internal::Num;
using internal::Vec;

void Mission::WriteLogHeader(FlightLogWriter* log,
                             const std::vector<std::pair<std::string, std::string>>& extra) const {
  log->Header("format", std::string(kFlightLogMagic));
  log->Header("format_version", std::to_string(kFlightLogVersion));
  log->Header("git_revision", BuildRevision());
  for (const auto& [k, v] : extra) log->Header(k, v);
  log->Header("seed", std::to_string(options_.seed));
  log->Header("world.name", world_.name);
  log->Header("world.source", world_.source);
  log->Header("world.bounds",
              Vec(obstacles_.bounds_min_in_meters) + " " + Vec(obstacles_.bounds_max_in_meters));
  log->Header("world.ground", obstacles_.has_ground ? Num(obstacles_.ground_z_in_meters) : "none");
  log->Header("strategy", strategy_.Describe());
  log->Header("planner", policy_->Name());
  const GridGeometry& g = map_->geometry();
  log->Header("planning_grid", std::to_string(g.nx()) + " " + std::to_string(g.ny()) + " " +
                                   std::to_string(g.nz()) + " cells of " + Num(g.resolution()) +
                                   " m from " + Vec(E(g.origin())));
  log->Header("start", Vec(start_));
  for (const auto& [k, v] : DescribeOptions(options_)) log->Header(k, v);
  for (std::size_t i = 0; i < obstacles_.boxes.size(); ++i) {
    const BoxObstacle& b = obstacles_.boxes[i];
    log->Write(BoxRecord{b.name, b.center_in_meters.x(), b.center_in_meters.y(),
                         b.center_in_meters.z(), b.size_in_meters.x(), b.size_in_meters.y(),
                         b.size_in_meters.z(), b.yaw_in_radians});
  }
  for (const CylinderObstacle& c : obstacles_.cylinders) {
    log->Write(CylinderRecord{c.name, c.base_center_in_meters.x(), c.base_center_in_meters.y(),
                              c.base_center_in_meters.z(), c.radius_in_meters, c.height_in_meters});
  }
  for (const maps::Surface& s : world_.surfaces) {
    log->Write(
        SurfaceRecord{s.label, s.center_x, s.center_y, s.size_x, s.size_y, s.yaw_in_radians});
  }
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    log->Write(GoalRecord{static_cast<int>(i), goals_[i].x(), goals_[i].y(), goals_[i].z()});
  }
}

std::string MissionSummary::BriefReport() const {
  std::ostringstream s;
  s << EnumToString(status) << ": " << goals_reached << "/" << goals.size() << " goals reached";
  if (goals_timed_out) s << ", " << goals_timed_out << " timed out";
  if (crashes) s << ", crashed (" << crash_cause << ", " << crash_attribution << ")";
  s << std::fixed << std::setprecision(1) << ", " << simulated_time_in_seconds << " s flown, "
    << distance_flown_in_meters << " m, " << energy_in_joules / 1000.0 << " kJ, " << plans
    << " plans, real-time factor " << real_time_factor << "x wall, " << cpu_real_time_factor
    << "x CPU";
  return s.str();
}

std::string MissionSummary::FullReport() const {
  std::ostringstream s;
  s << BriefReport() << "\n";
  if (!message.empty()) s << "  " << message << "\n";
  s << std::fixed << std::setprecision(3);
  s << "  planning: " << plans << " plans (" << failed_plans << " failed), " << expansions
    << " expansions, path cost (first plans) " << path_cost << ", latency median "
    << latency_median_in_seconds * 1e3 << " ms, p95 " << latency_p95_in_seconds * 1e3 << " ms, max "
    << latency_max_in_seconds * 1e3 << " ms, " << budget_stopped_plans
    << " stopped by the expansion budget\n";
  s << "  following: largest distance from the planned path " << max_cross_track_in_meters
    << " m (corridor tolerance " << corridor_tolerance_in_meters << " m)\n";
  const double total = time_split.Total();
  auto part = [&](const char* name, double v) {
    s << "    " << std::left << std::setw(12) << name << std::right << std::setw(9) << v << " s "
      << std::setw(6) << std::setprecision(1) << (total > 0 ? 100.0 * v / total : 0.0) << " %\n"
      << std::setprecision(3);
  };
  s << "  " << simulated_time_in_seconds << " s simulated in " << wall_time_in_seconds
    << " s wall (" << std::setprecision(1) << real_time_factor << "x real time), "
    << std::setprecision(3) << cpu_time_in_seconds << " s CPU (" << std::setprecision(1)
    << cpu_real_time_factor << "x); CPU time split:\n"
    << std::setprecision(3);
  part("physics", time_split.physics);
  part("ray casting", time_split.ray_casting);
  part("map update", time_split.map_update);
  part("planning", time_split.planning);
  part("control", time_split.control);
  part("logging", time_split.logging);
  s << "  " << depth_frames << " depth frames, " << rays_cast << " rays (" << std::setprecision(2)
    << (time_split.ray_casting > 0 ? rays_cast / time_split.ray_casting / 1e6 : 0.0)
    << " M rays/s), " << changed_cells << " changed cells\n";
  if (scan_rays > 0) {
    s << "  " << scan_rays << " scan rays inserted, " << scan_rays_through_clamped_free << " ("
      << std::setprecision(1) << 100.0 * scan_rays_through_clamped_free / scan_rays
      << " %) only through space already clamped free\n";
  }
  s << std::setprecision(1);
  for (const GoalSummary& g : goals) {
    s << "  goal " << std::setw(2) << g.index << " (" << g.position_in_meters.x() << ", "
      << g.position_in_meters.y() << ", " << g.position_in_meters.z() << "): " << std::left
      << std::setw(13) << EnumToString(g.outcome) << std::right;
    if (g.outcome != GoalOutcome::kNotAttempted) {
      s << " " << g.traversal_time_in_seconds << " s, " << g.distance_flown_in_meters
        << " m (straight " << g.straight_distance_in_meters << "), " << g.energy_in_joules / 1000.0
        << " kJ, " << g.plans << " plans, " << g.expansions << " expansions, cost "
        << g.first_plan_cost;
    }
    s << "\n";
  }
  return s.str();
}

std::vector<std::pair<std::string, std::string>> DescribeOptions(const MissionOptions& o) {
  std::vector<std::pair<std::string, std::string>> d;
  auto add = [&](const std::string& k, const std::string& v) { d.emplace_back("option." + k, v); };
  add("mission.strategy", std::string(EnumToString(o.strategy)));
  const StrategyParameters& sp = o.strategy_parameters;
  add("strategy.risk_preset", std::string(EnumToString(sp.risk_preset)));
  add("strategy.cost_preset", std::string(EnumToString(sp.cost_preset)));
  add("strategy.cell_size_in_meters", Num(sp.cell_size_in_meters));
  add("strategy.max_altitude_in_meters", Num(sp.max_altitude_in_meters));
  add("strategy.altitude_2d_in_meters", Num(sp.altitude_2d_in_meters));
  add("strategy.horizontal_cost_per_meter", Num(sp.horizontal_cost_per_meter));
  add("strategy.up_cost_per_meter", Num(sp.up_cost_per_meter));
  add("strategy.down_cost_per_meter", Num(sp.down_cost_per_meter));
  add("strategy.risk_weight", Num(sp.risk_weight));
  add("strategy.neighbour_risk", Num(sp.neighbour_risk));
  add("strategy.risk_scale", Num(sp.risk_scale));
  add("strategy.max_cell_risk", Num(sp.max_cell_risk));
  add("strategy.obstacle_occupancy_threshold", Num(sp.obstacle_occupancy_threshold));
  add("strategy.smooth_factor", Num(sp.smooth_factor));
  add("strategy.vertical_switch_cost", Num(sp.vertical_switch_cost));
  {
    std::string bands, probs;
    auto append = [](std::string& list, double v) {
      if (!list.empty()) list += ' ';
      list += Num(v);
    };
    for (double v : sp.height_prior.min_altitude_in_meters) append(bands, v);
    for (double v : sp.height_prior.probability) append(probs, v);
    add("strategy.height_prior.min_altitude_in_meters", bands);
    add("strategy.height_prior.probability", probs);
  }
  add("planner.planner", o.planner.planner);
  add("planner.max_expansions", std::to_string(o.planner.max_expansions));
  add("planner.heuristic_weight", Num(o.planner.heuristic_weight));
  add("planner.risk_heuristic", o.planner.risk_heuristic ? "true" : "false");
  add("planner.rate_in_hertz", Num(o.planner.rate_in_hertz));
  add("planner.incremental_rate_in_hertz", Num(o.planner.incremental_rate_in_hertz));
  add("planner.replan_when_path_blocked", o.planner.replan_when_path_blocked ? "true" : "false");
  add("planner.repair_radius_in_cells", std::to_string(o.planner.repair_radius_in_cells));
  const QuadrotorOptions& v = o.vehicle;
  add("vehicle.preset", v.preset);
  add("vehicle.mass_in_kg", Num(v.mass_in_kg));
  add("vehicle.inertia_in_kg_m2", Vec(v.inertia_in_kg_m2));
  {
    std::string pos, spin;
    for (int i = 0; i < 4; ++i) {
      // Appended piece by piece: GCC 12 reports a false -Wrestrict for "literal" + std::string&&.
      if (i > 0) {
        pos += "; ";
        spin += ' ';
      }
      pos += Num(v.rotor_positions_in_meters[i].x());
      pos += ' ';
      pos += Num(v.rotor_positions_in_meters[i].y());
      spin += std::to_string(v.rotor_spin[i]);
    }
    add("vehicle.rotor_positions_in_meters", pos);
    add("vehicle.rotor_spin", spin);
  }
  add("vehicle.thrust_coefficient_in_newton_second2", Num(v.thrust_coefficient_in_newton_second2));
  add("vehicle.torque_coefficient_in_meters", Num(v.torque_coefficient_in_meters));
  add("vehicle.max_rotor_speed_in_radians_per_second",
      Num(v.max_rotor_speed_in_radians_per_second));
  add("vehicle.motor_time_constant_up_in_seconds", Num(v.motor_time_constant_up_in_seconds));
  add("vehicle.motor_time_constant_down_in_seconds", Num(v.motor_time_constant_down_in_seconds));
  add("vehicle.rotor_radius_in_meters", Num(v.rotor_radius_in_meters));
  add("vehicle.linear_drag_in_newton_second_per_meter",
      Num(v.linear_drag_in_newton_second_per_meter));
  add("vehicle.body_radius_in_meters", Num(v.body_radius_in_meters));
  add("vehicle.power_efficiency", Num(v.power_efficiency));
  add("vehicle.air_density_in_kg_per_m3", Num(v.air_density_in_kg_per_m3));
  const ControllerOptions& c = o.controller;
  add("controller.position_gain_per_second", Num(c.position_gain_per_second));
  add("controller.velocity_gain_per_second", Num(c.velocity_gain_per_second));
  add("controller.velocity_integral_gain_per_second2", Num(c.velocity_integral_gain_per_second2));
  add("controller.max_integral_acceleration_in_meters_per_second2",
      Num(c.max_integral_acceleration_in_meters_per_second2));
  add("controller.max_horizontal_speed_in_meters_per_second",
      Num(c.max_horizontal_speed_in_meters_per_second));
  add("controller.max_up_speed_in_meters_per_second", Num(c.max_up_speed_in_meters_per_second));
  add("controller.max_down_speed_in_meters_per_second", Num(c.max_down_speed_in_meters_per_second));
  add("controller.max_tilt_in_radians", Num(c.max_tilt_in_radians));
  add("controller.attitude_gain_per_second", Num(c.attitude_gain_per_second));
  add("controller.yaw_gain_per_second", Num(c.yaw_gain_per_second));
  add("controller.max_roll_pitch_rate_in_radians_per_second",
      Num(c.max_roll_pitch_rate_in_radians_per_second));
  add("controller.max_yaw_rate_in_radians_per_second", Num(c.max_yaw_rate_in_radians_per_second));
  add("controller.rate_gain_per_second", Num(c.rate_gain_per_second));
  const PathFollowerOptions& f = o.follower;
  add("follower.mode", std::string(EnumToString(f.mode)));
  add("follower.corner_velocity_change_in_meters_per_second",
      Num(f.corner_velocity_change_in_meters_per_second));
  add("follower.max_lead_in_meters", Num(f.max_lead_in_meters));
  add("follower.lookahead_in_meters", Num(f.lookahead_in_meters));
  add("follower.cruise_speed_in_meters_per_second", Num(f.cruise_speed_in_meters_per_second));
  add("follower.braking_acceleration_in_meters_per_second2",
      Num(f.braking_acceleration_in_meters_per_second2));
  add("follower.min_corner_speed_in_meters_per_second",
      Num(f.min_corner_speed_in_meters_per_second));
  add("follower.arrival_gain_per_second", Num(f.arrival_gain_per_second));
  add("follower.hold_distance_in_meters", Num(f.hold_distance_in_meters));
  add("follower.max_yaw_rate_in_radians_per_second", Num(f.max_yaw_rate_in_radians_per_second));
  add("follower.face_direction_of_travel", f.face_direction_of_travel ? "true" : "false");
  add("follower.blind_speed_in_meters_per_second", Num(f.blind_speed_in_meters_per_second));
  const DepthCameraOptions& cam = o.camera;
  add("camera.horizontal_fov_in_radians", Num(cam.horizontal_fov_in_radians));
  add("camera.width_in_pixels", std::to_string(cam.width_in_pixels));
  add("camera.height_in_pixels", std::to_string(cam.height_in_pixels));
  add("camera.min_range_in_meters", Num(cam.min_range_in_meters));
  add("camera.max_range_in_meters", Num(cam.max_range_in_meters));
  add("camera.rate_in_hertz", Num(cam.rate_in_hertz));
  add("camera.mount_position_in_meters", Vec(cam.mount_position_in_meters));
  add("camera.mount_pitch_in_radians", Num(cam.mount_pitch_in_radians));
  add("camera.noise_constant_in_meters", Num(cam.noise_constant_in_meters));
  add("camera.noise_quadratic_per_meter", Num(cam.noise_quadratic_per_meter));
  add("camera.noise_offset_in_meters", Num(cam.noise_offset_in_meters));
  add("camera.dropout_probability", Num(cam.dropout_probability));
  add("camera.no_return_clears", cam.no_return_clears ? "true" : "false");
  add("camera.ray_cast_threads", std::to_string(cam.ray_cast_threads));
  add("distance_sensor.crash_distance_in_meters", Num(o.distance_sensor.crash_distance_in_meters));
  add("wind.mean_in_meters_per_second", Vec(o.wind.mean_in_meters_per_second));
  add("wind.gust_sigma_in_meters_per_second", Num(o.wind.gust_sigma_in_meters_per_second));
  add("wind.gust_correlation_time_in_seconds", Num(o.wind.gust_correlation_time_in_seconds));
  add("scene.cylinder_segments", std::to_string(o.scene.cylinder_segments));
  add("scene.gravity_in_meters_per_second2", Num(o.scene.gravity_in_meters_per_second2));
  add("map.resolution_in_meters", Num(o.map_resolution_in_meters));
  add("map.sensor.probability_hit", Num(o.map_sensor.probability_hit));
  add("map.sensor.probability_miss", Num(o.map_sensor.probability_miss));
  add("map.sensor.clamping_min", Num(o.map_sensor.clamping_min));
  add("map.sensor.clamping_max", Num(o.map_sensor.clamping_max));
  add("map.sensor.occupancy_threshold", Num(o.map_sensor.occupancy_threshold));
  add("mission.num_goals", std::to_string(o.num_goals));
  {
    std::string goals;
    for (const Eigen::Vector3d& g : o.goals) goals += (goals.empty() ? "" : "; ") + Vec(g);
    add("mission.goals", goals.empty() ? "random" : goals);
  }
  add("mission.start", o.start ? Vec(*o.start) : "auto");
  add("mission.goal_altitude_in_meters", Num(o.goal_altitude_in_meters));
  add("mission.goal_clearance_in_meters", Num(o.goal_clearance_in_meters));
  add("mission.traverse_clearance_in_meters", Num(o.traverse_clearance_in_meters));
  add("mission.min_goal_separation_in_meters", Num(o.min_goal_separation_in_meters));
  add("mission.goal_tolerance_in_meters", Num(o.goal_tolerance_in_meters));
  add("mission.goal_timeout_in_seconds", Num(o.goal_timeout_in_seconds));
  add("mission.physics_rate_in_hertz", Num(o.physics_rate_in_hertz));
  add("mission.log_rate_in_hertz", Num(o.log_rate_in_hertz));
  add("mission.scan_yaw_rate_in_radians_per_second", Num(o.scan_yaw_rate_in_radians_per_second));
  add("mission.corridor_tolerance_in_meters", Num(o.CorridorTolerance()));
  add("mission.seed", std::to_string(o.seed));
  return d;
}

std::string BuildRevision() { return RISKPLAN_GIT_REVISION; }

}  // namespace riskplan::sim
