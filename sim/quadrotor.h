// A quadrotor as one Bullet rigid body, driven by four rotors.
//
// Frames: world ENU (x east, y north, z up); body FLU (x forward, y left, z up), origin at the
// centre of mass; `orientation` rotates body vectors into the world frame.
//
// Rotor i sits at (x_i, y_i, 0) in the body frame, spins with angular speed w_i (rad/s) about
// +z_body if spin_i = +1 (counter-clockwise seen from above) or -z_body if spin_i = -1, and gives
//   thrust           T_i = k_f w_i^2                      along +z_body           (N)
//   reaction torque  Q_i = -spin_i k_q T_i                about z_body            (N m)
// (the air's drag torque on a rotor opposes its spin and acts on the airframe through the motor),
// so the body-frame wrench is
//   F_b = (0, 0, sum T_i),   tau_b = (sum y_i T_i, -sum x_i T_i, -sum spin_i k_q T_i).
// Motors follow their speed commands with first-order lag, w' = (w_cmd - w) / tau (separate time
// constants up and down; integrated exactly over a step). Aerodynamic drag is linear in the
// airspeed, F_drag = -c (v - v_wind), in the world frame. Wind = a constant mean plus gusts, an
// Ornstein-Uhlenbeck process per axis (standard deviation sigma, correlation time tau_g),
// discretised exactly:  g <- g e^{-dt/tau_g} + sigma sqrt(1 - e^{-2 dt/tau_g}) N(0, 1), seeded.
// Gravity comes from the scene's dynamics world.
//
// Electrical power (momentum theory, hover/axial-climb ideal induced power): a rotor of disc area
// A = pi r^2 producing thrust T in air of density rho needs P_ideal = T^{3/2} / sqrt(2 rho A);
// the electrical power is P = sum_i P_ideal(T_i) / eta with eta the product of the rotor's figure
// of merit and the motor + ESC efficiency. Profile power and forward-flight induced-power savings
// are not modelled, so this is the hover-equivalent power: good for comparing paths, biased high
// in fast forward flight.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>

#include "riskplan/sim/random.h"

class btRigidBody;
class btCollisionShape;

namespace riskplan::sim {

class CollisionScene;

struct QuadrotorOptions {
  std::string preset = "iris";  // the name it was made from, for logs
  double mass_in_kg = 1.5;
  // Principal moments of inertia about body x, y, z (kg m^2).
  Eigen::Vector3d inertia_in_kg_m2{0.029125, 0.029125, 0.055225};
  // Rotor hub positions in the body frame (x forward, y left), metres.
  std::array<Eigen::Vector2d, 4> rotor_positions_in_meters{
      {{0.13, -0.22}, {-0.13, 0.20}, {0.13, 0.22}, {-0.13, -0.20}}};
  // +1: spins counter-clockwise seen from above (about +z_body); -1: clockwise.
  std::array<int, 4> rotor_spin{{+1, +1, -1, -1}};
  // k_f of T = k_f w^2, N / (rad/s)^2.
  double thrust_coefficient_in_newton_second2 = 5.84e-6;
  // k_q of Q = k_q T (the reaction torque per newton of thrust), metres.
  double torque_coefficient_in_meters = 0.06;
  double max_rotor_speed_in_radians_per_second = 1100.0;
  double motor_time_constant_up_in_seconds = 0.0125;
  double motor_time_constant_down_in_seconds = 0.025;
  double rotor_radius_in_meters = 0.128;
  // c of F_drag = -c (v - v_wind), N s / m.
  double linear_drag_in_newton_second_per_meter = 0.35;
  // Radius of the collision sphere; the distance sensor measures from this hull.
  double body_radius_in_meters = 0.3;
  // eta of the power model (figure of merit x motor/ESC efficiency), in (0, 1].
  double power_efficiency = 0.6;
  double air_density_in_kg_per_m3 = 1.225;

