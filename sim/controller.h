// Flight control: a cascaded controller (position -> velocity -> attitude -> body rates -> rotor
// thrusts) and a path follower that turns a polyline into its set-points with a look-ahead point
// and a speed limit. Ground-truth state feedback (no estimator). Frames as in sim/quadrotor.h:
// world ENU z-up, body FLU.
//
// The cascade, every physics step (dt):
//   velocity set-point  v* = v_ff + K_p (p* - p)                  (position mode; else v* = v_ff)
//                       clamped to the horizontal / up / down speed limits;
//   acceleration        a* = a_ff + K_v (v* - v) + K_i int (v* - v) dt   (|integral| <= a_i,max);
//   thrust vector       f  = m (a* + g e_z) + c_drag v            (drag feed-forward, no wind);
//                       the horizontal part is cut to the tilt limit |f_xy| <= f_z tan(theta_max);
//   attitude            z_d = f / |f|,  x_d from the yaw set-point psi* (Lee et al. 2010):
//                       y_d = z_d x (cos psi*, sin psi*, 0) / |.|,  x_d = y_d x z_d;
//                       collective T = f . z_b (thrust along the current body axis);
//   body-rate set-point with q_e = q^-1 q_d (sign fixed so w_e >= 0):
//                       w* = 2 (K_rp q_e,x, K_rp q_e,y, K_yaw q_e,z), clamped per axis;
//   torque              tau = J (K_w (w* - w)) + w x J w          (inertia-normalised, so the
//                       gains are the closed-loop bandwidths in 1/s for any vehicle);
//   mixer               [T_0..T_3] = A^-1 [T, tau]  (A: QuadrotorOptions::AllocationMatrix) with
//                       saturation priority roll/pitch > collective > yaw: roll/pitch is scaled
//                       into the thrust range, the collective shifted (a uniform shift changes no
//                       torque: sum x_i = sum y_i = sum spin_i = 0), yaw added as far as it fits.
// The loop bandwidths (1/s) are separated by factors of 2.5-3 and the rate loop (20/s) sits below
// the motor lag (1 / 12.5-25 ms): K_p 1, K_v 2.5 give the position loop a damping ratio of about
// 0.8 (s^2 + K_v s + K_v K_p), so a step overshoots by a few per cent.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "riskplan/core/enum_names.h"
#include "riskplan/sim/quadrotor.h"

namespace riskplan::sim {

struct ControllerOptions {
  double position_gain_per_second = 1.0;            // K_p
  double velocity_gain_per_second = 2.5;            // K_v
  double velocity_integral_gain_per_second2 = 1.5;  // K_i
  double max_integral_acceleration_in_meters_per_second2 = 2.0;
  double max_horizontal_speed_in_meters_per_second = 4.0;
  double max_up_speed_in_meters_per_second = 2.0;
  double max_down_speed_in_meters_per_second = 1.5;
  double max_tilt_in_radians = 0.6;       // about 34 degrees
  double attitude_gain_per_second = 7.0;  // K_rp
  double yaw_gain_per_second = 2.5;       // K_yaw
  double max_roll_pitch_rate_in_radians_per_second = 4.0;
  double max_yaw_rate_in_radians_per_second = 1.5;
  double rate_gain_per_second = 20.0;  // K_w

  bool IsValid(std::string* error) const;
};

// What the controller tracks. In velocity-only mode the position is ignored (kept for logs).
struct Setpoint {
  Eigen::Vector3d position_in_meters = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_in_meters_per_second = Eigen::Vector3d::Zero();
  // Feed-forward added to the velocity loop's acceleration command.
  Eigen::Vector3d acceleration_in_meters_per_second2 = Eigen::Vector3d::Zero();
  bool velocity_only = false;
  double yaw_in_radians = 0.0;
};

class CascadedController {
 public:
  // `options` must be valid; the vehicle options give mass, inertia, drag and the mixer.
  CascadedController(const ControllerOptions& options, const QuadrotorOptions& vehicle,
                     double gravity_in_meters_per_second2 = 9.80665);

