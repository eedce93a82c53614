// Voxelising worlds: the voxel rule (maps/voxelise.h) in the tree and in the dense grid, checked
// against exact counts and the world's signed distance.
#include "riskplan/maps/voxelise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "riskplan/maps/risk_octree.h"
#include "riskplan/maps/world_file.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"

namespace riskplan::maps {
namespace {

World MustLoad(const std::string& name) {
  World w;
  std::string error;
  EXPECT_TRUE(LoadBuiltinWorld(name, &w, &error)) << error;
  return w;
}

// Voxels (at the finest level) of the leaves with occupancy above / below 0.5.
void CountVoxels(const octomap::OcTree& t, double* occupied, double* free) {
  *occupied = *free = 0.0;
  for (auto it = t.begin_leafs(); it != t.end_leafs(); ++it) {
    const double n = std::pow(it.getSize() / t.getResolution(), 3);
    (it->getOccupancy() > 0.5 ? *occupied : *free) += n;
  }
}

TEST(VoxeliseWorld, FlushBoxOccupiesExactlyTheVoxelsInsideIt) {
  World w;
  w.bounds = {{0, 0, 0}, {4, 4, 4}};
  w.boxes.push_back({"", {2.0, 2.0, 1.0}, {2.0, 2.0, 2.0}, 0.0});
  VoxeliseOptions o;
  o.resolution_in_meters = 0.5;
  std::string error;
  const auto tree = VoxeliseWorld(w, o, &error);
  ASSERT_NE(tree, nullptr) << error;
  double occupied, free;
  CountVoxels(*tree, &occupied, &free);
  EXPECT_EQ(occupied, 64.0);                 // 2 m / 0.5 m = 4 voxels per axis
  EXPECT_EQ(occupied + free, 512.0);         // the 4 m cube, fully known
  EXPECT_LT(tree->getNumLeafNodes(), 100u);  // pruned
}

TEST(VoxeliseWorld, GroundAndThinObstacles) {
  World w;
  w.bounds = {{-2, -2, -1}, {2, 2, 3}};
  w.ground = {true, 0.0};
  w.cylinders.push_back({"lamp", {0.1, 0.1, 1.0}, 0.05, 2.0});
  VoxeliseOptions o;
  o.resolution_in_meters = 1.0;
  std::string error;
  const auto tree = VoxeliseWorld(w, o, &error);
  ASSERT_NE(tree, nullptr) << error;
  EXPECT_GT(tree->search(1.5, 1.5, -0.5)->getOccupancy(), 0.5);  // below the ground
  EXPECT_LT(tree->search(1.5, 1.5, 0.5)->getOccupancy(), 0.5);
  EXPECT_GT(tree->search(0.5, 0.5, 1.5)->getOccupancy(), 0.5);  // the 0.1 m lamp post's voxel
  EXPECT_LT(tree->search(0.5, 0.5, 2.5)->getOccupancy(), 0.5);
  EXPECT_EQ(tree->search(2.5, 0.5, 0.5), nullptr);  // outside the bounds: unknown
}

// The tree, the dense grid and the signed distance agree on every voxel of the default world.
TEST(VoxeliseWorld, TreeGridAndSignedDistanceAgree) {
  const World w = MustLoad("default");
  for (double r : {1.0, 0.5}) {
    VoxeliseOptions o;
    o.resolution_in_meters = r;
    std::string error;
    const auto tree = VoxeliseWorld(w, o, &error);
    ASSERT_NE(tree, nullptr) << error;
    const GridGeometry g = WorldGrid(w, r);
    const VoxelGrid grid = VoxeliseWorldToGrid(w, g, o);
    std::size_t occupied = 0;
    for (CellId id = 0; id < g.NumCells(); ++id) {
      const Point3 p = g.Center(g.CellOf(id));
      const octomap::OcTreeNode* n = tree->search(p.x, p.y, p.z);
      ASSERT_EQ(n != nullptr, grid.IsKnown(id)) << ToString(g.CellOf(id));
      if (n == nullptr) continue;
      const bool occ = n->getOccupancy() > 0.5;
      ASSERT_EQ(occ, grid.Occupancy(id) > 0.5f) << ToString(g.CellOf(id)) << " at " << r;
      occupied += occ;
      const double sd = w.SignedDistance(p);
      if (sd < 0.0) {
        EXPECT_TRUE(occ) << ToString(g.CellOf(id));
      } else if (sd > 0.5 * r * std::sqrt(3.0)) {
        EXPECT_FALSE(occ) << ToString(g.CellOf(id));
      }
    }
    EXPECT_GT(occupied, 0u);
    EXPECT_LT(tree->size(), static_cast<std::size_t>(g.NumCells()) / 4) << "pruned at " << r;
  }
}

TEST(VoxeliseWorld, RejectsBadResolution) {
  VoxeliseOptions o;
  o.resolution_in_meters = 0.0;
  std::string error;
  EXPECT_EQ(VoxeliseWorld(MustLoad("two-houses"), o, &error), nullptr);
  EXPECT_NE(error.find("resolution_in_meters"), std::string::npos) << error;
}

// The voxelised default world as a RiskOcTree: fully known, and A* crosses it from west to east.
TEST(VoxeliseWorld, DefaultWorldIsPlannableOnTheRiskOcTree) {
  const World w = MustLoad("default");
  VoxeliseOptions vo;
  vo.resolution_in_meters = 0.5;
  std::string error;
  const auto tree = VoxeliseWorld(w, vo, &error);
  ASSERT_NE(tree, nullptr) << error;
  RiskOcTreeOptions o;
  o.planning_grid = WorldGrid(w, 1.0);
  o.risk.neighbour_risk = 0.05;
  o.risk.ground_is_occupied = true;
  o.sensor = vo.sensor;
  const auto map = RiskOcTree::Create(*tree, o, &error);
  ASSERT_NE(map, nullptr) << error;
  for (CellId c = 0; c < map->geometry().NumCells(); ++c) ASSERT_TRUE(map->IsKnown(c));
  CostModelOptions cost;
  cost.risk_weight = 50.0;
  cost.max_cell_risk = 0.5;
  CellGraph3D<RiskOcTree> graph(*map, cost, Connectivity::k10);
  SearchQuery q;
  q.start = {2, 52, 2};
  q.goal = {77, 52, 2};
  const SearchSummary s = BestFirstSearch(graph).Solve(q, SearchOptions{});
  ASSERT_TRUE(s.solved()) << s.BriefReport();
  for (const Cell& c : s.path) {
    EXPECT_FALSE(w.IsInsideSolid(map->geometry().Center(c))) << ToString(c);
  }
}

}  // namespace
}  // namespace riskplan::maps
