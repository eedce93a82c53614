// Contract checks stay on in every build type (this suite also runs in Release), and graphs too
// large for 32-bit vertex ids are refused where they are built.
#include <gtest/gtest.h>

#include <limits>

#include "riskplan/core/check.h"
#include "riskplan/planners/planner.h"

namespace riskplan {
namespace {

// A free map of any size that stores nothing: only its geometry is real.
struct EmptyMap {
  GridGeometry g;
  const GridGeometry& geometry() const { return g; }
  double Risk(CellId) const { return 0.0; }
  bool IsKnown(CellId) const { return true; }
  double PriorRisk(int) const { return 0.0; }
};

// 1000 x 1000 x 300 cells: 3e8 cells fit a VertexId, 3e9 pose vertices (x 10 headings) do not.
EmptyMap Huge() { return EmptyMap{GridGeometry(1000, 1000, 300, 1.0, Point3{})}; }

TEST(Checks, FailedCheckAbortsWithTheConditionAndMessage) {
  EXPECT_DEATH(RISKPLAN_CHECK(1 + 1 == 3, "arithmetic " + std::to_string(2)),
               "check failed: 1 \\+ 1 == 3: arithmetic 2");
}

TEST(Checks, PoseGraphTooLargeForVertexIdsAbortsAtConstruction) {
  const EmptyMap map = Huge();
  EXPECT_TRUE(CellGraph3D<EmptyMap>::Fits(map.g, nullptr));
  std::string error;
  EXPECT_FALSE(PoseGraph<EmptyMap>::Fits(map.g, &error));
  EXPECT_NE(error.find("3000000000 vertices"), std::string::npos) << error;
  EXPECT_NE(error.find("2^31 - 1"), std::string::npos) << error;
  EXPECT_DEATH(PoseGraph<EmptyMap>(map, CostModelOptions{}), "2\\^31 - 1");
}

TEST(Checks, PlannerRefusesAGraphTooLargeForVertexIds) {
  const EmptyMap map = Huge();
  for (PlannerKind kind : {PlannerKind::kAStar, PlannerKind::kStaged}) {
    PlannerOptions po;
    po.planner = kind;
    po.graph = GraphKind::kPose;
    std::string error;
    EXPECT_FALSE(po.FitsMap(map.g, &error));
    Planner<EmptyMap> planner(map, po);
    const SearchSummary s = planner.Solve(SearchQuery{Cell{0, 0, 0}, kAnyHeading, Cell{1, 0, 0}});
    EXPECT_EQ(s.status, SearchStatus::kInvalidOptions);
    EXPECT_NE(s.message.find("pose-lifted graph"), std::string::npos) << s.message;
  }
  PlannerOptions cell;
  cell.graph = GraphKind::kCell;
  EXPECT_TRUE(cell.FitsMap(map.g, nullptr));
}

}  // namespace
}  // namespace riskplan