  // One control step of dt seconds: rotor thrust commands (N) for the set-point.
  std::array<double, 4> Update(const VehicleState& state, const Setpoint& setpoint, double dt);
  void Reset() { velocity_integral_.setZero(); }
  const ControllerOptions& options() const { return options_; }

 private:
  std::array<double, 4> Mix(double collective, const Eigen::Vector3d& torque) const;

  ControllerOptions options_;
  QuadrotorOptions vehicle_;
  double gravity_;
  Eigen::Matrix4d inverse_allocation_;
  Eigen::Vector3d velocity_integral_ = Eigen::Vector3d::Zero();
};

enum class FollowMode {
  kCorridor,  // a reference point moves along the path with a speed profile (default)
  kPursuit,   // pure pursuit of a look-ahead carrot
};

struct PathFollowerOptions {
  FollowMode mode = FollowMode::kCorridor;
  // Distance along the path from the vehicle's projection to the carrot it flies towards.
  double lookahead_in_meters = 1.5;
  double cruise_speed_in_meters_per_second = 3.0;
  // Deceleration assumed when slowing down for corners and the end of the path.
  double braking_acceleration_in_meters_per_second2 = 1.5;
  // Speed allowed at a corner of turn angle theta: cruise * cos^2(theta / 2), at least this.
  double min_corner_speed_in_meters_per_second = 0.4;
  // Near the end the speed is also at most arrival_gain * remaining distance (a P position loop).
  double arrival_gain_per_second = 1.0;
  // Within this distance of the end the follower holds the end point (position mode).
  double hold_distance_in_meters = 0.3;
  // Turn the nose (and the camera) towards the carrot at most this fast.
  double max_yaw_rate_in_radians_per_second = 1.5;
  bool face_direction_of_travel = true;
  // Limits used to keep the commanded direction (copied from the controller by the mission).
  double max_up_speed_in_meters_per_second = 2.0;
  double max_down_speed_in_meters_per_second = 1.5;
  // kCorridor: at a corner the reference's velocity vector may change by at most this much (the
  // speed there is this / (2 sin(theta / 2)) for a turn of theta), and the reference may lead the
  // vehicle's projection on the path by at most max_lead_in_meters.
  double corner_velocity_change_in_meters_per_second = 0.25;
  double max_lead_in_meters = 0.2;
  // kCorridor with face_direction_of_travel: the camera looks along the nose, and the nose turns at
  // a limited rate, so after a turn the vehicle would fly for a while towards space it has not
  // seen. The reference therefore moves at most blind_speed while the path's horizontal direction
  // is view_half_angle or more off the vehicle's heading, and at most a linear blend towards the
  // cruise speed as the heading closes in on it (the mission sets the half angle from the camera).
  double view_half_angle_in_radians = 0.7853981633974483;  // a 90 degree camera
  double blind_speed_in_meters_per_second = 0.3;

  bool IsValid(std::string* error) const;
};

// Follows a polyline (world frame, metres); the vehicle's projection on the path advances
// monotonically.
// kCorridor (sim/path_follower_corridor.cc): a reference point moves along the path at a speed
// profile that brakes (braking_acceleration) to a corner speed before each corner, accelerates at
// the same rate after it, respects the cruise and climb/descent limits and stops at the end, and
// stays slow while the vehicle's nose (its camera) does not yet point along the path; the
// controller tracks it in position mode with the reference velocity as feed-forward. Because the
// reference stays on the path and its velocity changes by at most
// corner_velocity_change_in_meters_per_second at a corner, the vehicle stays close to the planned
// cells: tests/sim/follower_test.cc measures the cross-track bound.
// kPursuit: the carrot is `lookahead` further along; the commanded velocity points at the carrot
// with the smallest of the speed limits (cruise, corners ahead, end of path). At a corner of turn
// angle theta the carrot's chord passes (L / 2) sin(theta / 2) inside the corner (0.35 L at
// 90 degrees), plus the vehicle's lag: it cuts corners by more than half a cell.
class PathFollower {
 public:
  explicit PathFollower(const PathFollowerOptions& options) : options_(options) {}

