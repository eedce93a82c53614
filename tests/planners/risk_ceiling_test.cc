// The risk ceiling (CostModelOptions::max_cell_risk) admits a cell whose risk equals it. Maps store
// risks as float, so "equal" must be judged at float precision: the reference's height prior puts
// exactly 0.2 on unknown cells at 1-2 m and its ceiling is 0.2.
#include <gtest/gtest.h>

#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/grid_graph_2d.h"
#include "riskplan/planners/pose_graph.h"

namespace riskplan {
namespace {

// A corridor of never-observed cells whose height prior is `prior` everywhere.
DenseRiskMap UnknownCorridor(double prior) {
  VoxelGrid grid(GridGeometry(6, 1, 1, 1.0));  // every cell unknown
  RiskModelOptions risk;
  risk.height_prior = HeightPrior{{0.0}, {prior}};
  return DenseRiskMap(grid, risk);
}

CostModelOptions WithCeiling(double ceiling) {
  CostModelOptions cost = CostModelOptions::Distance();
  cost.risk_weight = 10.0;
  cost.max_cell_risk = ceiling;
  return cost;
}

template <class Graph>
SearchSummary Across(const Graph& graph) {
  BestFirstSearch<Graph> search(graph);
  return search.Solve(SearchQuery{{0, 0, 0}, kAnyHeading, {5, 0, 0}}, SearchOptions{});
}

TEST(RiskCeiling, TheFloatStoredRiskIsAboveTheDoubleCeilingSoTheCaseIsReal) {
  const DenseRiskMap map = UnknownCorridor(0.2);
  EXPECT_GT(static_cast<double>(map.Risk(0)), 0.2);  // 0.2f = 0.200000003
  EXPECT_TRUE(WithinRiskCeiling(map.Risk(0), 0.2));
  EXPECT_FALSE(WithinRiskCeiling(map.Risk(0), 0.1999));
  EXPECT_TRUE(WithinRiskCeiling(0.0, 0.0));
  EXPECT_FALSE(WithinRiskCeiling(1e-6, 0.0));
}

TEST(RiskCeiling, CellsAtTheCeilingAreEnterableInEveryGraph) {
  const DenseRiskMap map = UnknownCorridor(0.2);
  const CostModelOptions cost = WithCeiling(0.2);
  const GridGraph2D<DenseRiskMap> grid2d(map, cost, 0);
  const CellGraph3D<DenseRiskMap> cells(map, cost, Connectivity::k10);
  const PoseGraph<DenseRiskMap> poses(map, cost);
  for (CellId c = 0; c < 6; ++c) {
    EXPECT_TRUE(grid2d.IsEnterable(c)) << c;
    EXPECT_TRUE(cells.IsEnterable(c)) << c;
    EXPECT_TRUE(poses.IsEnterable(c)) << c;
  }
  for (const SearchSummary& s : {Across(grid2d), Across(cells), Across(poses)}) {
    ASSERT_EQ(s.status, SearchStatus::kSolved) << s.message;
    EXPECT_EQ(s.path.size(), 6u);
  }
}

TEST(RiskCeiling, CellsJustAboveTheCeilingAreClosed) {
  const DenseRiskMap map = UnknownCorridor(0.2);
  const CostModelOptions cost = WithCeiling(0.1999);
  const CellGraph3D<DenseRiskMap> cells(map, cost, Connectivity::k10);
  const PoseGraph<DenseRiskMap> poses(map, cost);
  for (CellId c = 0; c < 6; ++c) {
    EXPECT_FALSE(cells.IsEnterable(c)) << c;
    EXPECT_FALSE(poses.IsEnterable(c)) << c;
  }
  EXPECT_FALSE(Across(cells).solved());
  EXPECT_FALSE(Across(poses).solved());
}

}  // namespace
}  // namespace riskplan
