#include "riskplan/sim/controller.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "riskplan/core/option_checks.h"

namespace riskplan::sim {

double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

bool ControllerOptions::IsValid(std::string* error) const {
  std::ostringstream m;
  RequirePositive(m, "position_gain_per_second", position_gain_per_second);
  RequirePositive(m, "velocity_gain_per_second", velocity_gain_per_second);
  RequireNonNegative(m, "velocity_integral_gain_per_second2", velocity_integral_gain_per_second2);
  RequireNonNegative(m, "max_integral_acceleration_in_meters_per_second2",
                     max_integral_acceleration_in_meters_per_second2);
  RequirePositive(m, "max_horizontal_speed_in_meters_per_second",
                  max_horizontal_speed_in_meters_per_second);
  RequirePositive(m, "max_up_speed_in_meters_per_second", max_up_speed_in_meters_per_second);
  RequirePositive(m, "max_down_speed_in_meters_per_second", max_down_speed_in_meters_per_second);
  RequirePositive(m, "attitude_gain_per_second", attitude_gain_per_second);
  RequirePositive(m, "yaw_gain_per_second", yaw_gain_per_second);
  RequirePositive(m, "max_roll_pitch_rate_in_radians_per_second",
                  max_roll_pitch_rate_in_radians_per_second);
  RequirePositive(m, "max_yaw_rate_in_radians_per_second", max_yaw_rate_in_radians_per_second);
  RequirePositive(m, "rate_gain_per_second", rate_gain_per_second);
  if (m.str().empty() && !(max_tilt_in_radians > 0.0 && max_tilt_in_radians < 1.4)) {
    m << "max_tilt_in_radians = " << max_tilt_in_radians << " must be in (0, 1.4)";
  }
  return FinishOptionChecks(m, error);
}

bool PathFollowerOptions::IsValid(std::string* error) const {
  std::ostringstream m;
  RequirePositive(m, "lookahead_in_meters", lookahead_in_meters);
  RequirePositive(m, "cruise_speed_in_meters_per_second", cruise_speed_in_meters_per_second);
  RequirePositive(m, "braking_acceleration_in_meters_per_second2",
                  braking_acceleration_in_meters_per_second2);
  RequirePositive(m, "min_corner_speed_in_meters_per_second",
                  min_corner_speed_in_meters_per_second);
  RequirePositive(m, "arrival_gain_per_second", arrival_gain_per_second);
  RequireNonNegative(m, "hold_distance_in_meters", hold_distance_in_meters);
  RequirePositive(m, "max_yaw_rate_in_radians_per_second", max_yaw_rate_in_radians_per_second);
  RequirePositive(m, "max_up_speed_in_meters_per_second", max_up_speed_in_meters_per_second);
  RequirePositive(m, "max_down_speed_in_meters_per_second", max_down_speed_in_meters_per_second);
  RequirePositive(m, "corner_velocity_change_in_meters_per_second",
                  corner_velocity_change_in_meters_per_second);
  RequirePositive(m, "max_lead_in_meters", max_lead_in_meters);
  if (m.str().empty() &&
      !(view_half_angle_in_radians > 0.0 && view_half_angle_in_radians <= 3.141592653589793)) {
    m << "view_half_angle_in_radians = " << view_half_angle_in_radians << " must be in (0, pi]";
  }
  RequirePositive(m, "blind_speed_in_meters_per_second", blind_speed_in_meters_per_second);
  return FinishOptionChecks(m, error);
}

// --- CascadedController ---

CascadedController::CascadedController(const ControllerOptions& options,
                                       const QuadrotorOptions& vehicle, double gravity)
    : options_(options),
      vehicle_(vehicle),
      gravity_(gravity),
      inverse_allocation_(vehicle.AllocationMatrix().inverse()) {}

std::array<double, 4> CascadedController::Update(const VehicleState& s, const Setpoint& sp,
                                                 double dt) {
  const ControllerOptions& o = options_;
  // Position -> velocity.
  Eigen::Vector3d v_sp = sp.velocity_in_meters_per_second;
  if (!sp.velocity_only) {
    v_sp += o.position_gain_per_second * (sp.position_in_meters - s.position_in_meters);
  }
  const double h = std::hypot(v_sp.x(), v_sp.y());
  if (h > o.max_horizontal_speed_in_meters_per_second) {
    v_sp.head<2>() *= o.max_horizontal_speed_in_meters_per_second / h;
  }
  v_sp.z() = std::clamp(v_sp.z(), -o.max_down_speed_in_meters_per_second,
                        o.max_up_speed_in_meters_per_second);

  // Velocity -> acceleration (PI with a clamped integral).
  const Eigen::Vector3d v_err = v_sp - s.velocity_in_meters_per_second;
  velocity_integral_ += o.velocity_integral_gain_per_second2 * v_err * dt;
  const double i_max = o.max_integral_acceleration_in_meters_per_second2;
  velocity_integral_ = velocity_integral_.cwiseMax(-i_max).cwiseMin(i_max);
  const Eigen::Vector3d a_sp = sp.acceleration_in_meters_per_second2 +
                               o.velocity_gain_per_second * v_err + velocity_integral_;

  // Acceleration -> thrust vector, tilt-limited.
  const double m = vehicle_.mass_in_kg;
  Eigen::Vector3d f =
      m * (a_sp + gravity_ * Eigen::Vector3d::UnitZ()) +
      vehicle_.linear_drag_in_newton_second_per_meter * s.velocity_in_meters_per_second;
  f.z() = std::max(f.z(), 0.2 * m * gravity_);
  const double f_xy = std::hypot(f.x(), f.y());
  const double f_xy_max = f.z() * std::tan(o.max_tilt_in_radians);
  if (f_xy > f_xy_max) f.head<2>() *= f_xy_max / f_xy;

  // Thrust vector + yaw -> desired attitude (body axes in world coordinates).
  const Eigen::Vector3d z_d = f.normalized();
  const Eigen::Vector3d x_c(std::cos(sp.yaw_in_radians), std::sin(sp.yaw_in_radians), 0.0);
  Eigen::Vector3d y_d = z_d.cross(x_c);
  if (y_d.norm() < 1e-6) y_d = z_d.cross(Eigen::Vector3d::UnitX());  // pointing straight at x_c
  y_d.normalize();
  const Eigen::Vector3d x_d = y_d.cross(z_d);
  Eigen::Matrix3d r_d;
  r_d.col(0) = x_d;
  r_d.col(1) = y_d;
  r_d.col(2) = z_d;
  const Eigen::Quaterniond q_d(r_d);
  const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
  const double collective = std::max(0.0, f.dot(r.col(2)));

  // Attitude -> body rates.
  Eigen::Quaterniond q_e = s.orientation.conjugate() * q_d;
  if (q_e.w() < 0.0) q_e.coeffs() *= -1.0;
  Eigen::Vector3d w_sp(2.0 * o.attitude_gain_per_second * q_e.x(),
                       2.0 * o.attitude_gain_per_second * q_e.y(),
                       2.0 * o.yaw_gain_per_second * q_e.z());
  const double rp = o.max_roll_pitch_rate_in_radians_per_second;
  w_sp.x() = std::clamp(w_sp.x(), -rp, rp);
  w_sp.y() = std::clamp(w_sp.y(), -rp, rp);
  w_sp.z() = std::clamp(w_sp.z(), -o.max_yaw_rate_in_radians_per_second,
                        o.max_yaw_rate_in_radians_per_second);

  // Rates -> torque (inertia-normalised P + gyroscopic feed-forward).
  const Eigen::Vector3d& w = s.angular_velocity_in_radians_per_second;
  const Eigen::Vector3d& j = vehicle_.inertia_in_kg_m2;
  const Eigen::Vector3d torque =
      j.cwiseProduct(o.rate_gain_per_second * (w_sp - w)) + w.cross(j.cwiseProduct(w));
  return Mix(collective, torque);
}

std::array<double, 4> CascadedController::Mix(double collective,
                                              const Eigen::Vector3d& torque) const {
  const double t_max = vehicle_.MaxThrustPerRotorInNewtons();
  const Eigen::Vector4d c = inverse_allocation_ * Eigen::Vector4d(collective, 0, 0, 0);
  Eigen::Vector4d rp = inverse_allocation_ * Eigen::Vector4d(0, torque.x(), torque.y(), 0);
  const Eigen::Vector4d yaw = inverse_allocation_ * Eigen::Vector4d(0, 0, 0, torque.z());
  // Roll/pitch first: its spread must fit in [0, t_max].
  const double spread = rp.maxCoeff() - rp.minCoeff();
  if (spread > t_max) rp *= t_max / spread;
  Eigen::Vector4d t = c + rp;
  // Then the collective: a uniform shift into range (changes no torque).
  if (t.maxCoeff() > t_max) t.array() -= t.maxCoeff() - t_max;
  if (t.minCoeff() < 0.0) t.array() -= t.minCoeff();
  // Yaw as far as it fits.
  double k = 1.0;
  for (int i = 0; i < 4; ++i) {
    if (yaw[i] > 0.0) k = std::min(k, (t_max - t[i]) / yaw[i]);
    if (yaw[i] < 0.0) k = std::min(k, -t[i] / yaw[i]);
  }
  t += std::max(k, 0.0) * yaw;
  return {t[0], t[1], t[2], t[3]};
}

// --- PathFollower ---

void PathFollower::SetPath(std::vector<Eigen::Vector3d> waypoints) {
  reference_lead_ = reference_placed_ ? std::max(0.0, reference_s_ - progress_) : 0.0;
  path_ = std::move(waypoints);
  cumulative_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) {
    cumulative_[i] = cumulative_[i - 1] + (path_[i] - path_[i - 1]).norm();
  }
  progress_ = 0.0;
  segment_ = 0;
  scan_rate_ = 0.0;
  reference_s_ = 0.0;
  reference_placed_ = false;
  if (path_.size() < 2) reference_speed_ = 0.0;
  if (!path_.empty()) carrot_ = path_.front();
}

