// Closed-loop behaviour of the quadrotor + cascaded controller + path follower in an empty scene
// (ground only): hover, a 5 m step, a straight path and a 90 degree corner. The tolerances are
// stated per test and in sim/README.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "riskplan/sim/collision_scene.h"
#include "riskplan/sim/controller.h"
#include "riskplan/sim/quadrotor.h"

namespace riskplan::sim {
namespace {

constexpr double kDt = 1.0 / 240.0;

// Distance from p to the segment [a, b].
double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

class Flight {
 public:
  explicit Flight(const QuadrotorOptions& vehicle, const Eigen::Vector3d& start,
                  const WindOptions& wind = {}) {
    Obstacles empty;
    empty.bounds_min_in_meters = {-100, -100, 0};
    empty.bounds_max_in_meters = {100, 100, 50};
    std::string error;
    scene_ = CollisionScene::Create(empty, {}, &error);
    EXPECT_NE(scene_, nullptr) << error;
    quad_ = std::make_unique<Quadrotor>(scene_.get(), vehicle, wind, start, 0.0);
    controller_ = std::make_unique<CascadedController>(ControllerOptions{}, vehicle);
  }
  // Flies `seconds` towards a fixed set-point; calls observe(state) after every step.
  template <class F>
  void Run(double seconds, const Setpoint& sp, F observe) {
    const int steps = static_cast<int>(std::lround(seconds / kDt));
    for (int i = 0; i < steps; ++i) {
      quad_->SetThrustCommands(controller_->Update(quad_->state(), sp, kDt));
      quad_->Step(kDt);
      observe(quad_->state());
    }
  }
  template <class F>
  void Follow(PathFollower* follower, double seconds, F observe) {
    const int steps = static_cast<int>(std::lround(seconds / kDt));
    for (int i = 0; i < steps; ++i) {
      const Setpoint sp = follower->Update(quad_->state(), kDt);
      quad_->SetThrustCommands(controller_->Update(quad_->state(), sp, kDt));
      quad_->Step(kDt);
      observe(quad_->state());
    }
  }
  const VehicleState& state() const { return quad_->state(); }
  bool InContact() const { return quad_->InContact(); }

 private:
  std::unique_ptr<CollisionScene> scene_;
  std::unique_ptr<Quadrotor> quad_;
  std::unique_ptr<CascadedController> controller_;
};

Setpoint HoldAt(const Eigen::Vector3d& p) {
  Setpoint sp;
  sp.position_in_meters = p;
  return sp;
}

TEST(QuadrotorOptions, PresetsAreValidAndLiftOff) {
  for (const std::string name : {"iris", "crazyflie"}) {
    QuadrotorOptions o;
    std::string error;
    ASSERT_TRUE(QuadrotorOptions::FromPresetName(name, &o, &error)) << error;
    EXPECT_TRUE(o.IsValid(&error)) << name << ": " << error;
    EXPECT_GT(4 * o.MaxThrustPerRotorInNewtons(), 1.5 * o.mass_in_kg * 9.80665) << name;
  }
  QuadrotorOptions o;
  std::string error;
  EXPECT_FALSE(QuadrotorOptions::FromPresetName("x500", &o, &error));
  EXPECT_NE(error.find("valid: iris, crazyflie"), std::string::npos) << error;
  EXPECT_NEAR(QuadrotorOptions::Iris().mass_in_kg, 1.5, 1e-12);
  EXPECT_NEAR(QuadrotorOptions::Crazyflie().mass_in_kg, 0.027, 1e-12);
}

TEST(QuadrotorOptions, InvalidFieldIsNamed) {
  QuadrotorOptions o;
  o.motor_time_constant_up_in_seconds = 0.0;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("motor_time_constant_up_in_seconds"), std::string::npos) << error;
  o = QuadrotorOptions{};
  o.max_rotor_speed_in_radians_per_second = 500;  // 4 * 5.84e-6 * 500^2 = 5.8 N < 14.7 N
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("weight"), std::string::npos) << error;
}

