#include "riskplan/sim/quadrotor.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "riskplan/core/option_checks.h"
#include "riskplan/sim/collision_scene.h"

namespace riskplan::sim {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}
Eigen::Vector3d FromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

double VehicleState::Yaw() const {
  const Eigen::Vector3d x = orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

QuadrotorOptions QuadrotorOptions::Iris() { return QuadrotorOptions{}; }

QuadrotorOptions QuadrotorOptions::Crazyflie() {
  QuadrotorOptions o;
  o.preset = "crazyflie";
  o.mass_in_kg = 0.027;
  o.inertia_in_kg_m2 = {1.4e-5, 1.4e-5, 2.17e-5};
  const double a = 0.0397 / std::numbers::sqrt2;  // arm along the diagonals (X layout)
  o.rotor_positions_in_meters = {{{a, -a}, {-a, a}, {a, a}, {-a, -a}}};
  o.rotor_spin = {{+1, +1, -1, -1}};
  // 3.16e-10 N/rpm^2 * (60 / 2 pi)^2 (rpm per rad/s, squared).
  o.thrust_coefficient_in_newton_second2 = 3.16e-10 * std::pow(60.0 / (2.0 * std::numbers::pi), 2);
  o.torque_coefficient_in_meters = 7.94e-12 / 3.16e-10;
  // Thrust-to-weight 2.25: w_max = sqrt(2.25 m g / 4 / k_f).
  o.max_rotor_speed_in_radians_per_second =
      std::sqrt(2.25 * o.mass_in_kg * 9.80665 / 4.0 / o.thrust_coefficient_in_newton_second2);
  o.motor_time_constant_up_in_seconds = 0.015;
  o.motor_time_constant_down_in_seconds = 0.015;
  o.rotor_radius_in_meters = 0.0231;
  o.linear_drag_in_newton_second_per_meter = 0.01;
  o.body_radius_in_meters = 0.065;
  o.power_efficiency = 0.5;
  return o;
}

bool QuadrotorOptions::FromPresetName(const std::string& name, QuadrotorOptions* out,
                                      std::string* error) {
  if (name == "iris") {
    *out = Iris();
    return true;
  }
  if (name == "crazyflie") {
    *out = Crazyflie();
    return true;
  }
  if (error) *error = "unknown vehicle preset '" + name + "' (valid: iris, crazyflie)";
  return false;
}

Eigen::Matrix4d QuadrotorOptions::AllocationMatrix() const {
  Eigen::Matrix4d a;
  for (int i = 0; i < 4; ++i) {
    a(0, i) = 1.0;
    a(1, i) = rotor_positions_in_meters[i].y();
    a(2, i) = -rotor_positions_in_meters[i].x();
    a(3, i) = -rotor_spin[i] * torque_coefficient_in_meters;
  }
  return a;
}

double QuadrotorOptions::ElectricalPowerInWatts(const std::array<double, 4>& thrust) const {
  const double area = std::numbers::pi * rotor_radius_in_meters * rotor_radius_in_meters;
  const double denom = std::sqrt(2.0 * air_density_in_kg_per_m3 * area) * power_efficiency;
  double p = 0.0;
  for (double t : thrust) p += std::pow(std::max(t, 0.0), 1.5);
  return p / denom;
}

bool QuadrotorOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  RequirePositive(msg, "mass_in_kg", mass_in_kg);
  for (int k = 0; k < 3; ++k) RequirePositive(msg, "inertia_in_kg_m2", inertia_in_kg_m2[k]);
  RequirePositive(msg, "thrust_coefficient_in_newton_second2",
                  thrust_coefficient_in_newton_second2);
  RequirePositive(msg, "torque_coefficient_in_meters", torque_coefficient_in_meters);
  RequirePositive(msg, "max_rotor_speed_in_radians_per_second",
                  max_rotor_speed_in_radians_per_second);
  RequirePositive(msg, "motor_time_constant_up_in_seconds", motor_time_constant_up_in_seconds);
  RequirePositive(msg, "motor_time_constant_down_in_seconds", motor_time_constant_down_in_seconds);
  RequirePositive(msg, "rotor_radius_in_meters", rotor_radius_in_meters);
  RequirePositive(msg, "body_radius_in_meters", body_radius_in_meters);
  RequirePositive(msg, "air_density_in_kg_per_m3", air_density_in_kg_per_m3);
  if (msg.str().empty() && !(power_efficiency > 0.0 && power_efficiency <= 1.0)) {
    msg << "power_efficiency = " << power_efficiency << " must be in (0, 1]";
  }
  RequireNonNegative(msg, "linear_drag_in_newton_second_per_meter",
                     linear_drag_in_newton_second_per_meter);
  for (int i = 0; i < 4 && msg.str().empty(); ++i) {
    if (rotor_spin[i] != 1 && rotor_spin[i] != -1) {
      msg << "rotor_spin[" << i << "] = " << rotor_spin[i] << " must be +1 or -1";
    }
  }
  if (msg.str().empty() && 4.0 * MaxThrustPerRotorInNewtons() <= mass_in_kg * 9.80665) {
    msg << "max_rotor_speed_in_radians_per_second = " << max_rotor_speed_in_radians_per_second
        << " gives a total thrust of " << 4.0 * MaxThrustPerRotorInNewtons()
        << " N, not above the weight " << mass_in_kg * 9.80665 << " N";
  }
  if (msg.str().empty() && std::abs(AllocationMatrix().determinant()) < 1e-12) {
    msg << "rotor_positions_in_meters / rotor_spin: the allocation matrix is singular (the "
           "rotors cannot produce independent roll, pitch and yaw torques)";
  }
  return FinishOptionChecks(msg, error);
}