double DistanceToPolyline(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p) {
  if (points.empty()) return std::numeric_limits<double>::infinity();
  double best = (p - points.front()).norm();
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Eigen::Vector3d ab = points[k + 1] - points[k];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - points[k]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (points[k] + t * ab)).norm());
  }
  return best;
}

double PathFollower::CrossTrackDistance(const Eigen::Vector3d& p) const {
  return path_.empty() ? 0.0 : DistanceToPolyline(path_, p);
}

Eigen::Vector3d PathFollower::PointAt(double s) const {
  if (path_.size() == 1 || s <= 0.0) return path_.front();
  if (s >= cumulative_.back()) return path_.back();
  std::size_t k = segment_;
  while (k + 2 < path_.size() && cumulative_[k + 1] < s) ++k;
  while (k > 0 && cumulative_[k] > s) --k;
  const double len = cumulative_[k + 1] - cumulative_[k];
  const double t = len > 0.0 ? (s - cumulative_[k]) / len : 0.0;
  return path_[k] + t * (path_[k + 1] - path_[k]);
}

double PathFollower::SpeedLimit(double s_near) const {
  const PathFollowerOptions& o = options_;
  const double a2 = 2.0 * o.braking_acceleration_in_meters_per_second2;
  double v = o.cruise_speed_in_meters_per_second;
  v = std::min(v, std::sqrt(a2 * std::max(0.0, PathLength() - s_near)));
  // Corners within braking distance (plus the look-ahead, since pure pursuit starts turning when
  // the carrot rounds the corner).
  const double horizon =
      o.cruise_speed_in_meters_per_second * o.cruise_speed_in_meters_per_second / a2 +
      o.lookahead_in_meters;
  for (std::size_t k = segment_ + 1; k + 1 < path_.size(); ++k) {
    const double ahead = cumulative_[k] - s_near;
    if (ahead > horizon) break;
    const Eigen::Vector3d in = path_[k] - path_[k - 1];
    const Eigen::Vector3d out = path_[k + 1] - path_[k];
    if (in.norm() < 1e-9 || out.norm() < 1e-9) continue;
    const double cos_theta = std::clamp(in.normalized().dot(out.normalized()), -1.0, 1.0);
    // cos^2(theta / 2) = (1 + cos theta) / 2.
    const double v_corner = std::max(o.min_corner_speed_in_meters_per_second,
                                     o.cruise_speed_in_meters_per_second * 0.5 * (1.0 + cos_theta));
    const double d = std::max(0.0, ahead - 0.5 * o.lookahead_in_meters);
    v = std::min(v, std::sqrt(v_corner * v_corner + a2 * d));
  }
  return v;
}

