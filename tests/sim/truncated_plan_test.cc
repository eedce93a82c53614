// What a budget-stopped plan flies (sim/replanning.h): Adaptive A* and MPGAA* return the partial
// path of the search they learned from, A* the partial path of a memoryless A*. With a budget far
// below what the default world's goals need, every partial plan must start in the vehicle's cell,
// step between neighbouring cells, and stay within the risk ceiling when planned; and the vehicle,
// flying them, must still reach its goal instead of holding where the budget stopped it.
#include <gtest/gtest.h>

#include <cstdlib>

#include "riskplan/maps/world_file.h"
#include "riskplan/sim/mission.h"

namespace riskplan::sim {
namespace {

TEST(TruncatedPlan, PartialPathsAreLegalStepsFromTheVehicleAndReachTheGoal) {
  maps::World world;
  std::string error;
  ASSERT_TRUE(maps::LoadBuiltinWorld("default", &world, &error)) << error;
  for (const std::string planner : {"astar", "adaptive-astar", "mpgaa"}) {
    MissionOptions o;
    o.strategy = Strategy::kSmooth;
    o.planner.planner = planner;
    o.planner.max_expansions = 300;
    o.num_goals = 1;
    o.seed = 3;
    o.goal_timeout_in_seconds = 120.0;
    auto mission = Mission::Create(world, o, &error);
    ASSERT_NE(mission, nullptr) << error;
    const StrategyConfig& strategy = mission->strategy();
    int partial = 0, truncated = 0;
    mission->SetPlanObserver([&](int, const ReplanInput& in, const PlanResult& r) {
      if (r.summary.status == SearchStatus::kBudgetExhausted) ++truncated;
      if (!r.partial) return;
      ++partial;
      EXPECT_EQ(r.summary.status, SearchStatus::kBudgetExhausted) << planner;
      ASSERT_FALSE(r.cells.empty()) << planner;
      ASSERT_FALSE(r.waypoints.empty()) << planner;
      EXPECT_EQ(r.cells.front(), r.start_cell) << planner << ", t = " << in.time_in_seconds;
      const maps::RiskOcTree& map = mission->map();
      const GridGeometry& g = map.geometry();
      for (std::size_t i = 0; i < r.cells.size(); ++i) {
        EXPECT_TRUE(strategy.cost.AllowsCellRisk(map.Risk(g.Id(r.cells[i]))))
            << planner << ", t = " << in.time_in_seconds;
        if (i == 0) continue;
        const Cell& a = r.cells[i - 1];
        const Cell& b = r.cells[i];
        EXPECT_LE(std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)}), 1)
            << planner << ", t = " << in.time_in_seconds;
      }
    });
    const MissionSummary s = mission->Run(nullptr, {});
    EXPECT_GT(truncated, 0) << planner << ": the budget never stopped a plan";
    EXPECT_GT(partial, 0) << planner;
    EXPECT_EQ(s.goals_reached, 1) << planner << ": " << s.FullReport();
  }
}

}  // namespace
}  // namespace riskplan::sim