// Momentum theory: hover of the Iris needs T = m g / 4 per rotor and
// P = 4 T^1.5 / sqrt(2 rho pi r^2) / eta.
TEST(QuadrotorOptions, HoverPowerFollowsMomentumTheory) {
  const QuadrotorOptions o = QuadrotorOptions::Iris();
  const double t = 1.5 * 9.80665 / 4;
  const double expected =
      4 * std::pow(t, 1.5) / std::sqrt(2 * 1.225 * M_PI * 0.128 * 0.128) / 0.6;  // ~ 133 W
  EXPECT_NEAR(o.ElectricalPowerInWatts({t, t, t, t}), expected, 1e-9);
  EXPECT_GT(expected, 100.0);
  EXPECT_LT(expected, 200.0);
}

// Hover: after 5 s of settling the position stays within 5 cm of the set-point for 10 s, also
// against a 3 m/s constant wind, which pushes the vehicle off at first and needs the velocity
// integral (worst 2.5 cm for the Iris, 4 cm for the Crazyflie, measured).
TEST(CascadedController, HoverHoldsPositionWithinFiveCentimetres) {
  for (const std::string preset : {"iris", "crazyflie"}) {
    for (double wind_speed : {0.0, 3.0}) {
      QuadrotorOptions vehicle;
      ASSERT_TRUE(QuadrotorOptions::FromPresetName(preset, &vehicle, nullptr));
      WindOptions wind;
      wind.mean_in_meters_per_second = {wind_speed, 0.0, 0.0};
      const Eigen::Vector3d p0(1.0, 2.0, 3.0);
      Flight flight(vehicle, p0, wind);
      flight.Run(5.0, HoldAt(p0), [](const VehicleState&) {});
      double worst = 0.0;
      flight.Run(10.0, HoldAt(p0), [&](const VehicleState& s) {
        worst = std::max(worst, (s.position_in_meters - p0).norm());
      });
      EXPECT_LT(worst, 0.05) << preset << ", wind " << wind_speed << " m/s";
      EXPECT_FALSE(flight.InContact());
    }
  }
}

// A 5 m step in x (and one in z): overshoot <= 20 % of the step (about 2 % measured in x, none in
// z), and within 5 % of the target (0.25 m) from 8 s on.
TEST(CascadedController, FiveMetreStepSettlesWithLimitedOvershoot) {
  for (const Eigen::Vector3d& step : {Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(0, 0, 5)}) {
    const Eigen::Vector3d p0(0, 0, 3);
    const Eigen::Vector3d target = p0 + step;
    const Eigen::Vector3d axis = step.normalized();
    Flight flight(QuadrotorOptions::Iris(), p0);
    double overshoot = 0.0;
    double settled_error = 0.0;
    double t = 0.0;
    flight.Run(15.0, HoldAt(target), [&](const VehicleState& s) {
      t += kDt;
      overshoot = std::max(overshoot, (s.position_in_meters - target).dot(axis));
      if (t >= 8.0) settled_error = std::max(settled_error, (s.position_in_meters - target).norm());
    });
    EXPECT_LT(overshoot, 0.2 * 5.0) << "step " << step.transpose();
    EXPECT_LT(settled_error, 0.25) << "step " << step.transpose();
  }
}

