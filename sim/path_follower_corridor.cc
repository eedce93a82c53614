// PathFollower's corridor mode (sim/controller.h): a reference point moving along the path with a
// speed profile, tracked in position mode with velocity feed-forward.
//
// The profile at arc length s is the smallest of
//   - the cruise speed, and on a climbing or descending segment the vertical speed limits;
//   - for every corner k ahead (arc length s_k): sqrt(v_k^2 + 2 a (s_k - s)), where the corner
//     speed v_k = dv / (2 sin(theta_k / 2)) for a turn of theta_k (the reference's velocity
//     vector then changes by at most dv there), capped by both adjacent segments' limits;
//   - the stop at the end: sqrt(2 a (L - s)).
// The reference accelerates at most at a, so it also leaves every corner slowly; its tangential
// acceleration is fed forward, so the vehicle does not lag behind it when it brakes.
//
// The camera looks along the nose, which turns at a limited rate (1.5 rad/s: about 1 s for a
// 90 degree corner, plus the yaw loop's lag). Without a further limit the reference reaches
// 1.5 m/s along a new segment before the camera sees along it, and a wall first observed there
// (a blocked path, replanned backwards) lies closer than the vehicle's stopping distance. So the
// speed is also at most blind + (cruise - blind) * max(0, 1 - |heading error| / half angle), with
// the heading error between the vehicle's yaw and the path's direction at the reference; the
// reference brakes to it at most at a.
#include <algorithm>
#include <cmath>

#include "riskplan/sim/controller.h"

namespace riskplan::sim {
namespace {

// The speed limit along a segment of direction `d` (not necessarily unit).
double SegmentLimit(const PathFollowerOptions& o, const Eigen::Vector3d& d) {
  const double n = d.norm();
  double v = o.cruise_speed_in_meters_per_second;
  if (n < 1e-12) return v;
  const double uz = d.z() / n;
  if (uz > 1e-9) v = std::min(v, o.max_up_speed_in_meters_per_second / uz);
  if (uz < -1e-9) v = std::min(v, o.max_down_speed_in_meters_per_second / -uz);
  return v;
}

}  // namespace

Eigen::Vector3d PathFollower::TangentAt(double s) const {
  std::size_t k = 0;
  while (k + 2 < path_.size() && cumulative_[k + 1] <= s) ++k;
  const Eigen::Vector3d d = path_[k + 1] - path_[k];
  const double n = d.norm();
  return n > 1e-12 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::Zero();
}

double PathFollower::CorridorSpeedLimit(double s) const {
  const PathFollowerOptions& o = options_;
  const double a2 = 2.0 * o.braking_acceleration_in_meters_per_second2;
  const double total = PathLength();
  std::size_t k = 0;
  while (k + 2 < path_.size() && cumulative_[k + 1] <= s) ++k;
  double v = SegmentLimit(o, path_[k + 1] - path_[k]);
  v = std::min(v, std::sqrt(a2 * std::max(0.0, total - s)));
  const double horizon =
      o.cruise_speed_in_meters_per_second * o.cruise_speed_in_meters_per_second / a2;
  for (std::size_t c = k + 1; c + 1 < path_.size(); ++c) {
    const double ahead = cumulative_[c] - s;
    if (ahead > horizon) break;
    const Eigen::Vector3d in = path_[c] - path_[c - 1];
    const Eigen::Vector3d out = path_[c + 1] - path_[c];
    double v_corner = std::min(SegmentLimit(o, in), SegmentLimit(o, out));
    if (in.norm() > 1e-9 && out.norm() > 1e-9) {
      const double cos_theta = std::clamp(in.normalized().dot(out.normalized()), -1.0, 1.0);
      // 2 sin(theta / 2) = sqrt(2 (1 - cos theta)).
      const double jump = std::sqrt(2.0 * (1.0 - cos_theta));
      if (jump > 1e-9) {
        v_corner = std::min(v_corner, o.corner_velocity_change_in_meters_per_second / jump);
      }
    }
    v = std::min(v, std::sqrt(v_corner * v_corner + a2 * std::max(0.0, ahead)));
  }
  return v;
}

double PathFollower::ViewSpeedLimit(double vehicle_yaw, const Eigen::Vector3d& tangent) const {
  const PathFollowerOptions& o = options_;
  const double horizontal = std::hypot(tangent.x(), tangent.y());
  // A vertical segment, or a nose that does not follow the path: nothing to look along.
  if (!o.face_direction_of_travel || horizontal < 0.1 * tangent.norm()) {
    return o.cruise_speed_in_meters_per_second;
  }
  const double off = std::abs(WrapAngle(std::atan2(tangent.y(), tangent.x()) - vehicle_yaw));
  const double seen = std::clamp(1.0 - off / o.view_half_angle_in_radians, 0.0, 1.0);
  const double blind =
      std::min(o.blind_speed_in_meters_per_second, o.cruise_speed_in_meters_per_second);
  return blind + (o.cruise_speed_in_meters_per_second - blind) * seen;
}

Setpoint PathFollower::UpdateCorridor(const VehicleState& state, double dt, Setpoint sp) {
  const PathFollowerOptions& o = options_;
  double distance = 0.0;
  Project(state.position_in_meters, &distance);
  const double total = PathLength();
  if (!reference_placed_) {
    // A new path: the reference keeps its lead, and its speed as far as the turn from its last
    // direction onto the new path allows (a corner at the start).
    reference_s_ = std::min(total, progress_ + std::min(reference_lead_, o.max_lead_in_meters));
    reference_placed_ = true;
    const Eigen::Vector3d t = TangentAt(reference_s_);
    if (reference_direction_.squaredNorm() > 0.0 && t.squaredNorm() > 0.0) {
      const double cos_theta = std::clamp(reference_direction_.dot(t), -1.0, 1.0);
      const double jump = std::sqrt(2.0 * (1.0 - cos_theta));
      if (jump > 1e-9) {
        reference_speed_ =
            std::min(reference_speed_, o.corner_velocity_change_in_meters_per_second / jump);
      }
    }
  }
  reference_s_ = std::max(reference_s_, progress_);
  const double a = o.braking_acceleration_in_meters_per_second2;
  double v = std::min(CorridorSpeedLimit(reference_s_), reference_speed_ + a * dt);
  // Do not outrun the camera: brake (at most at a) towards the speed the heading allows.
  v = std::min(
      v, std::max(ViewSpeedLimit(state.Yaw(), TangentAt(reference_s_)), reference_speed_ - a * dt));
  // Let the vehicle catch up when it lags.
  if (reference_s_ - progress_ > o.max_lead_in_meters) {
    v = std::min(v, std::max(0.0, reference_speed_ - a * dt));
  }
  const double along = (v - reference_speed_) / dt;  // the reference's tangential acceleration
  reference_speed_ = v;
  reference_s_ = std::min(total, reference_s_ + v * dt);
  const Eigen::Vector3d tangent = TangentAt(reference_s_);
  if (v > 0.0) reference_direction_ = tangent;
  carrot_ = PointAt(reference_s_);
  sp.position_in_meters = carrot_;
  sp.velocity_only = false;
  if (reference_s_ >= total) {
    reference_speed_ = 0.0;
    sp.velocity_in_meters_per_second.setZero();
  } else {
    sp.velocity_in_meters_per_second = v * tangent;
    sp.acceleration_in_meters_per_second2 = along * tangent;
  }
  TurnTowards(tangent, dt);
  sp.yaw_in_radians = yaw_;
  return sp;
}

}  // namespace riskplan::sim
