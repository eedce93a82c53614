// Regression test for "D* Lite as the fly planner crashed on the first goal"
// (`riskplan fly --strategy smooth --planner dstar-lite --seed 1`, default world). Reproduced: the
// vehicle crashes into an office (too-close) on goal 0. The crash is not a planner defect: every
// solved D* Lite repair of that mission equals a fresh A* from the same start pose on the same map
// (this test, every 8th repair), and every plan's cells are legal when planned. The vehicle crashes
// because the optimal paths run through unknown top-layer cells beside the offices' roof edges (at
// the grid's 10 m ceiling), turn sharply in the cell next to a wall it has not seen, and change at
// 10 Hz; the follower's corner error exceeds the 0.2 m that a 1 m cell leaves the 0.3 m hull
// (sim/README.md). The test pins the planner side of that diagnosis.
#include <gtest/gtest.h>

#include "riskplan/maps/world_file.h"
#include "riskplan/planners/moves.h"
#include "riskplan/planners/planner.h"
#include "riskplan/sim/mission.h"
#include "riskplan/sim/replanning.h"

namespace riskplan::sim {
namespace {

// The start heading of a repair is the heading whose move (planners/moves.h) points along the
// velocity: each of the ten moves, scaled to 1.5 m/s, gives its own heading back; slow flight
// (below 0.5 m/s on both the horizontal and the vertical) gives kAnyHeading.
TEST(HeadingOfVelocity, EachMoveDirectionGivesItsHeadingAndHoveringGivesNone) {
  for (int k = 0; k < kNumHeadings; ++k) {
    const Move& m = kHeadingMoves[static_cast<std::size_t>(k)];
    const Eigen::Vector3d v = 1.5 * Eigen::Vector3d(m.dx, m.dy, m.dz).normalized();
    EXPECT_EQ(HeadingOfVelocity(v), k) << v.transpose();
  }
  EXPECT_EQ(HeadingOfVelocity({0.3, -0.3, 0.2}), kAnyHeading);
  // Climbing at more than twice the ground speed is "up"; at exactly twice it is horizontal.
  EXPECT_EQ(HeadingOfVelocity({0.5, 0.0, 1.1}), kHeadingUp);
  EXPECT_EQ(HeadingOfVelocity({0.5, 0.0, 1.0}), 0);
}

TEST(IncrementalMission, DStarLiteRepairsEqualAFreshSearchInTheReportedMission) {
  maps::World world;
  std::string error;
  ASSERT_TRUE(maps::LoadBuiltinWorld("default", &world, &error)) << error;
  MissionOptions o;
  o.strategy = Strategy::kSmooth;
  o.planner.planner = "dstar-lite";
  o.num_goals = 1;
  o.seed = 1;
  o.goal_timeout_in_seconds = 40.0;
  auto mission = Mission::Create(world, o, &error);
  ASSERT_NE(mission, nullptr) << error;
  const StrategyConfig& strategy = mission->strategy();
  PlannerOptions fresh_options;
  fresh_options.planner = PlannerKind::kAStar;
  fresh_options.graph = strategy.graph;
  fresh_options.connectivity = Connectivity::k10;
  fresh_options.cost = strategy.cost;
  int solved = 0, compared = 0;
  mission->SetPlanObserver([&](int, const ReplanInput& in, const PlanResult& r) {
    const maps::RiskOcTree& map = mission->map();
    const GridGeometry& g = map.geometry();
    for (const Cell& c : r.cells) {
      EXPECT_TRUE(strategy.cost.AllowsCellRisk(map.Risk(g.Id(c))))
          << map.Risk(g.Id(c)) << "t = " << in.time_in_seconds;
    }
    if (!r.summary.solved()) return;
    // A fresh pose-graph A* costs about 0.1 s here: compare every 8th solved repair.
    if (solved++ % 8 != 0) return;
    ASSERT_FALSE(r.cells.empty());
    EXPECT_EQ(r.cells.front(), r.start_cell) << "t = " << in.time_in_seconds;
    EXPECT_EQ(r.cells.back(), r.goal_cell) << "t = " << in.time_in_seconds;
    SearchQuery q;
    q.start = r.start_cell;
    q.goal = r.goal_cell;
    q.start_heading =
        r.start_repaired ? kAnyHeading : HeadingOfVelocity(in.velocity_in_meters_per_second);
    Planner<maps::RiskOcTree> fresh(map, fresh_options);
    const SearchSummary f = fresh.Solve(q);
    ASSERT_TRUE(f.solved()) << "t = " << in.time_in_seconds;
    EXPECT_NEAR(r.summary.cost, f.cost, 1e-6 * f.cost) << "t = " << in.time_in_seconds;
    ++compared;
  });
  const MissionSummary s = mission->Run(nullptr, {});
  EXPECT_GT(solved, 20) << s.FullReport();
  EXPECT_EQ(compared, (solved + 7) / 8);
}

// Adaptive A* and MPGAA* in flight search with the heuristic of the mission's one-shot A* (the
// risk term of eq. 5.8 included): their first plan for a goal, from scratch, is the same search as
// A*'s, so it expands the same vertices and returns a path of the same cost. Oracle: the fixed-rate
// A* policy (BestFirstSearch through Planner), flown on the same mission up to its first plan.
TEST(IncrementalMission, WarmStartedFirstPlanIsTheOneShotAStarSearch) {
  maps::World world;
  std::string error;
  ASSERT_TRUE(maps::LoadBuiltinWorld("default", &world, &error)) << error;
  auto first_plan = [&](const std::string& planner, std::uint64_t seed) {
    MissionOptions o;
    o.strategy = Strategy::kSmooth;
    o.planner.planner = planner;
    o.planner.max_expansions = 0;  // the whole search, so that its cost is comparable
    o.num_goals = 1;
    o.seed = seed;
    o.goal_timeout_in_seconds = 0.2;  // only the first plan is looked at
    auto mission = Mission::Create(world, o, &error);
    EXPECT_NE(mission, nullptr) << error;
    SearchSummary first;
    bool seen = false;
    mission->SetPlanObserver([&](int, const ReplanInput&, const PlanResult& r) {
      if (seen) return;
      EXPECT_EQ(r.trigger, PlanTrigger::kNewGoal);
      first = r.summary;
      seen = true;
    });
    mission->Run(nullptr, {});
    EXPECT_TRUE(seen) << planner;
    return first;
  };
  for (std::uint64_t seed : {3, 5}) {
    const SearchSummary a = first_plan("astar", seed);
    ASSERT_TRUE(a.solved()) << a.message;
    ASSERT_GT(a.expansions, 100);  // a real search, not a trivial one
    for (const std::string planner : {"adaptive-astar", "mpgaa"}) {
      const SearchSummary w = first_plan(planner, seed);
      ASSERT_TRUE(w.solved()) << planner << ": " << w.message;
      EXPECT_EQ(w.quality, ResultQuality::kHeuristic) << planner;
      EXPECT_NEAR(w.cost, a.cost, 1e-9 * a.cost) << planner << ", seed " << seed;
      EXPECT_EQ(w.expansions, a.expansions) << planner << ", seed " << seed;
    }
  }
}

}  // namespace
}  // namespace riskplan::sim
