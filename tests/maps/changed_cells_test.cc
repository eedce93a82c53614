// The changed-cell contract D* Lite relies on: after every batch of random updates, the cached risk
// of every cell equals the risk recomputed from scratch from the tree (risk_oracle.h), and
// Finalize() reports exactly the cells whose risk differs from before the batch.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "riskplan/maps/risk_octree.h"
#include "tests/maps/risk_oracle.h"

namespace riskplan::maps {
namespace {

struct Config {
  int voxels_per_cell = 1;  // m
  Neighbourhood neighbourhood = Neighbourhood::k6;
  bool ground = false;
  bool reference = false;  // the reference preset's terms (hits, centre, explore penalty, ...)
  // The clearance; 0: with the configuration's p_n; 1: with p_n = 0, where only the clearance
  // makes a cell's risk read its neighbourhood.
  int clearance = -1;
};

std::string Name(const ::testing::TestParamInfo<Config>& info) {
  const Config& c = info.param;
  std::ostringstream name;
  name << "m" << c.voxels_per_cell << "_n" << EnumToString(c.neighbourhood)
       << (c.ground ? "_ground" : "") << (c.reference ? "_reference" : "")
       << (c.clearance == 0   ? "_clearance"
           : c.clearance == 1 ? "_clearance_pn0"
                              : "");
  return name.str();
}

class ChangedCells : public ::testing::TestWithParam<Config> {
 protected:
  static constexpr double kVoxel = 0.25;

  RiskOcTreeOptions Options() const {
    const Config& c = GetParam();
    RiskOcTreeOptions o;
    // An origin that is on the voxel grid but not on any octree block boundary (and negative, so
    // keys straddle the octree's centre).
    o.planning_grid = GridGeometry(6, 5, 4, c.voxels_per_cell * kVoxel, {-0.75, -0.5, -0.25});
    o.risk.neighbour_risk = 0.03;
    o.risk.neighbourhood = c.neighbourhood;
    o.risk.robot_radius_in_meters = 1.6 * c.voxels_per_cell * kVoxel;
    o.risk.ground_is_occupied = c.ground;
    o.risk.height_prior = HeightPrior{{0.0, 0.5}, {0.3, 0.1}};
    if (c.reference) {
      const RiskModelOptions r = RiskModelOptions::Reference();
      o.risk.neighbourhood_includes_centre = r.neighbourhood_includes_centre;
      o.risk.neighbour_term = r.neighbour_term;
      o.risk.explore_penalty = r.explore_penalty;
      o.risk.prior_as_evidence = r.prior_as_evidence;
      o.risk.hits_are_obstacles = r.hits_are_obstacles;
      o.risk.ground_clearance_in_meters = 0.1;  // the lowest layer of this grid is the ground
      o.risk.prior_layer_shift = r.prior_layer_shift;
      o.risk.obstacle_floor = r.obstacle_floor;
      o.risk.neighbour_risk = 0.5;
    }
    if (c.clearance >= 0) {
      o.risk.obstacle_clearance = true;
      if (c.clearance == 1) o.risk.neighbour_risk = 0.0;
    }
    return o;
  }
};

// A random point in (and slightly around) the planning grid's box.
Point3 RandomPoint(const GridGeometry& g, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  return {g.origin().x + u(rng) * g.nx() * g.resolution(),
          g.origin().y + u(rng) * g.ny() * g.resolution(),
          g.origin().z + u(rng) * g.nz() * g.resolution()};
}

// One batch of updates through every entry point the tree offers.
void RandomBatch(RiskOcTree* tree, std::mt19937_64& rng) {
  const GridGeometry& g = tree->geometry();
  std::uniform_int_distribution<int> kind(0, 99), count(1, 12);
  std::uniform_real_distribution<double> p(0.02, 0.98), range(0.5, 4.0), dir(-1.0, 1.0);
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    const int k = kind(rng);
    const Point3 a = RandomPoint(g, rng);
    if (k < 35) {
      Scan scan;
      scan.origin = a;
      scan.max_range_in_meters = range(rng);
      for (int r = count(rng); r > 0; --r) scan.hits.push_back(RandomPoint(g, rng));
      for (int r = count(rng) / 3; r > 0; --r) {
        scan.no_return_directions.push_back({dir(rng), dir(rng), dir(rng)});
      }
      tree->InsertScan(scan);
    } else if (k < 55) {
      // Straight through the base class: the hooks must still see it.
      octomap::OcTree* base = tree;
      octomap::Pointcloud cloud;
      for (int r = count(rng); r > 0; --r) {
        const Point3 q = RandomPoint(g, rng);
        cloud.push_back(static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z));
      }
      base->insertPointCloud(cloud, octomap::point3d(a.x, a.y, a.z), -1.0, /*lazy_eval=*/k < 40);
    } else if (k < 75) {
      tree->setNodeValue(a.x, a.y, a.z, octomap::logodds(p(rng)));
    } else if (k < 97) {
      tree->updateNode(a.x, a.y, a.z, k % 2 == 0, /*lazy_eval=*/k % 3 == 0);
    } else if (k < 98) {
      tree->toMaxLikelihood();
    } else {
      tree->clear();
    }
  }
}