  // A new path; the vehicle's projection restarts at its beginning. Fewer than 2 points: hold the
  // single point (or the current position when empty, see Update).
  void SetPath(std::vector<Eigen::Vector3d> waypoints);
  // Keep position at `point` (a path of one point).
  void Hold(const Eigen::Vector3d& point) { SetPath({point}); }
  // Keep position at `point` and turn the nose (and the camera) at `yaw_rate` (rad/s, positive
  // counter-clockwise) to look around; a new path ends the scan.
  void HoldAndScan(const Eigen::Vector3d& point, double yaw_rate_in_radians_per_second) {
    SetPath({point});
    scan_rate_ = yaw_rate_in_radians_per_second;
  }
  bool scanning() const { return scan_rate_ != 0.0; }
  const std::vector<Eigen::Vector3d>& path() const { return path_; }

  Setpoint Update(const VehicleState& state, double dt);

  double PathLength() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  double progress_in_meters() const { return progress_; }
  // Distance from the last projection to the end of the path, along it.
  double RemainingInMeters() const { return PathLength() - progress_; }
  // The point the vehicle flies towards (for logs).
  const Eigen::Vector3d& carrot() const { return carrot_; }
  // Distance from `p` to the path polyline (a single point's distance for a held point).
  double CrossTrackDistance(const Eigen::Vector3d& p) const;

 private:
  Eigen::Vector3d PointAt(double s) const;
  double SpeedLimit(double s_near) const;
  void Project(const Eigen::Vector3d& p, double* distance);
  Setpoint UpdatePursuit(const VehicleState& state, double dt, Setpoint sp);
  Setpoint UpdateCorridor(const VehicleState& state, double dt, Setpoint sp);
  // kCorridor: the profile's speed limit at arc length s, and the path's direction there.
  double CorridorSpeedLimit(double s) const;
  // kCorridor: the speed the vehicle's heading allows along `tangent` (the camera's view).
  double ViewSpeedLimit(double vehicle_yaw, const Eigen::Vector3d& tangent) const;
  Eigen::Vector3d TangentAt(double s) const;
  void TurnTowards(const Eigen::Vector3d& direction, double dt);

  PathFollowerOptions options_;
  std::vector<Eigen::Vector3d> path_;
  std::vector<double> cumulative_;  // arc length at each waypoint
  double progress_ = 0.0;
  std::size_t segment_ = 0;
  Eigen::Vector3d carrot_ = Eigen::Vector3d::Zero();
  bool yaw_initialised_ = false;
  double yaw_ = 0.0;
  double scan_rate_ = 0.0;
  // kCorridor: the reference's arc length and speed; a new path keeps the speed.
  double reference_s_ = 0.0;
  double reference_speed_ = 0.0;
  double reference_lead_ = 0.0;  // ahead of the vehicle's projection when the path was replaced
  Eigen::Vector3d reference_direction_ = Eigen::Vector3d::Zero();  // its last tangent
  bool reference_placed_ = false;
};

}  // namespace riskplan::sim

namespace riskplan {
template <>
struct EnumNames<sim::FollowMode> {
  static constexpr std::array<std::pair<sim::FollowMode, std::string_view>, 2> kNames{
      {{sim::FollowMode::kCorridor, "corridor"}, {sim::FollowMode::kPursuit, "pursuit"}}};
};
}  // namespace riskplan

namespace riskplan::sim {

// Distance from `p` to a polyline (to its single point when it has one; +infinity when empty).
double DistanceToPolyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p);

// Wraps an angle to (-pi, pi].
double WrapAngle(double a);

}  // namespace riskplan::sim