// Straight 30 m path at 3 m/s cruise: after the first 3 m the vehicle stays within 10 cm of the
// line (about 4 cm measured), and it is within 0.3 m of the end point within length / cruise + 6 s
// (acceleration and the braking ramp; about 12.5 s measured).
TEST(PathFollower, FollowsAStraightLine) {
  const Eigen::Vector3d a(0, 0, 3), b(30, 0, 3);
  Flight flight(QuadrotorOptions::Iris(), a);
  PathFollower follower{PathFollowerOptions{}};
  follower.SetPath({a, b});
  double worst = 0.0;
  double reached_at = -1.0;
  double t = 0.0;
  flight.Follow(&follower, 20.0, [&](const VehicleState& s) {
    t += kDt;
    const Eigen::Vector3d& p = s.position_in_meters;
    if (p.x() > 3.0) worst = std::max(worst, SegmentDistance(p, a, b));
    if (reached_at < 0 && (p - b).norm() < 0.3) reached_at = t;
  });
  EXPECT_LT(worst, 0.10);
  ASSERT_GT(reached_at, 0.0);
  EXPECT_LT(reached_at, 30.0 / 3.0 + 6.0);
  EXPECT_LT((flight.state().position_in_meters - b).norm(), 0.1);
}

// A 90 degree corner (15 m, then 15 m): the vehicle never leaves the polyline by more than 0.45 m
// (pure pursuit with a 1.5 m look-ahead would cut 0.35 * 1.5 = 0.53 m at cruise speed; the corner
// speed limit keeps it to about 0.31 m), and it ends within 10 cm of the end point.
TEST(PathFollower, FollowsANinetyDegreeCorner) {
  const Eigen::Vector3d a(0, 0, 3), b(15, 0, 3), c(15, 15, 3);
  Flight flight(QuadrotorOptions::Iris(), a);
  PathFollower follower{PathFollowerOptions{}};
  follower.SetPath({a, b, c});
  double worst = 0.0;
  flight.Follow(&follower, 25.0, [&](const VehicleState& s) {
    const Eigen::Vector3d& p = s.position_in_meters;
    worst = std::max(worst, std::min(SegmentDistance(p, a, b), SegmentDistance(p, b, c)));
  });
  EXPECT_LT(worst, 0.45);
  EXPECT_LT((flight.state().position_in_meters - c).norm(), 0.1);
}

// Climb 6 m, cross 10 m, descend 6 m: the climb rate stays within 15 % of its limit (the velocity
// loop's PI overshoots it by about 13 %), the vehicle stays within 0.5 m of the path (about 0.35 m
// measured, at the corners) and arrives.
TEST(PathFollower, ClimbsAndDescends) {
  const Eigen::Vector3d a(0, 0, 2), b(0, 0, 8), c(10, 0, 8), d(10, 0, 2);
  Flight flight(QuadrotorOptions::Iris(), a);
  PathFollower follower{PathFollowerOptions{}};
  follower.SetPath({a, b, c, d});
  double max_up = 0.0;
  double worst = 0.0;
  flight.Follow(&follower, 30.0, [&](const VehicleState& s) {
    max_up = std::max(max_up, s.velocity_in_meters_per_second.z());
    const Eigen::Vector3d& p = s.position_in_meters;
    worst = std::max(worst, std::min({SegmentDistance(p, a, b), SegmentDistance(p, b, c),
                                      SegmentDistance(p, c, d)}));
  });
  EXPECT_LT(max_up, 1.15 * ControllerOptions{}.max_up_speed_in_meters_per_second);
  EXPECT_LT(worst, 0.5);
  EXPECT_LT((flight.state().position_in_meters - d).norm(), 0.1);
}

// Distance from p to a polyline.
double PolylineDistance(const std::vector<Eigen::Vector3d>& path, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    best = std::min(best, SegmentDistance(p, path[k], path[k + 1]));
  }
  return best;
}

// The largest distance from the path while following it at 3 m/s cruise, and whether it arrived.
struct Tracking {
  double worst = 0.0;
  bool arrived = false;
  double seconds = 0.0;
};
Tracking Track(const std::vector<Eigen::Vector3d>& path, const PathFollowerOptions& options,
               double seconds) {
  Flight flight(QuadrotorOptions::Iris(), path.front());
  PathFollower follower{options};
  follower.SetPath(path);
  Tracking t;
  double clock = 0.0;
  flight.Follow(&follower, seconds, [&](const VehicleState& s) {
    clock += kDt;
    t.worst = std::max(t.worst, PolylineDistance(path, s.position_in_meters));
    if (!t.arrived && (s.position_in_meters - path.back()).norm() < 0.3) {
      t.arrived = true;
      t.seconds = clock;
    }
  });
  return t;
}

