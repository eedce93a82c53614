// The safest path (thesis ch. 3.2): Dijkstra on w(e) = -log(1 - r(e)) maximises the success
// probability prod (1 - r(e)). Oracle: exhaustive enumeration of every simple path on small grids.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "riskplan/planners/planner.h"
#include "tests/support/random_maps.h"

namespace riskplan {
namespace {

// Highest success probability over all simple 4-connected paths from s to t (entering a cell
// multiplies by 1 - risk of that cell).
double BestSuccessByEnumeration(const DenseRiskMap& map, const Cell& s, const Cell& t,
                                double max_cell_risk) {
  const GridGeometry& g = map.geometry();
  std::vector<char> on_path(static_cast<std::size_t>(g.NumCells()), 0);
  double best = 0.0;
  std::function<void(Cell, double)> walk = [&](Cell c, double p) {
    if (c == t) {
      best = std::max(best, p);
      return;
    }
    static constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + kDx[k], c.y + kDy[k], 0};
      if (!g.Contains(n)) continue;
      const CellId id = g.Id(n);
      if (on_path[static_cast<std::size_t>(id)] || !WithinRiskCeiling(map.Risk(id), max_cell_risk))
        continue;
      on_path[static_cast<std::size_t>(id)] = 1;
      walk(n, p * (1.0 - map.Risk(id)));
      on_path[static_cast<std::size_t>(id)] = 0;
    }
  };
  on_path[static_cast<std::size_t>(g.Id(s))] = 1;
  walk(s, 1.0);
  return best;
}

TEST(SafestPath, MaximisesSuccessProbabilityOverAllSimplePaths) {
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    testing::RandomMapOptions mo;
    mo.nx = 4;
    mo.ny = 4;
    mo.blocked_fraction = 0.1;
    mo.max_free_occupancy = 0.4;
    const DenseRiskMap map = testing::RandomMap(mo, seed);
    PlannerOptions o;
    o.planner = PlannerKind::kSafest;
    o.graph = GraphKind::kCell;
    o.connectivity = Connectivity::k6;
    o.cost.max_cell_risk = 0.99;
    Planner planner(map, o);
    std::mt19937_64 rng(seed);
    const Cell s{0, 0, 0}, t{3, 3, 0};
    if (map.Risk(map.geometry().Id(s)) > 0.99 || map.Risk(map.geometry().Id(t)) > 0.99) continue;
    const double oracle = BestSuccessByEnumeration(map, s, t, 0.99);
    const SearchSummary r = planner.Solve(SearchQuery{s, kAnyHeading, t});
    if (oracle == 0.0) {
      EXPECT_EQ(r.status, SearchStatus::kNoPath);
      continue;
    }
    ASSERT_EQ(r.status, SearchStatus::kSolved) << r.message;
    EXPECT_NEAR(1.0 - r.breakdown.failure_probability, oracle, 1e-12) << "seed " << seed;
    EXPECT_NEAR(r.cost, -std::log(oracle), 1e-9);
  }
}

}  // namespace
}  // namespace riskplan