bool WindOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!mean_in_meters_per_second.allFinite()) {
    msg << "mean_in_meters_per_second must be finite";
  } else if (!(mean_in_meters_per_second.norm() <= kMaxWindInMetersPerSecond)) {
    msg << "mean_in_meters_per_second = (" << mean_in_meters_per_second.x() << ", "
        << mean_in_meters_per_second.y() << ", " << mean_in_meters_per_second.z() << "): speed "
        << mean_in_meters_per_second.norm() << " m/s exceeds the bound of "
        << kMaxWindInMetersPerSecond << " m/s";
  } else if (!(gust_sigma_in_meters_per_second >= 0.0) ||
             !(gust_sigma_in_meters_per_second <= kMaxWindInMetersPerSecond)) {
    msg << "gust_sigma_in_meters_per_second = " << gust_sigma_in_meters_per_second
        << " must be in [0, " << kMaxWindInMetersPerSecond << "]";
  } else if (!(gust_correlation_time_in_seconds > 0.0) ||
             !std::isfinite(gust_correlation_time_in_seconds)) {
    msg << "gust_correlation_time_in_seconds = " << gust_correlation_time_in_seconds
        << " must be finite and > 0";
  }
  return FinishOptionChecks(msg, error);
}

Quadrotor::Quadrotor(CollisionScene* scene, const QuadrotorOptions& options,
                     const WindOptions& wind, const Eigen::Vector3d& position, double yaw)
    : scene_(scene), options_(options), wind_options_(wind), gust_rng_(wind.seed) {
  shape_ = std::make_unique<btSphereShape>(static_cast<btScalar>(options.body_radius_in_meters));
  btTransform start;
  start.setIdentity();
  start.setOrigin(ToBt(position));
  start.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw)));
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(options.mass_in_kg), nullptr,
                                                shape_.get(), ToBt(options.inertia_in_kg_m2));
  info.m_startWorldTransform = start;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  body_ = std::make_unique<btRigidBody>(info);
  // A hovering body would fall asleep after 2 s (design.md section 5).
  body_->setActivationState(DISABLE_DEACTIVATION);
  // The gyroscopic term w x (J w) of Euler's equations, which Bullet leaves out by default.
  body_->setFlags(body_->getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
  scene_->dynamics_world()->addRigidBody(body_.get());

  // Start in equilibrium: every rotor at hover speed.
  const double hover_thrust =
      options.mass_in_kg * scene->options().gravity_in_meters_per_second2 / 4;
  const double hover_speed = std::sqrt(hover_thrust / options.thrust_coefficient_in_newton_second2);
  for (int i = 0; i < 4; ++i) {
    speed_command_[i] = hover_speed;
    state_.rotor_speed_in_radians_per_second[i] = hover_speed;
    state_.rotor_thrust_in_newtons[i] = hover_thrust;
  }
  if (wind_options_.gust_sigma_in_meters_per_second > 0.0) {
    // Start the gust process in its stationary distribution.
    for (int k = 0; k < 3; ++k)
      gust_[k] = wind_options_.gust_sigma_in_meters_per_second * gust_rng_.Normal();
  }
  ReadState();
}