// Paths as the planners make them: cell centres of a 1 m grid with 45, 90 and 135 degree turns,
// a staircase of 45 degree turns, and a climb. The corridor follower keeps within 0.2 m of the
// path everywhere (the clearance a 1 m cell leaves around the Iris's 0.3 m hull), at 3 m/s cruise.
TEST(PathFollower, CorridorModeStaysWithinTheCellClearance) {
  using V = Eigen::Vector3d;
  const std::vector<std::vector<V>> paths = {
      {V(0.5, 0.5, 2.5), V(10.5, 0.5, 2.5), V(17.5, 7.5, 2.5)},   // 45
      {V(0.5, 0.5, 2.5), V(10.5, 0.5, 2.5), V(10.5, 10.5, 2.5)},  // 90
      {V(0.5, 0.5, 2.5), V(10.5, 0.5, 2.5), V(3.5, 7.5, 2.5)},    // 135
      {V(0.5, 0.5, 2.5), V(4.5, 0.5, 2.5), V(5.5, 1.5, 2.5), V(6.5, 1.5, 2.5), V(7.5, 2.5, 2.5),
       V(8.5, 2.5, 2.5), V(12.5, 2.5, 2.5)},                                      // steps
      {V(0.5, 0.5, 2.5), V(5.5, 0.5, 2.5), V(5.5, 0.5, 6.5), V(12.5, 0.5, 6.5)},  // climb
  };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    SCOPED_TRACE("path " + std::to_string(i));
    const Tracking t = Track(paths[i], PathFollowerOptions{}, 40.0);
    EXPECT_LT(t.worst, 0.2);
    EXPECT_TRUE(t.arrived);
  }
}

// The same 90 degree corner under pure pursuit leaves the corridor: the bound above is the
// corridor mode's doing.
TEST(PathFollower, PursuitCutsTheCornerBeyondTheCellClearance) {
  using V = Eigen::Vector3d;
  PathFollowerOptions pursuit;
  pursuit.mode = FollowMode::kPursuit;
  const Tracking t =
      Track({V(0.5, 0.5, 2.5), V(10.5, 0.5, 2.5), V(10.5, 10.5, 2.5)}, pursuit, 30.0);
  EXPECT_GT(t.worst, 0.2);
}

// A mission replaces the path at every plan (10 Hz for D* Lite), each new one starting at the
// vehicle's position: the reference keeps its speed, so the vehicle neither stops nor leaves the
// corridor, and the 20 m leg takes less than twice its time at cruise speed.
TEST(PathFollower, CorridorModeKeepsItsSpeedAcrossReplacedPaths) {
  const Eigen::Vector3d a(0.5, 0.5, 2.5), b(20.5, 0.5, 2.5);
  Flight flight(QuadrotorOptions::Iris(), a);
  PathFollower follower{PathFollowerOptions{}};
  follower.SetPath({a, b});
  double worst = 0.0, clock = 0.0, arrived = -1.0;
  int step = 0;
  flight.Follow(&follower, 20.0, [&](const VehicleState& s) {
    clock += kDt;
    if (++step % 24 == 0 && (s.position_in_meters - b).norm() > 0.5) {
      follower.SetPath({s.position_in_meters, b});
    }
    worst = std::max(worst, SegmentDistance(s.position_in_meters, a, b));
    if (arrived < 0 && (s.position_in_meters - b).norm() < 0.3) arrived = clock;
  });
  EXPECT_LT(worst, 0.2);
  ASSERT_GT(arrived, 0.0);
  EXPECT_LT(arrived, 2.0 * 20.0 / 3.0);
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(-2 * M_PI + 0.1), 0.1, 1e-12);
}

}  // namespace
}  // namespace riskplan::sim
