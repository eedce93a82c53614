// Missions end to end: an empty world where every goal is reached, determinism of the flight log,
// a crash that ends the mission, the strategies' configurations, and bad input.
#include "riskplan/sim/mission.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "riskplan/flightlog/flight_log.h"
#include "riskplan/maps/world.h"
#include "riskplan/maps/world_file.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::sim {
namespace {

maps::World EmptyWorld() {
  maps::World w;
  w.name = "empty";
  w.source = "test";
  w.bounds.min = {0, 0, 0};
  w.bounds.max = {30, 30, 12};
  w.ground.present = true;
  return w;
}

// Small and fast: a 32 x 24 camera (the default is 64 x 48) and few goals.
MissionOptions FastOptions() {
  MissionOptions o;
  o.camera.width_in_pixels = 32;
  o.camera.height_in_pixels = 24;
  o.num_goals = 3;
  o.min_goal_separation_in_meters = 8.0;
  o.goal_timeout_in_seconds = 60.0;
  return o;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Both kinds of replanning policy: the staged pipeline at 1 Hz, and D* Lite repaired on every map
// update (sim/replanning.h).
TEST(Mission, EmptyWorldReachesEveryGoal) {
  const std::pair<Strategy, const char*> runs[] = {
      {Strategy::k2D, "staged"}, {Strategy::kSmooth, "staged"}, {Strategy::kSmooth, "dstar-lite"}};
  for (const auto& [strategy, planner] : runs) {
    SCOPED_TRACE(std::string(EnumToString(strategy)) + " / " + planner);
    MissionOptions o = FastOptions();
    o.strategy = strategy;
    o.planner.planner = planner;
    std::string error;
    auto mission = Mission::Create(EmptyWorld(), o, &error);
    ASSERT_NE(mission, nullptr) << error;
    ASSERT_EQ(mission->goals().size(), 3u);
    for (const Eigen::Vector3d& g : mission->goals()) EXPECT_NEAR(g.z(), 2.5, 1e-9);
    const MissionSummary s = mission->Run(nullptr, {});
    EXPECT_EQ(s.status, MissionStatus::kCompleted) << s.FullReport();
    EXPECT_EQ(mission->Run(nullptr, {}).status, MissionStatus::kInvalid);  // flies once
    EXPECT_EQ(s.goals_reached, 3) << s.FullReport();
    EXPECT_EQ(s.crashes, 0);
    EXPECT_GT(s.energy_in_joules, 0.0);
    EXPECT_GT(s.plans, 0);
    for (const GoalSummary& g : s.goals) {
      EXPECT_EQ(g.outcome, GoalOutcome::kReached);
      // Free space: 2d flies close to the straight line; smooth (with the height prior) may climb
      // from the 2.5 m goal layer to the 9.5 m top layer, where unknown space is cheapest, and
      // back down (2 x 7 m more); replanning detours stay within half that again.
      const double climb = strategy == Strategy::k2D ? 0.0 : 2 * 7.0;
      const double factor = strategy == Strategy::k2D ? 1.3 : 1.5;
      EXPECT_LT(g.distance_flown_in_meters, factor * (g.straight_distance_in_meters + climb) + 2.0)
          << " goal " << g.index;
    }
  }
}

// Same options and seed: the same log, byte for byte, once clock fields are masked; another
// seed gives other goals.
TEST(Mission, SameSeedGivesIdenticalLogs) {
  maps::World world;
  std::string error;
  ASSERT_TRUE(maps::LoadBuiltinWorld("two-houses", &world, &error)) << error;
  MissionOptions o = FastOptions();
  o.num_goals = 2;
  o.camera.dropout_probability = 0.05;  // exercise every random stream
  o.wind.gust_sigma_in_meters_per_second = 0.5;
  std::string masked[3];
  for (int run = 0; run < 3; ++run) {
    o.seed = run < 2 ? 7 : 8;
    auto mission = Mission::Create(world, o, &error);
    ASSERT_NE(mission, nullptr) << error;
    const std::string path =
        ::testing::TempDir() + "/riskplan_determinism_" + std::to_string(run) + ".log";
    auto log = FlightLogWriter::Open(path, &error);
    ASSERT_NE(log, nullptr) << error;
    mission->WriteLogHeader(log.get(), {{"wall_clock_start_utc", std::to_string(run)}});
    mission->Run(log.get(), {});
    ASSERT_TRUE(log->ok()) << log->error();
    log.reset();
    const std::string text = ReadAll(path);
    ASSERT_TRUE(MaskWallClockFields(text, &masked[run], &error)) << error;
    FlightLog parsed;
    ASSERT_TRUE(ParseFlightLog(text, path, &parsed, &error)) << error;
    EXPECT_TRUE(parsed.complete);
    EXPECT_GT(parsed.States().size(), 10u);
    EXPECT_GT(parsed.Cells().size(), 5u);
  }
  EXPECT_EQ(masked[0], masked[1]);
  EXPECT_NE(masked[0], masked[2]);
}

// A 40 m/s wind overpowers the vehicle (tilt-limited force m g tan 0.6 = 10 N < drag 14 N) and
// pushes it into a wall downwind: the crash ends the mission and is logged.
TEST(Mission, CrashEndsTheMissionAndIsLogged) {
  maps::World w = EmptyWorld();
  maps::Box wall;
  wall.label = "wall";
  wall.center = {20, 15, 5};
  wall.size = {1, 30, 10};
  w.boxes.push_back(wall);
  MissionOptions o = FastOptions();
  o.start = Eigen::Vector3d(15, 15, 2.5);
  o.goals = {Eigen::Vector3d(5, 5, 2.5)};
  o.wind.mean_in_meters_per_second = {40, 0, 0};
  std::string error;
  auto mission = Mission::Create(w, o, &error);
  ASSERT_NE(mission, nullptr) << error;
  const std::string path = ::testing::TempDir() + "/riskplan_crash.log";
  auto log = FlightLogWriter::Open(path, &error);
  ASSERT_NE(log, nullptr) << error;
  mission->WriteLogHeader(log.get(), {});
  const MissionSummary s = mission->Run(log.get(), {});
  log.reset();
  EXPECT_EQ(s.status, MissionStatus::kCrashed);
  EXPECT_EQ(s.crashes, 1);
  EXPECT_EQ(s.goals[0].outcome, GoalOutcome::kCrashed);
  EXPECT_NE(s.message.find("wall"), std::string::npos) << s.message;
  FlightLog parsed;
  ASSERT_TRUE(ReadFlightLog(path, &parsed, &error)) << error;
  ASSERT_EQ(parsed.Crashes().size(), 1u);
  const CrashRecord c = parsed.Crashes()[0];
  EXPECT_EQ(c.cause, "too-close");
  EXPECT_LT(c.hull_distance_m, 0.1);
  EXPECT_NEAR(c.x_m, 19.5 - 0.3 - c.hull_distance_m, 1e-3);  // wall face at x = 19.5
  EndRecord end;
  ASSERT_TRUE(parsed.End(&end));
  EXPECT_EQ(end.status, "crashed");
}

TEST(Mission, BadInputIsRejectedWithTheCause) {
  maps::World w = EmptyWorld();
  maps::Box block;
  block.label = "block";
  block.center = {10, 10, 3};
  block.size = {4, 4, 6};
  w.boxes.push_back(block);
  std::string error;

  MissionOptions o = FastOptions();
  o.goals = {Eigen::Vector3d(10, 10, 2.5)};
  EXPECT_EQ(Mission::Create(w, o, &error), nullptr);
  EXPECT_NE(error.find("goal 0"), std::string::npos) << error;
  EXPECT_NE(error.find("inside box #0 'block'"), std::string::npos) << error;

  o = FastOptions();
  o.start = Eigen::Vector3d(11, 10, 2.5);
  EXPECT_EQ(Mission::Create(w, o, &error), nullptr);
  EXPECT_NE(error.find("cannot start"), std::string::npos) << error;
  o.start = Eigen::Vector3d(50, 10, 2.5);
  EXPECT_EQ(Mission::Create(w, o, &error), nullptr);
  EXPECT_NE(error.find("outside the planning grid"), std::string::npos) << error;

  o = FastOptions();
  o.strategy = Strategy::k2D;
  o.goals = {Eigen::Vector3d(20, 20, 5.5)};
  EXPECT_EQ(Mission::Create(w, o, &error), nullptr);
  EXPECT_NE(error.find("not on the layer the 2d strategy flies (2 to 3 m)"), std::string::npos)
      << error;

  o = FastOptions();
  o.planner.planner = "dstar-light";
  EXPECT_EQ(Mission::Create(w, o, &error), nullptr);
  EXPECT_NE(error.find("unknown planner 'dstar-light'"), std::string::npos) << error;
  EXPECT_NE(error.find("staged"), std::string::npos) << error;

  o = FastOptions();
  o.vehicle.mass_in_kg = -1;
  EXPECT_EQ(Mission::Create(w, o, &error), nullptr);
  EXPECT_NE(error.find("vehicle: mass_in_kg"), std::string::npos) << error;

  o = FastOptions();
  o.min_goal_separation_in_meters = 100;  // farther than the world is wide
  EXPECT_EQ(Mission::Create(w, o, &error), nullptr);
  EXPECT_NE(error.find("no goal cell reachable"), std::string::npos) << error;

  Strategy s;
  EXPECT_FALSE(EnumFromString("3D", &s, &error, "strategy"));
  EXPECT_NE(error.find("valid: 2d, 3d, risk, prior, smooth"), std::string::npos) << error;
}

// Random goals are reachable on the goal layer, keep their clearance and separation.
TEST(Mission, RandomGoalsKeepClearanceAndSeparation) {
  maps::World world;
  std::string error;
  ASSERT_TRUE(maps::LoadBuiltinWorld("default", &world, &error)) << error;
  MissionOptions o;
  auto mission = Mission::Create(world, o, &error);
  ASSERT_NE(mission, nullptr) << error;
  ASSERT_EQ(mission->goals().size(), 25u);
  Eigen::Vector3d previous = mission->start();
  for (const Eigen::Vector3d& g : mission->goals()) {
    EXPECT_GE(SignedDistance(mission->obstacles(), g), o.goal_clearance_in_meters);
    EXPECT_GE((g - previous).norm(), o.min_goal_separation_in_meters);
    EXPECT_NEAR(g.z(), 2.5, 1e-9);
    previous = g;
  }
  auto again = Mission::Create(world, o, &error);
  EXPECT_EQ(again->goals(), mission->goals());
  o.seed = 2;
  auto other = Mission::Create(world, o, &error);
  EXPECT_NE(other->goals(), mission->goals());
}

TEST(Strategy, TheClearanceReachesTheRiskStrategiesOnly) {
  StrategyParameters p;
  for (Strategy s :
       {Strategy::k2D, Strategy::k3D, Strategy::kRisk, Strategy::kPrior, Strategy::kSmooth}) {
    EXPECT_FALSE(MakeStrategy(s, p).risk.obstacle_clearance) << EnumToString(s);
  }
  p.obstacle_clearance = true;
  for (Strategy s : {Strategy::kRisk, Strategy::kPrior, Strategy::kSmooth}) {
    EXPECT_TRUE(MakeStrategy(s, p).risk.obstacle_clearance) << EnumToString(s);
  }
  // 2d and 3d price occupancy alone.
  EXPECT_FALSE(MakeStrategy(Strategy::k2D, p).risk.obstacle_clearance);
  EXPECT_FALSE(MakeStrategy(Strategy::k3D, p).risk.obstacle_clearance);
}

TEST(Strategy, NamedConfigurationsFollowTheThesis) {
  const StrategyParameters p;
  const StrategyConfig s2 = MakeStrategy(Strategy::k2D, p);
  EXPECT_TRUE(s2.single_layer);
  EXPECT_EQ(s2.layer, 2);
  EXPECT_EQ(s2.cost.risk_weight, 0.0);
  const StrategyConfig s3 = MakeStrategy(Strategy::k3D, p);
  EXPECT_FALSE(s3.single_layer);
  EXPECT_EQ(s3.num_layers, 10);
  EXPECT_EQ(s3.cost.risk_weight, 0.0);
  EXPECT_EQ(s3.cost.up_cost_per_meter, 5.0);
  const StrategyConfig r = MakeStrategy(Strategy::kRisk, p);
  EXPECT_EQ(r.cost.risk_weight, 500.0);
  EXPECT_EQ(r.cost.max_cell_risk, 0.2);
  EXPECT_EQ(r.risk.neighbour_risk, 1.0);  // the reference preset
  EXPECT_EQ(r.risk.explore_penalty, 0.005);
  // risk: one prior at every altitude, the reference table's mean over the layers 1-9 as the
  // formula reads them (one metre up: 0.1333 ... 0.001).
  const double flat =
      (0.1333 + 0.1 + 0.0833 + 0.05 + 0.033 + 0.025 + 0.0166 + 0.0125 + 0.001) / 9.0;
  EXPECT_NEAR(r.risk.height_prior.At(1.5), flat, 1e-12);
  EXPECT_NEAR(r.risk.height_prior.At(8.5), flat, 1e-12);
  const StrategyConfig pr = MakeStrategy(Strategy::kPrior, p);
  EXPECT_NEAR(pr.risk.height_prior.At(1.5), 0.2, 1e-12);
  EXPECT_EQ(pr.cost.turn.deg90, 0.0);
  EXPECT_EQ(pr.graph, GraphKind::kCell);
  // smooth: the reference's turn costs, smooth_factor k^2 for k steps of 45 degrees.
  const StrategyConfig sm = MakeStrategy(Strategy::kSmooth, p);
  EXPECT_NEAR(sm.cost.turn.deg45, 20.0, 1e-12);
  EXPECT_NEAR(sm.cost.turn.deg90, 80.0, 1e-12);
  EXPECT_NEAR(sm.cost.turn.deg135, 180.0, 1e-12);
  EXPECT_NEAR(sm.cost.turn.deg180, 320.0, 1e-12);
  EXPECT_NEAR(sm.cost.turn.vertical_switch, 3.0, 1e-12);
  EXPECT_EQ(sm.graph, GraphKind::kPose);
  // The thesis-era cost preset: c_u 3, factor 10, switch 1.
  const StrategyConfig era =
      MakeStrategy(Strategy::kSmooth,
                   StrategyParameters::ForPresets(RiskPreset::kThesis, CostPreset::kThesisEra));
  EXPECT_EQ(era.cost.up_cost_per_meter, 3.0);
  EXPECT_NEAR(era.cost.turn.deg45, 10.0, 1e-12);
  EXPECT_NEAR(era.cost.turn.deg180, 160.0, 1e-12);
  EXPECT_NEAR(era.cost.turn.vertical_switch, 1.0, 1e-12);
  EXPECT_EQ(era.risk.neighbour_risk, 0.1);  // the thesis risk preset
  EXPECT_EQ(era.risk.explore_penalty, 1.0);
  for (const Strategy s :
       {Strategy::k2D, Strategy::k3D, Strategy::kRisk, Strategy::kPrior, Strategy::kSmooth}) {
    Strategy back;
    ASSERT_TRUE(EnumFromString(EnumToString(s), &back, nullptr));
    EXPECT_EQ(back, s);
  }
}

TEST(LayerSlice, ExposesOneLayerOfTheMap) {
  maps::RiskOcTreeOptions o;
  o.planning_grid = GridGeometry(4, 3, 5, 1.0, {0, 0, 0});
  o.risk.height_prior = HeightPrior::Reference();
  std::string error;
  auto tree = maps::RiskOcTree::Create(1.0, o, &error);
  ASSERT_NE(tree, nullptr) << error;
  tree->updateNode(octomap::point3d(2.5f, 1.5f, 2.5f), true);
  tree->Finalize();
  const LayerSlice<maps::RiskOcTree> slice(*tree, 2);
  EXPECT_EQ(slice.geometry().nz(), 1);
  EXPECT_EQ(slice.geometry().nx(), 4);
  EXPECT_DOUBLE_EQ(slice.geometry().origin().z, 2.0);
  const CellId in_slice = slice.geometry().Id(2, 1, 0);
  const CellId in_tree = tree->geometry().Id(2, 1, 2);
  EXPECT_EQ(slice.Risk(in_slice), tree->Risk(in_tree));
  EXPECT_TRUE(slice.IsKnown(in_slice));
  EXPECT_FALSE(slice.IsKnown(slice.geometry().Id(0, 0, 0)));
  EXPECT_DOUBLE_EQ(slice.PriorRisk(0), tree->PriorRisk(2));
}

}  // namespace
}  // namespace riskplan::sim