Quadrotor::~Quadrotor() { scene_->dynamics_world()->removeRigidBody(body_.get()); }

void Quadrotor::SetThrustCommands(const std::array<double, 4>& thrust) {
  const double t_max = options_.MaxThrustPerRotorInNewtons();
  for (int i = 0; i < 4; ++i) {
    const double t = std::clamp(thrust[i], 0.0, t_max);
    speed_command_[i] = std::sqrt(t / options_.thrust_coefficient_in_newton_second2);
  }
}

void Quadrotor::Step(double dt) {
  // Motors: exact solution of w' = (w_cmd - w) / tau over dt.
  double total_thrust = 0.0;
  Eigen::Vector3d torque_body = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    double& w = state_.rotor_speed_in_radians_per_second[i];
    const double tau = speed_command_[i] > w ? options_.motor_time_constant_up_in_seconds
                                             : options_.motor_time_constant_down_in_seconds;
    w += (speed_command_[i] - w) * (1.0 - std::exp(-dt / tau));
    const double t = options_.thrust_coefficient_in_newton_second2 * w * w;
    state_.rotor_thrust_in_newtons[i] = t;
    total_thrust += t;
    const Eigen::Vector2d& r = options_.rotor_positions_in_meters[i];
    torque_body += Eigen::Vector3d(
        r.y() * t, -r.x() * t, -options_.rotor_spin[i] * options_.torque_coefficient_in_meters * t);
  }
  // Wind: mean + Ornstein-Uhlenbeck gusts.
  if (wind_options_.gust_sigma_in_meters_per_second > 0.0) {
    const double a = std::exp(-dt / wind_options_.gust_correlation_time_in_seconds);
    const double b = wind_options_.gust_sigma_in_meters_per_second * std::sqrt(1.0 - a * a);
    for (int k = 0; k < 3; ++k) gust_[k] = a * gust_[k] + b * gust_rng_.Normal();
  }
  state_.wind_in_meters_per_second = wind_options_.mean_in_meters_per_second + gust_;

  const Eigen::Matrix3d r = state_.orientation.toRotationMatrix();
  const Eigen::Vector3d force =
      r.col(2) * total_thrust -
      options_.linear_drag_in_newton_second_per_meter *
          (state_.velocity_in_meters_per_second - state_.wind_in_meters_per_second);
  body_->applyCentralForce(ToBt(force));
  body_->applyTorque(ToBt(r * torque_body));
  scene_->Step(dt);
  state_.time_in_seconds += dt;
  ReadState();
}

bool Quadrotor::InContact() const { return scene_->InContact(body_.get()); }

void Quadrotor::ReadState() {
  const btTransform& t = body_->getCenterOfMassTransform();
  state_.position_in_meters = FromBt(t.getOrigin());
  const btQuaternion q = t.getRotation();
  state_.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  state_.velocity_in_meters_per_second = FromBt(body_->getLinearVelocity());
  state_.angular_velocity_in_radians_per_second =
      state_.orientation.conjugate() * FromBt(body_->getAngularVelocity());
}

}  // namespace riskplan::sim
