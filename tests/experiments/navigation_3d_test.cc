// The 3-D unknown-terrain navigation (navigation/navigation_3d.h) on small hand-made worlds:
// every replan of every planner against a fresh A* on the agent's current map (the --verify
// machinery) and against the driver's A* from scratch, the agent's route against the ground truth,
// endpoint errors, and determinism under a seed.
#include "riskplan/navigation/navigation_3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace riskplan::experiments {
namespace {

// 16.4 x 16 x 8 m with the ground at 0: the last column of 1 m cells (centre x = 16.5) lies
// outside the bounds, so it is unknown in the truth.
maps::World SmallWorld(double wall_length_in_meters) {
  maps::World w;
  w.name = "small";
  w.source = "<test>";
  w.bounds = {{0, 0, 0}, {16.4, 16, 8}};
  w.ground = {true, 0.0};
  maps::Box wall;
  wall.label = "wall";
  wall.center = {8.0, 0.5 * wall_length_in_meters, 4.0};
  wall.size = {1.0, wall_length_in_meters, 8.0};
  w.boxes.push_back(wall);
  return w;
}

Navigation3DOptions SmallOptions() {
  Navigation3DOptions o;
  o.planners = {PlannerKind::kAStar,          PlannerKind::kDStarLite,
                PlannerKind::kBackwardAStar,  PlannerKind::kAdaptiveAStar,
                PlannerKind::kMultipathAStar, PlannerKind::kStaged,
                PlannerKind::kAraStar,        PlannerKind::kAnytimeDStar};
  o.strategy.max_altitude_in_meters = 5.0;  // layers 0-4
  o.camera.width_in_pixels = 12;
  o.camera.height_in_pixels = 8;
  o.camera.max_range_in_meters = 6.0;
  o.verify = true;
  o.max_moves = 300;
  return o;
}

bool IsExact(PlannerKind p) {
  return p != PlannerKind::kAraStar && p != PlannerKind::kAnytimeDStar;
}

TEST(Navigation3D, EveryReplanOfEveryPlannerMatchesAFreshSearchAndTheAgentReachesTheGoal) {
  const Navigation3DOptions o = SmallOptions();
  std::string error;
  const auto world = NavigationWorld::Create(SmallWorld(12.0), o, &error);
  ASSERT_NE(world, nullptr) << error;
  const Problem3D p{{3, 3, 2}, {13, 3, 2}};
  ASSERT_TRUE(world->CheckEndpoint(p.start, "start", &error)) << error;
  ASSERT_TRUE(world->CheckEndpoint(p.goal, "goal", &error)) << error;
  const Navigation3DResult r = RunNavigation3D(*world, p, o, 7);
  ASSERT_EQ(r.planners.size(), o.planners.size());
  const PlannerTrack& driver = r.planners[0];
  EXPECT_EQ(driver.outcome, NavigationOutcome::kReachedGoal) << driver.message;
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_EQ(r.trajectory.back().first, p.goal);
  // The wall (cells x 7-8, y 0-11, every layer of the grid) forces a detour north of y = 11.
  int max_y = 0;
  const GridGeometry& g = world->grid();
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const Cell& c = r.trajectory[i].first;
    max_y = std::max(max_y, c.y);
    EXPECT_LE(world->true_risk().grid().Occupancy(g.Id(c)), 0.5f) << "entered an obstacle";
    if (i > 0) {
      const Cell& b = r.trajectory[i - 1].first;
      EXPECT_LE(std::abs(c.x - b.x) + std::abs(c.y - b.y) + std::abs(c.z - b.z), 2);
    }
  }
  EXPECT_GE(max_y, 12);
  EXPECT_GT(driver.moves, 10);
  std::int64_t changed_after_start = 0;
  for (const PlannerTrack& t : r.planners) {
    SCOPED_TRACE(std::string(EnumToString(t.planner)));
    EXPECT_EQ(t.mismatches, 0);
    ASSERT_EQ(t.replans.size(), driver.replans.size());  // shared belief: the same replans
    for (std::size_t k = 0; k < t.replans.size(); ++k) {
      const ReplanSample& s = t.replans[k];
      const double base = driver.replans[k].cost;
      ASSERT_EQ(s.status, SearchStatus::kSolved) << "replan " << k;
      if (IsExact(t.planner)) {
        EXPECT_NEAR(s.cost, base, 1e-9 * std::max(1.0, base)) << "replan " << k;
      } else {  // the schedule's last weight is 1: exact at the end of every Solve
        EXPECT_GE(s.cost, base - 1e-9 * base) << "replan " << k;
        EXPECT_LE(s.cost, o.anytime.weight_schedule.front() * base + 1e-9 * base);
      }
      if (k > 0) changed_after_start += s.changed_cells;
    }
  }
  EXPECT_GT(changed_after_start, 0);  // the map did change along the way
  // D* Lite repairs: after its first search it expands far less than A* from scratch in total.
  std::int64_t astar = 0, dstar = 0;
  for (std::size_t k = 1; k < driver.replans.size(); ++k) {
    astar += r.planners[0].replans[k].expansions;
    dstar += r.planners[1].replans[k].expansions;
  }
  EXPECT_LT(dstar, astar);
}

