// Crash attribution (sim/crash_attribution.h) on scripted flights, one per class, and the rule's
// order on hand-made facts.
#include "riskplan/sim/crash_attribution.h"

#include <gtest/gtest.h>

#include <string>

#include "riskplan/flightlog/flight_log.h"
#include "riskplan/maps/world.h"
#include "riskplan/sim/mission.h"

namespace riskplan::sim {
namespace {

maps::World WorldWith(const maps::Box& box) {
  maps::World w;
  w.name = "scripted";
  w.source = "test";
  w.bounds.min = {0, 0, 0};
  w.bounds.max = {30, 30, 12};
  w.ground.present = true;
  w.boxes.push_back(box);
  return w;
}

// A wall across the whole world at x = 15 (14.6 to 15.4), from the ground to the top.
maps::Box CrossWall() {
  maps::Box b;
  b.label = "cross-wall";
  b.center = {15, 15, 6};
  b.size = {0.8, 30, 12};
  return b;
}

MissionOptions Scripted(Strategy strategy, const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal) {
  MissionOptions o;
  o.strategy = strategy;
  o.camera.width_in_pixels = 32;
  o.camera.height_in_pixels = 24;
  o.start = start;
  o.goals = {goal};
  o.goal_timeout_in_seconds = 40.0;
  return o;
}

// Flies the mission, checks the crash's class in the summary and in the log's crash record.
void ExpectCrashOfClass(const maps::World& world, const MissionOptions& o, CrashClass expected) {
  std::string error;
  auto mission = Mission::Create(world, o, &error);
  ASSERT_NE(mission, nullptr) << error;
  const std::string path = ::testing::TempDir() + "/riskplan_crash_class_" +
                           std::string(EnumToString(expected)) + ".log";
  auto log = FlightLogWriter::Open(path, &error);
  ASSERT_NE(log, nullptr) << error;
  mission->WriteLogHeader(log.get(), {});
  const MissionSummary s = mission->Run(log.get(), {});
  log.reset();
  ASSERT_EQ(s.status, MissionStatus::kCrashed) << s.FullReport();
  EXPECT_EQ(s.crash_attribution, EnumToString(expected)) << s.FullReport();
  EXPECT_EQ(s.crash_is_defect, IsDefect(expected));
  FlightLog parsed;
  ASSERT_TRUE(ReadFlightLog(path, &parsed, &error)) << error;
  ASSERT_EQ(parsed.Crashes().size(), 1u);
  EXPECT_EQ(parsed.Crashes()[0].attribution, EnumToString(expected));
}

TEST(CrashAttribution, RuleOrderPlannerThenFollowerThenObservation) {
  CrashFacts f;
  f.corridor_tolerance_in_meters = 0.2;
  f.obstacle_observed = true;
  EXPECT_EQ(AttributeCrash(f), CrashClass::kAcceptedRisk);
  f.obstacle_observed = false;
  EXPECT_EQ(AttributeCrash(f), CrashClass::kUnobserved);
  f.cross_track_in_meters = 0.21;
  EXPECT_EQ(AttributeCrash(f), CrashClass::kFollower);
  f.path_legal = false;
  EXPECT_EQ(AttributeCrash(f), CrashClass::kPlanner);
  EXPECT_TRUE(IsDefect(CrashClass::kPlanner));
  EXPECT_TRUE(IsDefect(CrashClass::kFollower));
  EXPECT_FALSE(IsDefect(CrashClass::kUnobserved));
  EXPECT_FALSE(IsDefect(CrashClass::kAcceptedRisk));
}

// (a) A camera that sees 15 cm cannot see the wall before the hull touches it.
TEST(CrashAttribution, WallNeverSeenIsUnobserved) {
  MissionOptions o = Scripted(Strategy::kPrior, {5, 15, 2.5}, {25, 15, 2.5});
  o.camera.max_range_in_meters = 0.15;
  ExpectCrashOfClass(WorldWith(CrossWall()), o, CrashClass::kUnobserved);
}

// (b) A legal path along a seen wall: 2d has no neighbourhood risk, and a 0.55 m hull on the
// cell centres beside the wall's cells comes within 5 cm of it while on the path.
TEST(CrashAttribution, LegalPathBesideASeenWallIsAcceptedRisk) {
  maps::Box wall;
  wall.label = "side-wall";
  wall.center = {15, 14.45, 6};  // y 14.0 to 14.9: inside the cells of row 14
  wall.size = {20, 0.9, 12};
  MissionOptions o = Scripted(Strategy::k2D, {2.5, 15.5, 2.5}, {27.5, 15.5, 2.5});
  o.vehicle.body_radius_in_meters = 0.55;
  o.corridor_tolerance_in_meters = 0.2;
  ExpectCrashOfClass(WorldWith(wall), o, CrashClass::kAcceptedRisk);
}

// (c) A 40 m/s wind overpowers the vehicle and pushes it off its path into a wall downwind.
TEST(CrashAttribution, BlownOffThePathIsAFollowerFailure) {
  maps::Box wall;
  wall.label = "wall";
  wall.center = {20, 15, 5};
  wall.size = {1, 30, 10};
  MissionOptions o = Scripted(Strategy::kSmooth, {15, 15, 2.5}, {5, 5, 2.5});
  o.wind.mean_in_meters_per_second = {40, 0, 0};
  ExpectCrashOfClass(WorldWith(wall), o, CrashClass::kFollower);
}

// (d) With the ceiling at 1, an obstacle's risk (1, the floor) is enterable: the distance-only
// planner routes through the seen wall, which is the planner breaking the obstacle rule.
TEST(CrashAttribution, PathThroughAKnownObstacleIsAPlannerFailure) {
  MissionOptions o = Scripted(Strategy::k2D, {5, 15, 2.5}, {25, 15, 2.5});
  o.strategy_parameters.obstacle_occupancy_threshold = 1.0;
  ExpectCrashOfClass(WorldWith(CrossWall()), o, CrashClass::kPlanner);
}

}  // namespace
}  // namespace riskplan::sim