TEST_P(ChangedCells, CacheMatchesRecomputationAndReportedSetIsExact) {
  const RiskOcTreeOptions o = Options();
  std::size_t total_reported = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    std::mt19937_64 rng(seed * 1000003 + 7);
    RiskOcTree tree(kVoxel, o);
    const GridGeometry& g = tree.geometry();
    std::vector<float> before = testing::OracleRisks(tree, g, o.risk);
    for (int batch = 0; batch < 8; ++batch) {
      RandomBatch(&tree, rng);
      const std::vector<CellId> reported = tree.Finalize();
      const std::vector<float> after = testing::OracleRisks(tree, g, o.risk);
      std::vector<CellId> expected;
      for (CellId c = 0; c < g.NumCells(); ++c) {
        const std::size_t i = static_cast<std::size_t>(c);
        ASSERT_EQ(tree.Risk(c), after[i])
            << "seed " << seed << " batch " << batch << " cell " << ToString(g.CellOf(c));
        if (after[i] != before[i]) expected.push_back(c);
      }
      ASSERT_EQ(reported, expected) << "seed " << seed << " batch " << batch;
      EXPECT_FALSE(tree.HasPendingChanges());
      total_reported += reported.size();
      before = after;
    }
  }
  EXPECT_GT(total_reported, 0u);  // the sequences do change the map
}

TEST_P(ChangedCells, FinalizeWithoutUpdatesReportsNothing) {
  RiskOcTree tree(kVoxel, Options());
  std::mt19937_64 rng(3);
  RandomBatch(&tree, rng);
  tree.Finalize();
  EXPECT_TRUE(tree.Finalize().empty());
  // An update that leaves every value as it was reports nothing either.
  const Point3 p = tree.geometry().Center({1, 1, 1});
  tree.setNodeValue(p.x, p.y, p.z, octomap::logodds(0.6));
  tree.Finalize();
  tree.setNodeValue(p.x, p.y, p.z, octomap::logodds(0.6));
  EXPECT_TRUE(tree.HasPendingChanges());
  EXPECT_TRUE(tree.Finalize().empty());
}

std::vector<Config> AllConfigs() {
  std::vector<Config> out;
  for (int m : {1, 2, 3, 4, 5})
    for (Neighbourhood nb : {Neighbourhood::k6, Neighbourhood::k26, Neighbourhood::kBall})
      for (bool ground : {false, true}) out.push_back({m, nb, ground});
  for (int m : {1, 2, 3})
    for (Neighbourhood nb : {Neighbourhood::k6, Neighbourhood::kBall})
      for (bool ground : {false, true}) out.push_back({m, nb, ground, /*reference=*/true});
  for (int m : {1, 2})
    for (Neighbourhood nb : {Neighbourhood::k6, Neighbourhood::kBall})
      for (bool reference : {false, true})
        for (int clearance : {0, 1}) out.push_back({m, nb, false, reference, clearance});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Maps, ChangedCells, ::testing::ValuesIn(AllConfigs()), Name);

}  // namespace
}  // namespace riskplan::maps