Setpoint PathFollower::Update(const VehicleState& state, double dt) {
  const Eigen::Vector3d& p = state.position_in_meters;
  if (!yaw_initialised_) {
    yaw_ = state.Yaw();
    yaw_initialised_ = true;
  }
  if (path_.empty()) Hold(p);
  Setpoint sp;
  sp.yaw_in_radians = yaw_;
  if (path_.size() == 1) {
    carrot_ = path_.front();
    sp.position_in_meters = path_.front();
    reference_speed_ = 0.0;
    if (scan_rate_ != 0.0) {
      yaw_ = WrapAngle(yaw_ + scan_rate_ * dt);
      sp.yaw_in_radians = yaw_;
    }
    return sp;
  }
  return options_.mode == FollowMode::kCorridor ? UpdateCorridor(state, dt, sp)
                                                : UpdatePursuit(state, dt, sp);
}

void PathFollower::Project(const Eigen::Vector3d& p, double* distance) {
  // Looks only a little ahead of the last projection so a path that passes near itself later
  // does not capture the vehicle early.
  const double window = progress_ + options_.lookahead_in_meters + 1.0;
  double best_distance = std::numeric_limits<double>::infinity();
  double best_s = progress_;
  std::size_t best_k = segment_;
  for (std::size_t k = segment_; k + 1 < path_.size() && cumulative_[k] <= window; ++k) {
    const Eigen::Vector3d ab = path_[k + 1] - path_[k];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - path_[k]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (p - (path_[k] + t * ab)).norm();
    if (d < best_distance - 1e-9) {
      best_distance = d;
      best_s = cumulative_[k] + t * std::sqrt(len2);
      best_k = k;
    }
  }
  if (best_s >= progress_) {
    progress_ = best_s;
    segment_ = best_k;
  }
  *distance = best_distance;
}

