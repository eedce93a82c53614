// Dense grids (and so MovingAI maps) to OcTrees and back.
#include "riskplan/maps/conversions.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "riskplan/core/io/movingai.h"
#include "riskplan/maps/risk_octree.h"
#include "tests/maps/risk_oracle.h"
#include "tests/support/random_maps.h"

namespace riskplan::maps {
namespace {

VoxelGrid RandomGrid(std::uint64_t seed, Point3 origin) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VoxelGrid g(GridGeometry(13, 9, 7, 0.5, origin));
  for (CellId c = 0; c < g.geometry().NumCells(); ++c) {
    const double r = u(rng);
    // Large uniform patches (so the builder prunes), random values and unknown holes.
    const Cell cell = g.geometry().CellOf(c);
    if (cell.z < 2) {
      g.SetKnown(c, 1.0f);
    } else if (cell.x < 8 && cell.y < 8 && cell.z >= 4) {
      g.SetKnown(c, 0.0f);
    } else if (r < 0.2) {
      continue;
    } else {
      g.SetKnown(c, static_cast<float>(u(rng)));
    }
  }
  return g;
}

TEST(OcTreeFromVoxelGrid, MatchesSettingEveryVoxelAndPruning) {
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const VoxelGrid grid = RandomGrid(seed, {-2.0, 1.5, -0.5});
    const SensorModelOptions sensor = SensorModelOptions::GroundTruth();
    std::string error;
    const auto tree = OcTreeFromVoxelGrid(grid, sensor, &error);
    ASSERT_NE(tree, nullptr) << error;
    octomap::OcTree slow(0.5);
    sensor.ApplyTo(&slow);
    const GridGeometry& g = grid.geometry();
    for (CellId c = 0; c < g.NumCells(); ++c) {
      if (!grid.IsKnown(c)) continue;
      const Point3 p = g.Center(g.CellOf(c));
      slow.setNodeValue(p.x, p.y, p.z, octomap::logodds(static_cast<double>(grid.Occupancy(c))));
    }
    slow.prune();
    EXPECT_TRUE(*tree == slow) << "seed " << seed << ": " << tree->size() << " vs " << slow.size();
    EXPECT_NEAR(tree->getClampingThresMin(), sensor.clamping_min, 1e-6);
  }
}

TEST(OcTreeFromVoxelGrid, RoundTripsThroughThePlanningCellRule) {
  const VoxelGrid grid = RandomGrid(9, {0.0, 0.0, 0.0});
  std::string error;
  const auto tree = OcTreeFromVoxelGrid(grid, SensorModelOptions::GroundTruth(), &error);
  ASSERT_NE(tree, nullptr) << error;
  VoxelGrid back;
  ASSERT_TRUE(VoxelGridFromOcTree(*tree, grid.geometry(), &back, &error)) << error;
  for (CellId c = 0; c < grid.geometry().NumCells(); ++c) {
    ASSERT_EQ(back.IsKnown(c), grid.IsKnown(c));
    if (!grid.IsKnown(c)) continue;
    EXPECT_NEAR(back.Occupancy(c), std::clamp(grid.Occupancy(c), 0.001f, 0.999f), 1e-5);
  }
}

TEST(VoxelGridFromOcTree, CoarseCellsTakeTheMaximumOverTheirVoxels) {
  const VoxelGrid fine = RandomGrid(4, {0.0, 0.0, 0.0});
  std::string error;
  const auto tree = OcTreeFromVoxelGrid(fine, SensorModelOptions::GroundTruth(), &error);
  ASSERT_NE(tree, nullptr) << error;
  const GridGeometry coarse(4, 3, 2, 1.5, {0.0, 0.0, 0.0});  // 3 voxels per edge
  VoxelGrid out;
  ASSERT_TRUE(VoxelGridFromOcTree(*tree, coarse, &out, &error)) << error;
  for (CellId c = 0; c < coarse.NumCells(); ++c) {
    float oracle = 0.0f;
    const bool known = testing::OracleCellOccupancy(*tree, coarse, coarse.CellOf(c), &oracle);
    ASSERT_EQ(out.IsKnown(c), known);
    if (known) {
      EXPECT_EQ(out.Occupancy(c), oracle);
    }
  }
}

TEST(OcTreeFromVoxelGrid, RejectsAnOriginOffTheVoxelGrid) {
  VoxelGrid grid(GridGeometry(2, 2, 2, 1.0, {0.3, 0.0, 0.0}));
  std::string error;
  EXPECT_EQ(OcTreeFromVoxelGrid(grid, SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("origin"), std::string::npos) << error;
}

TEST(OcTreeFromVoxelGrid, UnknownGridGivesAnEmptyTree) {
  VoxelGrid grid(GridGeometry(5, 5, 5, 1.0));
  std::string error;
  const auto tree = OcTreeFromVoxelGrid(grid, SensorModelOptions{}, &error);
  ASSERT_NE(tree, nullptr) << error;
  EXPECT_EQ(tree->size(), 0u);
}

// A MovingAI map through planners/io into a known OcTree, and the planners' risk on it.
TEST(OcTreeFromVoxelGrid, MovingAiMapBecomesAKnownTree) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "riskplan_maps_tiny.map";
  {
    std::ofstream out(path);
    out << "type octile\nheight 3\nwidth 4\nmap\n..@.\n.@@.\n....\n";
  }
  VoxelGrid grid;
  std::string error;
  ASSERT_TRUE(LoadMovingAiMap(path.string(), &grid, &error)) << error;
  std::filesystem::remove(path);
  const auto tree = OcTreeFromVoxelGrid(grid, SensorModelOptions::GroundTruth(), &error);
  ASSERT_NE(tree, nullptr) << error;
  RiskOcTreeOptions o;
  o.planning_grid = grid.geometry();
  const RiskOcTree map(*tree, o);
  const GridGeometry& g = map.geometry();
  for (CellId c = 0; c < g.NumCells(); ++c) {
    EXPECT_TRUE(map.IsKnown(c));
    EXPECT_NEAR(map.Risk(c), grid.Occupancy(c) > 0.5f ? 0.999 : 0.001, 1e-6)
        << ToString(g.CellOf(c));
  }
  EXPECT_GT(map.Risk(g.Id(2, 0, 0)), 0.5f);  // the '@' in row 0
}

}  // namespace
}  // namespace riskplan::maps
