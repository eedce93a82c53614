// VoxelGrid's one-byte-per-cell palette and DenseRiskMap's per-code risk cache, each against a
// plain reference: a float and a known flag per cell, and the risk formula evaluated afresh.
#include "riskplan/core/voxel_grid.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan {
namespace {

// What a grid holds, stored the obvious way.
struct PlainGrid {
  std::vector<float> occupancy;
  std::vector<bool> known;
  explicit PlainGrid(std::size_t n) : occupancy(n, 0.0f), known(n, false) {}
};

void ExpectSame(const VoxelGrid& grid, const PlainGrid& plain, const std::string& when) {
  for (std::size_t i = 0; i < plain.known.size(); ++i) {
    const CellId c = static_cast<CellId>(i);
    ASSERT_EQ(grid.IsKnown(c), plain.known[i]) << when << ", cell " << i;
    const float expected = plain.known[i] ? plain.occupancy[i] : 0.0f;
    ASSERT_EQ(std::bit_cast<std::uint32_t>(grid.Occupancy(c)),
              std::bit_cast<std::uint32_t>(expected))
        << when << ", cell " << i;
  }
}

// Random SetKnown / SetUnknown over `distinct` occupancy values, checked after every step.
void RunRandomEdits(int distinct, int steps, std::uint32_t seed, VoxelGrid* grid,
                    PlainGrid* plain) {
  std::mt19937 rng(seed);
  const std::size_t n = plain->known.size();
  std::uniform_int_distribution<std::size_t> cell(0, n - 1);
  std::uniform_int_distribution<int> value(0, distinct - 1);
  for (int s = 0; s < steps; ++s) {
    const std::size_t i = cell(rng);
    if (rng() % 5 == 0) {
      grid->SetUnknown(static_cast<CellId>(i));
      plain->known[i] = false;
      plain->occupancy[i] = 0.0f;
    } else {
      const float v = static_cast<float>(value(rng)) / static_cast<float>(distinct);
      grid->SetKnown(static_cast<CellId>(i), v);
      plain->known[i] = true;
      plain->occupancy[i] = v;
    }
  }
  ExpectSame(*grid, *plain, "after " + std::to_string(steps) + " edits");
}

TEST(VoxelGrid, FewDistinctValuesTakeOneBytePerCell) {
  const GridGeometry g(10, 8, 6, 1.0);
  VoxelGrid grid(g);
  PlainGrid plain(static_cast<std::size_t>(g.NumCells()));
  RunRandomEdits(/*distinct=*/40, /*steps=*/5000, /*seed=*/1, &grid, &plain);
  EXPECT_FALSE(grid.wide());
  EXPECT_EQ(grid.CellBytes(), static_cast<std::size_t>(g.NumCells()));
}

TEST(VoxelGrid, ManyDistinctValuesWidenAndKeepEveryValue) {
  const GridGeometry g(30, 30, 2, 1.0);
  VoxelGrid grid(g);
  PlainGrid plain(static_cast<std::size_t>(g.NumCells()));
  RunRandomEdits(/*distinct=*/1000, /*steps=*/4000, /*seed=*/2, &grid, &plain);
  EXPECT_TRUE(grid.wide());
  // FillKnown starts over at one byte per cell.
  grid.FillKnown(0.25f);
  plain = PlainGrid(plain.known.size());
  plain.known.assign(plain.known.size(), true);
  plain.occupancy.assign(plain.occupancy.size(), 0.25f);
  EXPECT_FALSE(grid.wide());
  ExpectSame(grid, plain, "after FillKnown");
}

TEST(VoxelGrid, ValuesNoCellHoldsAnyMoreAreReusedRatherThanWidening) {
  // Every cell is rewritten many times with ever new values, but at most 100 are in use at once.
  const GridGeometry g(10, 10, 1, 1.0);
  VoxelGrid grid(g);
  PlainGrid plain(100);
  for (int round = 0; round < 30; ++round) {
    for (std::size_t i = 0; i < 100; ++i) {
      const float v = static_cast<float>(round * 100 + static_cast<int>(i)) / 4096.0f;
      grid.SetKnown(static_cast<CellId>(i), v);
      plain.known[i] = true;
      plain.occupancy[i] = v;
    }
    ExpectSame(grid, plain, "round " + std::to_string(round));
  }
  EXPECT_FALSE(grid.wide());
}

TEST(VoxelGrid, EqualityComparesContentsNotStorage) {
  const GridGeometry g(20, 20, 1, 1.0);
  VoxelGrid a(g), b(g);
  PlainGrid pa(400), pb(400);
  // b goes wide on 400 distinct values; a holds the same final contents at one byte per cell.
  for (std::size_t i = 0; i < 400; ++i) b.SetKnown(static_cast<CellId>(i), 1.0f / (i + 2.0f));
  for (std::size_t i = 0; i < 400; ++i) {
    const float v = i % 2 == 0 ? 0.0f : 1.0f;
    a.SetKnown(static_cast<CellId>(i), v);
    b.SetKnown(static_cast<CellId>(i), v);
  }
  ASSERT_TRUE(b.wide());
  ASSERT_FALSE(a.wide());
  EXPECT_TRUE(a == b);
  b.SetKnown(7, 0.5f);
  EXPECT_FALSE(a == b);
  b.SetKnown(7, 1.0f);
  EXPECT_TRUE(a == b);
  b.SetUnknown(8);
  EXPECT_FALSE(a == b);
  // Known with occupancy 0 and unknown differ.
  VoxelGrid c(g), d(g);
  c.SetKnown(3, 0.0f);
  EXPECT_FALSE(c == d);
}

// Risk() and Finalize() against the formula evaluated afresh for every cell before and after.
// `edits` random SetKnown / SetUnknown per batch over `distinct` occupancy values.
void CheckUpdatesAgainstFreshRisk(const GridGeometry& g, const RiskModelOptions& options,
                                  int distinct, int batches, int edits, bool expect_by_code,
                                  std::uint32_t seed) {
  VoxelGrid start(g);
  start.FillKnown(0.0f);
  start.SetKnown(g.Id(4, 3, 2), 1.0f);
  DenseRiskMap map(start, options);
  EXPECT_EQ(map.caches_by_code(), expect_by_code);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<CellId> cell(0, g.NumCells() - 1);
  std::uniform_int_distribution<int> value(0, distinct - 1);
  std::vector<float> before(static_cast<std::size_t>(g.NumCells()));
  for (int batch = 0; batch < batches; ++batch) {
    for (CellId c = 0; c < g.NumCells(); ++c) before[static_cast<std::size_t>(c)] = map.Risk(c);
    for (int k = 0; k < edits; ++k) {
      const CellId c = cell(rng);
      if (rng() % 4 == 0) {
        map.SetUnknown(c);
      } else {
        map.SetKnown(c, static_cast<float>(value(rng)) / static_cast<float>(distinct));
      }
    }
    const std::vector<CellId> changed = map.Finalize();
    std::vector<CellId> expected;
    for (CellId c = 0; c < g.NumCells(); ++c) {
      const float fresh = map.ComputeRisk(c);
      ASSERT_EQ(map.Risk(c), fresh) << "batch " << batch << ", cell " << c;
      if (fresh != before[static_cast<std::size_t>(c)]) expected.push_back(c);
    }
    ASSERT_EQ(changed, expected) << "batch " << batch;
  }
}

// The smallest grid that DenseRiskMap caches per code.
GridGeometry LargeGrid() {
  const GridGeometry g(128, 128, 128, 1.0);
  EXPECT_GE(g.NumCells(), DenseRiskMap::kMinCellsForCodeCache);
  return g;
}

TEST(DenseRiskMap, OwnEvidenceRiskOfALargeGridIsCachedPerCodeAndStaysExactUnderUpdates) {
  CheckUpdatesAgainstFreshRisk(LargeGrid(), RiskModelOptions{}, /*distinct=*/8, /*batches=*/6,
                               /*edits=*/40, /*expect_by_code=*/true, 3);
}

TEST(DenseRiskMap, PerCodeCacheSurvivesTheGridWidening) {
  // 600 edits over 100000 values overflow the palette in the first batch: the map moves to a
  // risk per cell and goes on reporting exactly the changed cells.
  CheckUpdatesAgainstFreshRisk(LargeGrid(), RiskModelOptions{}, /*distinct=*/100000,
                               /*batches=*/3, /*edits=*/600, /*expect_by_code=*/true, 4);
}

TEST(DenseRiskMap, SmallGridsNeighbourhoodsAndLayeredPriorsCacheEveryCell) {
  const GridGeometry small(9, 7, 5, 1.0);
  CheckUpdatesAgainstFreshRisk(small, RiskModelOptions{}, 8, 40, 12, /*expect_by_code=*/false, 5);
  CheckUpdatesAgainstFreshRisk(small, RiskModelOptions::Thesis(), 8, 40, 12, false, 6);
  CheckUpdatesAgainstFreshRisk(small, RiskModelOptions::Reference(), 8, 40, 12, false, 7);
  CheckUpdatesAgainstFreshRisk(LargeGrid(), RiskModelOptions::Thesis(), 8, 2, 12, false, 8);
}

}  // namespace
}  // namespace riskplan