void PathFollower::TurnTowards(const Eigen::Vector3d& dir, double dt) {
  // Nose towards `dir` when it is not (nearly) vertical, rate-limited.
  if (!options_.face_direction_of_travel || std::hypot(dir.x(), dir.y()) < 1e-6) return;
  const double wanted = std::atan2(dir.y(), dir.x());
  const double step = options_.max_yaw_rate_in_radians_per_second * dt;
  yaw_ = WrapAngle(yaw_ + std::clamp(WrapAngle(wanted - yaw_), -step, step));
}

Setpoint PathFollower::UpdatePursuit(const VehicleState& state, double dt, Setpoint sp) {
  const PathFollowerOptions& o = options_;
  const Eigen::Vector3d& p = state.position_in_meters;
  double best_distance = 0.0;
  Project(p, &best_distance);
  const double total = PathLength();
  carrot_ = PointAt(std::min(progress_ + o.lookahead_in_meters, total));
  const double to_end = (path_.back() - p).norm();

  if (total - progress_ < o.hold_distance_in_meters && to_end < o.hold_distance_in_meters) {
    sp.position_in_meters = path_.back();
    return sp;  // position mode at the end point
  }

  const Eigen::Vector3d dir = carrot_ - p;
  const double dist = dir.norm();
  double speed = SpeedLimit(progress_);
  speed = std::min(speed, o.arrival_gain_per_second * (total - progress_ + best_distance));
  const Eigen::Vector3d unit = dist > 1e-9 ? Eigen::Vector3d(dir / dist) : Eigen::Vector3d::Zero();
  if (unit.z() > 1e-9) speed = std::min(speed, o.max_up_speed_in_meters_per_second / unit.z());
  if (unit.z() < -1e-9) speed = std::min(speed, o.max_down_speed_in_meters_per_second / -unit.z());

  sp.velocity_only = true;
  sp.velocity_in_meters_per_second = speed * unit;
  sp.position_in_meters = carrot_;
  if (std::hypot(dir.x(), dir.y()) > 0.25 * o.lookahead_in_meters) TurnTowards(dir, dt);
  sp.yaw_in_radians = yaw_;
  return sp;
}

}  // namespace riskplan::sim