TEST(Navigation3D, OwnAgentsEachReachTheGoalWithoutMismatches) {
  Navigation3DOptions o = SmallOptions();
  o.planners = {PlannerKind::kDStarLite, PlannerKind::kAnytimeDStar};
  o.own_agents = true;
  std::string error;
  const auto world = NavigationWorld::Create(SmallWorld(12.0), o, &error);
  ASSERT_NE(world, nullptr) << error;
  const Navigation3DResult r = RunNavigation3D(*world, {{3, 3, 2}, {13, 3, 2}}, o, 3);
  ASSERT_EQ(r.planners.size(), 2u);
  for (const PlannerTrack& t : r.planners) {
    EXPECT_EQ(t.outcome, NavigationOutcome::kReachedGoal) << t.message;
    EXPECT_EQ(t.mismatches, 0);
    EXPECT_EQ(t.moves + 1, static_cast<std::int64_t>(t.replans.size()));
  }
}

TEST(Navigation3D, SameSeedGivesTheSameRun) {
  Navigation3DOptions o = SmallOptions();
  o.planners = {PlannerKind::kAStar, PlannerKind::kDStarLite};
  o.verify = false;
  std::string error;
  const auto world = NavigationWorld::Create(SmallWorld(12.0), o, &error);
  ASSERT_NE(world, nullptr) << error;
  const Problem3D p{{3, 3, 2}, {13, 3, 2}};
  const Navigation3DResult a = RunNavigation3D(*world, p, o, 11);
  const Navigation3DResult b = RunNavigation3D(*world, p, o, 11);
  ASSERT_EQ(a.trajectory, b.trajectory);
  for (std::size_t i = 0; i < a.planners.size(); ++i) {
    ASSERT_EQ(a.planners[i].replans.size(), b.planners[i].replans.size());
    for (std::size_t k = 0; k < a.planners[i].replans.size(); ++k) {
      EXPECT_EQ(a.planners[i].replans[k].cost, b.planners[i].replans[k].cost);
      EXPECT_EQ(a.planners[i].replans[k].expansions, b.planners[i].replans[k].expansions);
      EXPECT_EQ(a.planners[i].replans[k].changed_cells, b.planners[i].replans[k].changed_cells);
    }
  }
}

TEST(Navigation3D, AWallAcrossTheWorldIsProvenUnreachable) {
  Navigation3DOptions o = SmallOptions();
  o.planners = {PlannerKind::kAStar, PlannerKind::kDStarLite};
  std::string error;
  const auto world = NavigationWorld::Create(SmallWorld(16.0), o, &error);
  ASSERT_NE(world, nullptr) << error;
  const Problem3D p{{3, 3, 2}, {13, 3, 2}};
  EXPECT_FALSE(world->CheckReachable(p, &error));
  EXPECT_NE(error.find("cannot be reached"), std::string::npos) << error;
  const Navigation3DResult r = RunNavigation3D(*world, p, o, 5);
  for (const PlannerTrack& t : r.planners) {
    EXPECT_EQ(t.outcome, NavigationOutcome::kUnreachable) << t.message;
    EXPECT_EQ(t.mismatches, 0);
    EXPECT_EQ(t.replans.back().status, SearchStatus::kNoPath);
  }
}

TEST(Navigation3D, BadEndpointsAreNamed) {
  const Navigation3DOptions o = SmallOptions();
  std::string error;
  const auto world = NavigationWorld::Create(SmallWorld(12.0), o, &error);
  ASSERT_NE(world, nullptr) << error;
  EXPECT_FALSE(world->CheckEndpoint({-1, 3, 2}, "start", &error));
  EXPECT_NE(error.find("start (-1, 3, 2): outside the planning grid"), std::string::npos) << error;
  EXPECT_FALSE(world->CheckEndpoint({8, 3, 2}, "goal", &error));
  EXPECT_NE(error.find("goal (8, 3, 2): inside an obstacle"), std::string::npos) << error;
  EXPECT_FALSE(world->CheckEndpoint({16, 3, 2}, "goal", &error));
  EXPECT_NE(error.find("unknown in the ground truth"), std::string::npos) << error;
  EXPECT_FALSE(world->CheckEndpoint({3, 3, 5}, "start", &error));  // above the 5 layers
  EXPECT_NE(error.find("outside the planning grid"), std::string::npos) << error;
}

TEST(Navigation3D, InvalidOptionsNameTheField) {
  Navigation3DOptions o = SmallOptions();
  std::string error;
  o.camera.max_range_in_meters = std::nan("");
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_range_in_meters"), std::string::npos) << error;
  o = SmallOptions();
  o.planners.clear();
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("planners"), std::string::npos) << error;
  o = SmallOptions();
  o.octomap_resolution_in_meters = 0.3;  // does not divide the 1 m cells
  EXPECT_EQ(NavigationWorld::Create(SmallWorld(12.0), o, &error), nullptr);
  EXPECT_FALSE(error.empty());
}

TEST(Navigation3D, RandomProblemsAreValidConnectedAndSeeded) {
  const Navigation3DOptions o = SmallOptions();
  std::string error;
  const auto world = NavigationWorld::Create(SmallWorld(12.0), o, &error);
  ASSERT_NE(world, nullptr) << error;
  const std::vector<Problem3D> a = world->RandomProblems(4, 2, 6.0, 9);
  const std::vector<Problem3D> b = world->RandomProblems(4, 2, 6.0, 9);
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].goal, b[i].goal);
    EXPECT_TRUE(world->CheckEndpoint(a[i].start, "start", &error)) << error;
    EXPECT_TRUE(world->CheckEndpoint(a[i].goal, "goal", &error)) << error;
    EXPECT_TRUE(world->CheckReachable(a[i], &error)) << error;
    const double dx = a[i].goal.x - a[i].start.x, dy = a[i].goal.y - a[i].start.y;
    EXPECT_GE(std::sqrt(dx * dx + dy * dy), 6.0);
  }
}

}  // namespace
}  // namespace riskplan::experiments
