// D* Lite and Anytime D* on the pose graph under sensor-sized change batches: an agent senses a
// ball around its start in a changing true map, so one NotifyCellsChanged call holds walls of
// newly blocked cells that share source cells, cells that only changed risk, and cells that opened
// again, all at once. Oracle after every repair: a fresh Dijkstra on the current map (equal cost
// for exact answers, within the bound for bounded ones), a valid path, and D* Lite's invariants
// (every maintained rhs equals the lookahead over the current edges).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "riskplan/planners/anytime_dstar.h"
#include "riskplan/planners/dstar_lite.h"
#include "riskplan/planners/internal/endpoints.h"
#include "tests/support/change_sequences.h"
#include "tests/support/graph_cases.h"

namespace riskplan {
namespace {

using Graph = PoseGraph<DenseRiskMap>;
using testing::ExpectValidPath;
using testing::FreshCost;
using testing::RelativelyEqual;

// Copies the truth within `radius` of `center` into `believed`; returns the changed cells.
std::vector<CellId> Sense(const VoxelGrid& truth, DenseRiskMap& believed, const Cell& center,
                          int radius) {
  const GridGeometry& g = truth.geometry();
  for (int dz = -radius; dz <= radius; ++dz)
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx) {
        if (dx * dx + dy * dy + dz * dz > radius * radius) continue;
        const Cell c{center.x + dx, center.y + dy, center.z + dz};
        if (!g.Contains(c)) continue;
        const CellId id = g.Id(c);
        if (truth.IsKnown(id)) {
          believed.SetKnown(id, truth.Occupancy(id));
        } else {
          believed.SetUnknown(id);
        }
      }
  return believed.Finalize();
}

// Sets a random box of the truth near `near` to occupied, free or risky: a wall appears, a gap
// opens, or the risk of a region changes.
void ChangeTruth(VoxelGrid& truth, const Cell& near, std::mt19937_64& rng) {
  const GridGeometry& g = truth.geometry();
  const Cell lo{near.x + static_cast<int>(rng() % 7) - 3, near.y + static_cast<int>(rng() % 7) - 3,
                near.z + static_cast<int>(rng() % 3) - 1};
  const Cell size{1 + static_cast<int>(rng() % 3), 1 + static_cast<int>(rng() % 3),
                  1 + static_cast<int>(rng() % 2)};
  const float value = rng() % 3 == 0 ? 0.0f : rng() % 2 == 0 ? 1.0f : 0.2f;
  for (int z = lo.z; z < lo.z + size.z; ++z)
    for (int y = lo.y; y < lo.y + size.y; ++y)
      for (int x = lo.x; x < lo.x + size.x; ++x) {
        if (g.Contains(Cell{x, y, z})) truth.SetKnown(g.Id(x, y, z), value);
      }
}

struct SensingStats {
  int repairs = 0;
  int nontrivial = 0;
  int batches_over_20_cells = 0;
  std::int64_t lookaheads_waited = 0;  // source cells whose recomputation waited
  std::int64_t waits_processed = 0;    // batches of waiting cells or lookaheads processed
};

// One navigation of `steps` sensing repairs; `make(graph, query, rng)` returns the planner,
// `check(planner)` verifies its internals after every Solve.
template <class Make, class Check>
void RunSensingSequence(std::uint64_t seed, int steps, Make&& make, Check&& check,
                        SensingStats* stats) {
  testing::RandomMapOptions o = testing::RiskyMapOptions(10, 10, 4);
  VoxelGrid truth = testing::RandomGrid(o, seed);
  DenseRiskMap believed(VoxelGrid(truth.geometry()), o.risk);  // all unknown at first
  Graph graph(believed, testing::FullCostModel());
  std::mt19937_64 rng(seed * 7919 + 3);
  SearchQuery q;
  q.start = testing::RandomEnterableCell(graph, rng);
  q.goal = testing::RandomEnterableCell(graph, rng);
  q.start_heading = static_cast<int>(rng() % kNumHeadings);
  truth.SetKnown(believed.geometry().Id(q.start), 0.0f);
  auto planner = make(graph, q, rng);
  for (int step = 0; step <= steps; ++step) {
    if (rng() % 3 == 0) ChangeTruth(truth, planner->query().start, rng);
    const std::vector<CellId> changed =
        Sense(truth, believed, planner->query().start, 2 + static_cast<int>(rng() % 2));
    if (changed.size() > 20) ++stats->batches_over_20_cells;
    planner->NotifyCellsChanged(changed);
    const SearchQuery cur = planner->query();
    const SearchSummary s = planner->Solve();
    ++stats->repairs;
    if (step > 0 && s.expansions > 0) ++stats->nontrivial;
    stats->lookaheads_waited += s.deferred_lookaheads;
    stats->waits_processed += s.deferred_processed;
    SCOPED_TRACE("seed " + std::to_string(seed) + " step " + std::to_string(step) + ": " +
                 s.BriefReport());
    check(*planner);
    SearchSummary f;
    double oracle = std::numeric_limits<double>::infinity();
    if (internal::ValidateQuery(graph, cur, &f)) {
      oracle = FreshCost(graph, cur.start, cur.start_heading, cur.goal);
      f.status = std::isinf(oracle) ? SearchStatus::kNoPath : SearchStatus::kSolved;
    }
    ASSERT_EQ(s.status, f.status) << f.message;
    if (s.status != SearchStatus::kSolved) {
      if (f.status == SearchStatus::kInvalidStart) return;
      continue;
    }
    if (s.quality == ResultQuality::kExact) {
      EXPECT_TRUE(RelativelyEqual(s.cost, oracle)) << s.cost << " vs oracle " << oracle;
    } else {
      EXPECT_LE(s.cost, s.suboptimality_bound * oracle * (1.0 + 1e-9) + 1e-9);
      EXPECT_GE(s.cost, oracle * (1.0 - 1e-9) - 1e-9);
    }
    ExpectValidPath(graph, s, cur.start, cur.start_heading, cur.goal);
    if (::testing::Test::HasFailure() || s.vertices.size() < 2) return;
    const std::size_t k = std::min<std::size_t>(s.vertices.size() - 1, 1 + rng() % 2);
    planner->MoveStart(s.path[k], Graph::HeadingOf(s.vertices[k]));
  }
}

TEST(PoseSensingRepair, DStarLiteMatchesFreshSearchAfterEverySensorBatch) {
  SensingStats stats;
  auto make = [](const Graph& g, const SearchQuery& q, std::mt19937_64& rng) {
    auto d = std::make_unique<DStarLite<Graph>>(g);
    DStarLiteOptions o;
    const std::uint64_t r = rng();
    o.use_heuristic = r % 4 != 0;
    o.tie_breaking = static_cast<TieBreaking>((r / 4) % 3);
    d->Initialize(q, o);
    return d;
  };
  auto check = [](const DStarLite<Graph>& d) {
    std::string error;
    EXPECT_TRUE(d.CheckInvariants(&error)) << error;
  };
  for (std::uint64_t seed = 0; seed < 150 && !HasFailure(); ++seed) {
    RunSensingSequence(seed, 15, make, check, &stats);
  }
  // The batches this test exists for, and repairs that had work to do.
  EXPECT_GT(stats.batches_over_20_cells, stats.repairs / 4);
  EXPECT_GT(4 * stats.nontrivial, stats.repairs / 4);
  // Lookaheads that waited (internal/incremental_core.h, "Waiting lookaheads") and waits the
  // search later reached: both were exercised, and every repair above matched the oracle.
  EXPECT_GT(stats.lookaheads_waited, 0);
  EXPECT_GT(stats.waits_processed, 0);
}

TEST(PoseSensingRepair, AnytimeDStarStaysWithinItsBoundAfterEverySensorBatch) {
  SensingStats stats;
  auto make = [](const Graph& g, const SearchQuery& q, std::mt19937_64& rng) {
    auto d = std::make_unique<AnytimeDStar<Graph>>(g);
    AnytimeOptions o;
    o.weight_schedule = rng() % 2 == 0 ? std::vector<double>{2.0, 1.0} : std::vector<double>{3.0};
    d->Initialize(q, o);
    return d;
  };
  for (std::uint64_t seed = 500; seed < 580 && !HasFailure(); ++seed) {
    RunSensingSequence(
        seed, 12, make, [](const auto&) {}, &stats);
  }
  EXPECT_GT(stats.batches_over_20_cells, stats.repairs / 4);
}

}  // namespace
}  // namespace riskplan
