// Map statistics (the empirical height prior) and the render projections, on a world whose voxel
// counts are known exactly.
#include "riskplan/maps/map_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "riskplan/maps/voxelise.h"

namespace riskplan::maps {
namespace {

// A 4 m cube of 0.5 m voxels with a 2 m x 2 m x 2 m box on the floor: per 1 m band 8 x 8 x 2 =
// 128 voxels, of which 4 x 4 x 2 = 32 are occupied in the two lowest bands.
std::unique_ptr<octomap::OcTree> BoxTree() {
  World w;
  w.bounds = {{0, 0, 0}, {4, 4, 4}};
  w.boxes.push_back({"", {2.0, 2.0, 1.0}, {2.0, 2.0, 2.0}, 0.0});
  VoxeliseOptions o;
  o.resolution_in_meters = 0.5;
  std::string error;
  auto tree = VoxeliseWorld(w, o, &error);
  EXPECT_NE(tree, nullptr) << error;
  return tree;
}

TEST(MapStatistics, CountsVoxelsPerAltitudeBandIncludingPrunedLeaves) {
  const auto tree = BoxTree();
  const MapStatistics s = ComputeStatistics(*tree, 1.0, 0.5);
  EXPECT_EQ(s.known_voxels, 512);
  EXPECT_EQ(s.occupied_voxels, 64);
  EXPECT_LT(s.leaves, 512u);
  ASSERT_EQ(s.bands.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(s.bands[k].min_z, k);
    EXPECT_EQ(s.bands[k].known_voxels, 128);
    EXPECT_EQ(s.bands[k].occupied_voxels, k < 2 ? 32 : 0);
  }
  const HeightPrior p = s.EmpiricalHeightPrior();
  EXPECT_EQ(p.min_altitude_in_meters, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(p.probability, (std::vector<double>{0.25, 0.25, 0.0, 0.0}));
  std::string error;
  EXPECT_TRUE(p.IsValid(&error)) << error;
  EXPECT_DOUBLE_EQ(s.known_bounds.max.z, 4.0);
}

TEST(MapStatistics, EmptyTreeHasNoBands) {
  octomap::OcTree empty(0.1);
  const MapStatistics s = ComputeStatistics(empty, 1.0, 0.5);
  EXPECT_TRUE(s.bands.empty());
  EXPECT_EQ(s.EmpiricalHeightPrior().probability, HeightPrior::Zero().probability);
  MapProjections p;
  std::string error;
  EXPECT_FALSE(ComputeProjections(empty, 0.1, 0.5, &p, &error));
  EXPECT_NE(error.find("no known voxels"), std::string::npos);
}

TEST(MapProjections, TopAndSideViewsOfTheBox) {
  const auto tree = BoxTree();
  MapProjections p;
  std::string error;
  ASSERT_TRUE(ComputeProjections(*tree, 1.0, 0.5, &p, &error)) << error;
  ASSERT_EQ(p.grid.nx(), 4);
  ASSERT_EQ(p.grid.nz(), 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const float top = p.top_height[static_cast<std::size_t>(x + 4 * y)];
      const bool on_box = x >= 1 && x <= 2 && y >= 1 && y <= 2;
      if (on_box) {
        EXPECT_FLOAT_EQ(top, 2.0f);
      } else {
        EXPECT_TRUE(std::isnan(top)) << x << ", " << y;
      }
      EXPECT_FLOAT_EQ(p.top_known_fraction[static_cast<std::size_t>(x + 4 * y)], 1.0f);
    }
  // Looking along y: columns x = 1, 2 below 2 m are occupied in 2 of 4 rows.
  EXPECT_FLOAT_EQ(p.side_occupied_fraction[1 + 4 * 0], 0.5f);
  EXPECT_FLOAT_EQ(p.side_occupied_fraction[0 + 4 * 0], 0.0f);
  EXPECT_FLOAT_EQ(p.side_occupied_fraction[1 + 4 * 3], 0.0f);
  EXPECT_FALSE(ComputeProjections(*tree, 0.7, 0.5, &p, &error));
  EXPECT_NE(error.find("not a multiple"), std::string::npos) << error;
}

}  // namespace
}  // namespace riskplan::maps
