// The cell-risk formula's two presets on cells computed by hand (docs/risk_model.md), and the
// worked values the reference implementation's documentation gives for its defaults.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan {
namespace {

// 5 x 5 cells of 1 m, 10 layers from the ground: the reference's planning grid.
GridGeometry Grid() { return GridGeometry(5, 5, 10, 1.0, Point3{0, 0, 0}); }

CellEvidence Unknown() { return CellEvidence{}; }
CellEvidence Seen(float p, bool hit = false) { return CellEvidence{true, p, hit}; }

// The reference's altitude table, by metre.
constexpr double kTable[] = {1.0,   0.2,   0.1333, 0.1,    0.0833, 0.05,
                             0.033, 0.025, 0.0166, 0.0125, 0.001};

TEST(ReferenceRisk, UnknownSpaceCostsWhatTheReferenceDocumentsPerMetre) {
  const CellRiskFormula f(RiskModelOptions::Reference(), Grid());
  std::vector<CellEvidence> all(static_cast<std::size_t>(Grid().NumCells()));
  auto at = [&](CellId id) { return all[static_cast<std::size_t>(id)]; };
  // Layer 2 (2-3 m): own = 0.005 prior(round(2 + 0.5) = 3) = 0.005 x 0.1; the neighbourhood is
  // the centre and 4 sides at the same prior, the cell above at 0.0833, the one below at 0.1333.
  const double own = 0.005 * kTable[3];
  const double sum = 5 * own + 0.005 * kTable[4] + 0.005 * kTable[2];
  const float r = f.Risk(Cell{2, 2, 2}, at);
  EXPECT_NEAR(r, own + sum, 1e-7);
  EXPECT_NEAR(500.0 * r, 2.04, 0.005);  // "about 2.04 at z = 2"
  // Layer 4: "1.04".
  const double own4 = 0.005 * kTable[5];
  EXPECT_NEAR(500.0 * f.Risk(Cell{2, 2, 4}, at),
              500.0 * (own4 + 5 * own4 + 0.005 * kTable[6] + 0.005 * kTable[4]), 1e-4);
  EXPECT_NEAR(500.0 * f.Risk(Cell{2, 2, 4}, at), 1.04, 0.005);
  // The heuristic's per-cell value is the same formula in unknown space.
  EXPECT_NEAR(f.UnknownRisk(2), r, 1e-7);
}

TEST(ReferenceRisk, ObservedObstacleTermIsThePosteriorWithThePrior) {
  const CellRiskFormula f(RiskModelOptions::Reference(), Grid());
  // One hit (p = 0.9): posterior prior p / (prior p + (1 - prior)(1 - p) + 1e-4).
  auto post = [](double prior, double p) {
    return prior * p / (prior * p + (1 - prior) * (1 - p) + 1e-4);
  };
  EXPECT_NEAR(f.OwnTerm(Seen(0.9f, true), 2), post(kTable[3], 0.9f), 1e-6);
  EXPECT_NEAR(f.OwnTerm(Seen(0.9f, true), 2), 0.50, 0.005);    // "0.50 at 2 m"
  EXPECT_NEAR(f.OwnTerm(Seen(0.9f, true), 5), 0.23, 0.005);    // "0.23 at 5 m"
  EXPECT_NEAR(f.OwnTerm(Seen(0.9f, true), 8), 0.10, 0.005);    // "0.10 at 8 m"
  EXPECT_NEAR(f.OwnTerm(Seen(0.9f, true), 9), 0.009, 0.0005);  // "0.009 from 9 m up"
  // Seen free (p = 0.12): the explore penalty applies.
  EXPECT_NEAR(f.OwnTerm(Seen(0.12f), 2), 0.005 * post(kTable[3], 0.12f), 1e-8);
  // Ever hit counts as an obstacle even after misses brought p below 0.5.
  EXPECT_NEAR(f.OwnTerm(Seen(0.3f, true), 2), post(kTable[3], 0.3f), 1e-6);
  EXPECT_NEAR(f.OwnTerm(Seen(0.3f, false), 2), 0.005 * post(kTable[3], 0.3f), 1e-8);
}

TEST(ReferenceRisk, ObstaclesAndTheGroundAreNeverLegal) {
  const CellRiskFormula f(RiskModelOptions::Reference(), Grid());
  std::vector<CellEvidence> all(static_cast<std::size_t>(Grid().NumCells()));
  auto at = [&](CellId id) { return all[static_cast<std::size_t>(id)]; };
  // The ground layer (0-1 m) has own risk 1; the layer above sees it in its neighbourhood with
  // p_n = 1, so nothing below 2 m is legal under the 0.2 ceiling.
  EXPECT_EQ(f.OwnTerm(Unknown(), 0), 1.0f);
  EXPECT_GE(f.Risk(Cell{2, 2, 1}, at), 1.0f);
  EXPECT_LT(f.Risk(Cell{2, 2, 2}, at), 0.2f);
  // A wall voxel seen once at 9 m has a posterior of 0.009, but the obstacle floor keeps it >= 1.
  const Cell wall{2, 2, 9};
  all[static_cast<std::size_t>(Grid().Id(wall))] = Seen(0.9f, true);
  EXPECT_LT(f.OwnTerm(Seen(0.9f, true), 9), 0.01f);
  EXPECT_GE(f.Risk(wall, at), 1.0f);
  // Without the clearance (the preset), its face neighbour carries p_n x 0.009 more than before:
  // still legal.
  const Cell side{3, 2, 9};
  std::vector<CellEvidence> none(all.size());
  auto empty = [&](CellId id) { return none[static_cast<std::size_t>(id)]; };
  EXPECT_FALSE(RiskModelOptions::Reference().obstacle_clearance);
  EXPECT_NEAR(f.Risk(side, at) - f.Risk(side, empty),
              f.OwnTerm(Seen(0.9f, true), 9) - f.OwnTerm(Unknown(), 9), 1e-7);
  EXPECT_LT(f.Risk(side, at), 0.2f);
  // The clearance closes it; the terms themselves stay as they were.
  RiskModelOptions with_clearance = RiskModelOptions::Reference();
  with_clearance.obstacle_clearance = true;
  const CellRiskFormula h(with_clearance, Grid());
  EXPECT_GE(h.Risk(side, at), 1.0f);
  EXPECT_EQ(f.OwnTerm(Seen(0.12f), 9), h.OwnTerm(Seen(0.12f), 9));
  RiskModelOptions no_floor = RiskModelOptions::Reference();
  no_floor.obstacle_floor = false;
  const CellRiskFormula g(no_floor, Grid());
  EXPECT_LT(g.Risk(wall, at), 0.2f);  // the reference's defect, without the floor
}

TEST(ReferenceRisk, TheClearanceClosesEveryNeighbourOfAnObstacleWhateverTheNeighbourRisk) {
  const GridGeometry grid = Grid();
  std::vector<CellEvidence> all(static_cast<std::size_t>(grid.NumCells()));
  auto at = [&](CellId id) { return all[static_cast<std::size_t>(id)]; };
  const Cell wall{2, 2, 5};
  all[static_cast<std::size_t>(grid.Id(wall))] = Seen(0.9f, true);
  for (double p_n : {0.0, 0.05, 1.0}) {
    RiskModelOptions o = RiskModelOptions::Reference();
    o.neighbour_risk = p_n;
    o.obstacle_clearance = true;
    const CellRiskFormula f(o, grid);
    RiskModelOptions open = o;
    open.obstacle_clearance = false;
    const CellRiskFormula g(open, grid);
    for (CellId id = 0; id < grid.NumCells(); ++id) {
      const Cell c = grid.CellOf(id);
      const int d = std::abs(c.x - wall.x) + std::abs(c.y - wall.y) + std::abs(c.z - wall.z);
      if (d == 1) {
        // The six faces: at least 1, above every ceiling.
        EXPECT_GE(f.Risk(c, at), 1.0f) << "p_n " << p_n << " cell " << ToString(c);
      } else {
        // Everywhere else (the wall itself has its floor) the clearance changes nothing.
        EXPECT_EQ(f.Risk(c, at), g.Risk(c, at)) << "p_n " << p_n << " cell " << ToString(c);
      }
    }
  }
}

TEST(ThesisRisk, OccupancyPlusNeighboursOccupancyAndThePriorForUnknownCells) {
  const CellRiskFormula f(RiskModelOptions::Thesis(), Grid());
  std::vector<CellEvidence> all(static_cast<std::size_t>(Grid().NumCells()));
  auto at = [&](CellId id) { return all[static_cast<std::size_t>(id)]; };
  const GridGeometry g = Grid();
  // Known cell of occupancy 0.3 with one known face neighbour at 0.9 and one at 0.12; the other
  // faces are unknown and add nothing: 0.3 + 0.1 (0.9 + 0.12).
  all[static_cast<std::size_t>(g.Id(2, 2, 3))] = Seen(0.3f);
  all[static_cast<std::size_t>(g.Id(3, 2, 3))] = Seen(0.9f);
  all[static_cast<std::size_t>(g.Id(2, 2, 4))] = Seen(0.12f);
  EXPECT_NEAR(f.Risk(Cell{2, 2, 3}, at), 0.3 + 0.1 * (0.9 + 0.12), 1e-6);
  // Unknown cell at 5-6 m: its prior (no shift), 0.05; its known neighbour at 0.3 is not adjacent.
  EXPECT_NEAR(f.Risk(Cell{0, 0, 5}, at), kTable[5], 1e-7);
  // Lowest layer: the prior 1.0 plus the ground below, occupied: 1 + 0.1.
  EXPECT_NEAR(f.Risk(Cell{0, 0, 0}, at), 1.0 + 0.1, 1e-6);
  // Fig. 5.1's values are there to choose.
  RiskModelOptions fig = RiskModelOptions::Thesis();
  fig.height_prior = HeightPrior::ThesisFigure51();
  const CellRiskFormula f51(fig, Grid());
  EXPECT_NEAR(f51.UnknownRisk(4), 0.5, 1e-7);
}

// DenseRiskMap computes through the same formula: its cached risks equal the formula's.
TEST(ReferenceRisk, DenseMapCachesTheFormula) {
  const GridGeometry g = Grid();
  VoxelGrid grid(g);
  grid.SetKnown(g.Id(1, 1, 2), 0.9f);
  grid.SetKnown(g.Id(2, 1, 2), 0.12f);
  DenseRiskMap map(grid, RiskModelOptions::Reference());
  const CellRiskFormula f(RiskModelOptions::Reference(), g);
  auto at = [&](CellId id) { return grid.IsKnown(id) ? Seen(grid.Occupancy(id)) : Unknown(); };
  for (CellId id = 0; id < g.NumCells(); ++id) {
    EXPECT_EQ(map.Risk(id), f.Risk(g.CellOf(id), at)) << "cell " << id;
  }
  EXPECT_EQ(map.PriorRisk(2), f.UnknownRisk(2));
}

}  // namespace
}  // namespace riskplan