  // PX4's simulated 3DR Iris (sitl_gazebo iris.sdf: mass, inertia, rotor layout, motor constant
  // 5.84e-6, moment constant 0.06, 1100 rad/s, time constants 12.5 / 25 ms, 10" props); the drag
  // coefficient and collision radius are estimates for an Iris-class airframe.
  static QuadrotorOptions Iris();
  // A Crazyflie 2.x-class micro quadrotor: 27 g, inertia 1.4e-5 / 1.4e-5 / 2.17e-5 kg m^2,
  // 39.7 mm arms in X, k_f 3.16e-10 N/rpm^2 (2.88e-8 N s^2), k_q/k_f 0.0251 m, thrust-to-weight
  // 2.25, 23.1 mm prop radius (published system-identification figures).
  static QuadrotorOptions Crazyflie();
  // "iris", "crazyflie"; otherwise false with the valid names in *error.
  static bool FromPresetName(const std::string& name, QuadrotorOptions* out, std::string* error);

  double MaxThrustPerRotorInNewtons() const {
    return thrust_coefficient_in_newton_second2 * max_rotor_speed_in_radians_per_second *
           max_rotor_speed_in_radians_per_second;
  }
  // The rotor mixer's matrix: [collective thrust, tau_x, tau_y, tau_z] = A [T_0 .. T_3].
  Eigen::Matrix4d AllocationMatrix() const;
  // Electrical power (W) for the given rotor thrusts (N), per the file comment.
  double ElectricalPowerInWatts(const std::array<double, 4>& thrust_in_newtons) const;

  // Names the offending field. Also requires thrust-to-weight > 1 and an invertible allocation.
  bool IsValid(std::string* error) const;
};

// The strongest mean wind (and gust standard deviation) a flight accepts, m/s: a hurricane's
// 33 m/s with a margin. Beyond it no multirotor holds a position, and the vehicle only drifts out
// of the world.
inline constexpr double kMaxWindInMetersPerSecond = 50.0;

struct WindOptions {
  Eigen::Vector3d mean_in_meters_per_second = Eigen::Vector3d::Zero();  // world ENU
  // Standard deviation of the gust per axis; 0 disables gusts.
  double gust_sigma_in_meters_per_second = 0.0;
  double gust_correlation_time_in_seconds = 2.0;
  std::uint64_t seed = 1;

  bool IsValid(std::string* error) const;
};

struct VehicleState {
  double time_in_seconds = 0.0;
  Eigen::Vector3d position_in_meters = Eigen::Vector3d::Zero();             // world ENU
  Eigen::Vector3d velocity_in_meters_per_second = Eigen::Vector3d::Zero();  // world ENU
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();          // body FLU -> world ENU
  Eigen::Vector3d angular_velocity_in_radians_per_second = Eigen::Vector3d::Zero();  // body FLU
  std::array<double, 4> rotor_speed_in_radians_per_second{};
  std::array<double, 4> rotor_thrust_in_newtons{};
  Eigen::Vector3d wind_in_meters_per_second = Eigen::Vector3d::Zero();  // world ENU

  double Yaw() const;  // heading of body x in the world xy plane, radians, from +x towards +y
};

class Quadrotor {
 public:
  // Adds the body to scene's dynamics world, hovering (rotors at hover speed) at `position` with
  // heading `yaw_in_radians`. The scene must outlive the quadrotor; one vehicle per scene (Step
  // advances the scene's world). Options must be valid (IsValid).
  Quadrotor(CollisionScene* scene, const QuadrotorOptions& options, const WindOptions& wind,
            const Eigen::Vector3d& position_in_meters, double yaw_in_radians);
  ~Quadrotor();
  Quadrotor(const Quadrotor&) = delete;
  Quadrotor& operator=(const Quadrotor&) = delete;

  const QuadrotorOptions& options() const { return options_; }
  // Desired thrust per rotor (N), clamped to [0, max]; becomes a speed command w = sqrt(T / k_f).
  void SetThrustCommands(const std::array<double, 4>& thrust_in_newtons);
  // One physics step: motor lag, wind, forces and torques, then the scene's fixed Bullet step.
  void Step(double dt_in_seconds);
  const VehicleState& state() const { return state_; }
  // Whether the body touched an obstacle or the ground in the last step.
  bool InContact() const;
  double ElectricalPowerInWatts() const {
    return options_.ElectricalPowerInWatts(state_.rotor_thrust_in_newtons);
  }

 private:
  void ReadState();

  CollisionScene* scene_;
  QuadrotorOptions options_;
  WindOptions wind_options_;
  Rng gust_rng_;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  std::array<double, 4> speed_command_{};
  VehicleState state_;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace riskplan::sim
