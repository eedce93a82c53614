// The corridor follower where missions crashed: a path that turns a corner into space the camera
// has not seen. The camera looks along the nose and the nose turns at a limited rate, so after a
// 90 degree corner the vehicle flies towards unseen space for about a second. In the strategies
// experiment (2d and 3d, default world) a wall across the new segment was then observed about
// 1 m ahead while the vehicle flew at 1.5 m/s, the path was replanned back the way it came,
// starting where the vehicle was, and the vehicle could not stop within the 0.5 m left: it came
// within 10 cm of the wall (the crash rule) 0.5-0.6 m off its new path.
//
// Here the same geometry is flown against a real house: the path turns into it (the planner took
// the unseen house for free space), the wall straight ahead counts as observed at the first camera
// frame (10 Hz) in which the line of travel lies inside the camera's field of view, and the path
// is then replaced by one back the way it came, starting at the vehicle's position. The vehicle
// must stay within the corridor (0.2 m of its current path), never trigger the crash rule, and
// arrive.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "riskplan/sim/collision_scene.h"
#include "riskplan/sim/controller.h"
#include "riskplan/sim/quadrotor.h"
#include "riskplan/sim/sensors.h"

namespace riskplan::sim {
namespace {

constexpr double kDt = 1.0 / 240.0;
constexpr int kStepsPerFrame = 24;  // 10 Hz camera

struct Outcome {
  bool replaced = false;
  double speed_when_replaced = 0.0;
  double worst_cross_track = 0.0;
  double closest_hull = std::numeric_limits<double>::infinity();
  bool crashed = false;
  bool arrived = false;
};

// Flies `path` in a scene of one house (x 4..12, y 26..34, 6 m tall; the default world's house
// #3); when the wall ahead comes into view, replaces the path by `back`, prefixed with the
// vehicle's position.
Outcome FlyIntoUnseenCorner(const std::vector<Eigen::Vector3d>& path,
                            const std::vector<Eigen::Vector3d>& back, double seconds) {
  Obstacles obstacles;
  obstacles.bounds_min_in_meters = {0, 0, 0};
  obstacles.bounds_max_in_meters = {80, 80, 25};
  BoxObstacle house;
  house.center_in_meters = {8, 30, 3};
  house.size_in_meters = {8, 8, 6};
  house.name = "house";
  obstacles.boxes.push_back(house);
  std::string error;
  std::unique_ptr<CollisionScene> scene = CollisionScene::Create(obstacles, {}, &error);
  EXPECT_NE(scene, nullptr) << error;
  const QuadrotorOptions vehicle = QuadrotorOptions::Iris();
  const Eigen::Vector3d first = path[1] - path[0];
  Quadrotor quad(scene.get(), vehicle, {}, path.front(), std::atan2(first.y(), first.x()));
  CascadedController controller(ControllerOptions{}, vehicle);
  PathFollower follower{PathFollowerOptions{}};
  follower.SetPath(path);
  const double half_fov = 0.5 * DepthCameraOptions{}.horizontal_fov_in_radians;
  // The direction of the segment that runs into the house.
  const Eigen::Vector3d into = (path[2] - path[1]).normalized();
  const double into_yaw = std::atan2(into.y(), into.x());

  Outcome out;
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < steps; ++i) {
    const VehicleState& s = quad.state();
    if (!out.replaced && i % kStepsPerFrame == 0 && follower.progress_in_meters() > 0.0 &&
        (s.position_in_meters - path[1]).dot(into) > 0.0 &&
        std::abs(WrapAngle(s.Yaw() - into_yaw)) < half_fov) {
      out.replaced = true;
      out.speed_when_replaced = s.velocity_in_meters_per_second.norm();
      std::vector<Eigen::Vector3d> replan{s.position_in_meters};
      replan.insert(replan.end(), back.begin(), back.end());
      follower.SetPath(replan);
    }
    quad.SetThrustCommands(controller.Update(s, follower.Update(s, kDt), kDt));
    quad.Step(kDt);
    const Eigen::Vector3d& p = quad.state().position_in_meters;
    out.worst_cross_track = std::max(out.worst_cross_track, follower.CrossTrackDistance(p));
    const double hull = HullDistanceInMeters(*scene, p, vehicle.body_radius_in_meters);
    out.closest_hull = std::min(out.closest_hull, hull);
    if (CheckCrash(DistanceSensorOptions{}, hull, quad.InContact()) != CrashCause::kNone) {
      out.crashed = true;
      break;
    }
  }
  out.arrived = (quad.state().position_in_meters - back.back()).norm() < 0.3;
  return out;
}

// South along a street 1.5 m from the house's west wall, then east into the house (cell centres
// of a 1 m grid, as the 2d strategy planned it in the experiment), then back out and south.
TEST(CorridorFollower, StopsInsideTheCorridorWhenAWallAppearsAfterACorner) {
  using V = Eigen::Vector3d;
  const Outcome o = FlyIntoUnseenCorner(
      {V(2.5, 40.5, 2.5), V(2.5, 32.5, 2.5), V(5.5, 32.5, 2.5), V(10.5, 27.5, 2.5)},
      {V(1.5, 32.5, 2.5), V(2.5, 31.5, 2.5), V(2.5, 20.5, 2.5)}, 40.0);
  ASSERT_TRUE(o.replaced) << "the wall never came into view; closest hull distance "
                          << o.closest_hull << " m";
  EXPECT_FALSE(o.crashed) << "closest hull distance " << o.closest_hull << " m";
  EXPECT_LT(o.worst_cross_track, 0.2)
      << "speed when the wall came into view " << o.speed_when_replaced << " m/s";
  EXPECT_TRUE(o.arrived);
}

// The same after a 45 degree turn into the house (north-east along its north face is impossible,
// so: south, then south-east into the west wall).
TEST(CorridorFollower, StopsInsideTheCorridorWhenAWallAppearsAfterAFortyFiveDegreeTurn) {
  using V = Eigen::Vector3d;
  const Outcome o = FlyIntoUnseenCorner(
      {V(2.5, 40.5, 2.5), V(2.5, 33.5, 2.5), V(4.5, 31.5, 2.5), V(9.5, 26.5, 2.5)},
      {V(1.5, 33.5, 2.5), V(1.5, 20.5, 2.5)}, 40.0);
  ASSERT_TRUE(o.replaced) << "the wall never came into view; closest hull distance "
                          << o.closest_hull << " m";
  EXPECT_FALSE(o.crashed) << "closest hull distance " << o.closest_hull << " m";
  EXPECT_LT(o.worst_cross_track, 0.2)
      << "speed when the wall came into view " << o.speed_when_replaced << " m/s";
  EXPECT_TRUE(o.arrived);
}

// A path replaced at every camera frame while the vehicle rounds a 90 degree corner (as the
// incremental planners do), each new one from the vehicle's position through the waypoints not yet
// passed: the vehicle keeps within the corridor (0.2 m of the current path) and arrives.
TEST(CorridorFollower, StaysInsideTheCorridorWhenThePathIsReplacedMidCorner) {
  using V = Eigen::Vector3d;
  const std::vector<V> path = {V(0.5, 0.5, 2.5), V(10.5, 0.5, 2.5), V(10.5, 10.5, 2.5)};
  Obstacles empty;
  empty.bounds_min_in_meters = {-100, -100, 0};
  empty.bounds_max_in_meters = {100, 100, 50};
  std::string error;
  std::unique_ptr<CollisionScene> scene = CollisionScene::Create(empty, {}, &error);
  ASSERT_NE(scene, nullptr) << error;
  const QuadrotorOptions vehicle = QuadrotorOptions::Iris();
  Quadrotor quad(scene.get(), vehicle, {}, path.front(), 0.0);
  CascadedController controller(ControllerOptions{}, vehicle);
  PathFollower follower{PathFollowerOptions{}};
  follower.SetPath(path);
  double worst = 0.0;
  int replaced_near_corner = 0;
  bool arrived = false;
  for (int i = 0; i < static_cast<int>(30.0 / kDt); ++i) {
    const VehicleState& s = quad.state();
    const Eigen::Vector3d& p = s.position_in_meters;
    if (i > 0 && i % kStepsPerFrame == 0 && (p - path.back()).norm() > 0.5) {
      std::vector<V> replan{p};
      if (p.y() - path[1].y() < 0.3) replan.push_back(path[1]);  // not yet round it
      replan.push_back(path.back());
      replaced_near_corner += (p - path[1]).norm() < 1.0;
      follower.SetPath(replan);
    }
    quad.SetThrustCommands(controller.Update(s, follower.Update(s, kDt), kDt));
    quad.Step(kDt);
    worst = std::max(worst, follower.CrossTrackDistance(quad.state().position_in_meters));
    arrived = arrived || (quad.state().position_in_meters - path.back()).norm() < 0.3;
  }
  EXPECT_GT(replaced_near_corner, 0);
  EXPECT_LT(worst, 0.2);
  EXPECT_TRUE(arrived);
}

}  // namespace
}  // namespace riskplan::sim
