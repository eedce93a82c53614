// D* Lite after any sequence of map changes and start moves must match a fresh search on the
// current map (docs/design.md section 6), on every graph type, with valid paths; plus edge cases:
// blocked goal, occupied start, repeated changes at one cell, a change far from the path, a cost
// model change, a grown map, an interrupted repair.
#include "riskplan/planners/dstar_lite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "riskplan/planners/best_first_search.h"
#include "tests/support/change_sequences.h"
#include "tests/support/graph_cases.h"
#include "tests/support/replanning_sequence.h"

namespace riskplan {
namespace {

using testing::ExpectValidPath;
using testing::FreshCost;
using testing::RelativelyEqual;

template <class Case>
class DStarLiteProperty : public ::testing::Test {
 protected:
  using Graph = typename Case::Graph;
  static auto Make() {
    return [](const Graph& g, const SearchQuery& q, std::mt19937_64& rng) {
      auto d = std::make_unique<DStarLite<Graph>>(g);
      DStarLiteOptions o;
      const std::uint64_t r = rng();
      o.use_heuristic = r % 4 != 0;
      o.tie_breaking = static_cast<TieBreaking>((r / 4) % 3);  // every rule must stay exact
      o.defer_distant_changes = (r / 12) % 4 != 0;             // waiting changes too
      d->Initialize(q, o);
      return d;
    };
  }
};

// Small maps for the many sequences, the contract tests' maps for a few longer ones.
template <class Small, class Large>
struct CasePair {
  using SmallCase = Small;
  using LargeCase = Large;
  using Graph = typename Small::Graph;
};
using Cases = ::testing::Types<CasePair<testing::Small2D, testing::Case2D>,
                               CasePair<testing::Small3D10, testing::Case3D<Connectivity::k10>>,
                               CasePair<testing::Small3D26, testing::Case3D<Connectivity::k26>>,
                               CasePair<testing::SmallPose, testing::CasePose>>;
TYPED_TEST_SUITE(DStarLiteProperty, Cases);

TYPED_TEST(DStarLiteProperty, RandomChangeSequencesMatchFreshSearch) {
  testing::SequenceStats stats;
  for (std::uint64_t seed = 0; seed < 1000 && !this->HasFailure(); ++seed) {
    testing::RunReplanningSequence<typename TypeParam::SmallCase>(seed, 8, this->Make(),
                                                                  testing::NoCheck(), &stats);
  }
  stats.Record(*this);
  EXPECT_GT(stats.repairs, 4000);
  stats.ExpectCoverage();
}

TYPED_TEST(DStarLiteProperty, LongerSequencesOnLargerMapsMatchFreshSearch) {
  testing::SequenceStats stats;
  for (std::uint64_t seed = 0; seed < 60 && !this->HasFailure(); ++seed) {
    testing::RunReplanningSequence<typename TypeParam::LargeCase>(seed, 12, this->Make(),
                                                                  testing::NoCheck(), &stats);
  }
  stats.Record(*this);
  stats.ExpectCoverage();
}

template <class Case>
class DStarLiteTies : public DStarLiteProperty<Case> {};
using TieCases =
    ::testing::Types<testing::TieHeavy2D, testing::TieHeavy3D26, testing::TieHeavyPose>;
TYPED_TEST_SUITE(DStarLiteTies, TieCases);

// Keys that tie mathematically differ in their last bits; the termination test must not let
// that noise skip a stale vertex whose key ties with the start's (found on MovingAI maps).
TYPED_TEST(DStarLiteTies, ExactCostTiesDoNotEndTheRepairEarly) {
  testing::SequenceStats stats;
  for (std::uint64_t seed = 0; seed < 300 && !this->HasFailure(); ++seed) {
    testing::RunReplanningSequence<TypeParam>(seed, 12, this->Make(), testing::NoCheck(), &stats);
  }
  stats.Record(*this);
  // 5 %: sparse obstacles on a unit-cost map, and since the change processing leaves changes that
  // no g-value depends on (and blocked cells' own vertices) alone, few repairs expand anything
  // (3-D 26: 134 of 1508; it was 216 of 1514 when every affected vertex was recomputed).
  stats.ExpectCoverage(/*min_nontrivial_percent=*/5);
}

TYPED_TEST(DStarLiteProperty, InvariantsHoldAfterEveryCall) {
  testing::SequenceStats stats;
  auto check = [](const auto& d) {
    std::string error;
    EXPECT_TRUE(d.CheckInvariants(&error)) << error;
  };
  for (std::uint64_t seed = 1000; seed < 1060 && !this->HasFailure(); ++seed) {
    testing::RunReplanningSequence<typename TypeParam::SmallCase>(seed, 8, this->Make(), check,
                                                                  &stats);
  }
}

// D* Lite reuses the previous path's still valid goal-side part and its cost breakdown
// (internal/path_cache.h). Oracle: the breakdown summed edge by edge over the reported vertices,
// and their cells, after every repair of the random sequences (whose cost and validity
// RunReplanningSequence checks against Dijkstra).
template <class Graph>
class BreakdownChecked {
 public:
  explicit BreakdownChecked(const Graph& g) : d_(g) {}
  void Initialize(const SearchQuery& q, const DStarLiteOptions& o) { d_.Initialize(q, o); }
  SearchSummary Solve() {
    SearchSummary s = d_.Solve();
    if (s.status == SearchStatus::kSolved) {
      SearchSummary fresh;
      internal::FillPath(d_.graph(), s.vertices, &fresh);
      EXPECT_EQ(fresh.path, s.path);
      const CostBreakdown& a = fresh.breakdown;
      const CostBreakdown& b = s.breakdown;
      for (auto [x, y] : {std::pair{a.horizontal_meters, b.horizontal_meters},
                          {a.up_meters, b.up_meters},
                          {a.down_meters, b.down_meters},
                          {a.distance_cost, b.distance_cost},
                          {a.turn_cost, b.turn_cost},
                          {a.expected_failures, b.expected_failures},
                          {a.failure_probability, b.failure_probability},
                          {a.risk_cost, b.risk_cost},
                          {a.total, b.total}}) {
        EXPECT_TRUE(RelativelyEqual(x, y)) << x << " vs " << y << ": " << b.ToString();
      }
    }
    return s;
  }
  void MoveStart(const Cell& c, int heading) { d_.MoveStart(c, heading); }
  void NotifyCellsChanged(std::span<const CellId> cells) { d_.NotifyCellsChanged(cells); }
  const SearchQuery& query() const { return d_.query(); }

 private:
  DStarLite<Graph> d_;
};

TYPED_TEST(DStarLiteProperty, ReusedPathsReportTheBreakdownOfTheirEdges) {
  using Graph = typename TypeParam::Graph;
  testing::SequenceStats stats;
  auto make = [](const Graph& g, const SearchQuery& q, std::mt19937_64&) {
    auto d = std::make_unique<BreakdownChecked<Graph>>(g);
    d->Initialize(q, DStarLiteOptions{});
    return d;
  };
  for (std::uint64_t seed = 2000; seed < 2100 && !this->HasFailure(); ++seed) {
    testing::RunReplanningSequence<typename TypeParam::LargeCase>(seed, 10, make,
                                                                  testing::NoCheck(), &stats);
  }
  EXPECT_GT(stats.repairs, 500);
}

// --- Edge cases, on a 2-D open field and on the pose graph.
// ---------------------------------------

DenseRiskMap OpenField(int nx, int ny, int nz) {
  VoxelGrid grid(GridGeometry(nx, ny, nz, 1.0));
  grid.FillKnown(0.0f);
  return DenseRiskMap(grid, RiskModelOptions{});
}

template <class Graph>
double Oracle(const Graph& g, const SearchQuery& q) {
  return FreshCost(g, q.start, q.start_heading, q.goal);
}

TEST(DStarLite, FirstSolveMatchesFreshSearchAndSecondSolveDoesNoWork) {
  DenseRiskMap map = testing::RandomMap(testing::CasePose::MapOptions(), 5);
  auto graph = testing::CasePose::Make(map);
  std::mt19937_64 rng(5);
  SearchQuery q{testing::RandomEnterableCell(*graph, rng), 3,
                testing::RandomEnterableCell(*graph, rng)};
  DStarLite dstar(*graph);
  dstar.Initialize(q, {});
  const SearchSummary a = dstar.Solve();
  ASSERT_EQ(a.status, SearchStatus::kSolved) << a.message;
  EXPECT_TRUE(a.reinitialized);
  EXPECT_TRUE(RelativelyEqual(a.cost, Oracle(*graph, q)));
  const SearchSummary b = dstar.Solve();
  EXPECT_FALSE(b.reinitialized);
  EXPECT_EQ(b.expansions, 0);
  EXPECT_EQ(b.HeapOperations(), 0);
  EXPECT_EQ(a.vertices, b.vertices);
}

TEST(DStarLite, GoalBecomesBlockedThenFreeAgain) {
  DenseRiskMap map = OpenField(20, 20, 1);
  GridGraph2D<DenseRiskMap> graph(map, testing::FullCostModel(), 0);
  SearchQuery q{Cell{2, 2, 0}, kAnyHeading, Cell{15, 12, 0}};
  DStarLite dstar(graph);
  dstar.Initialize(q, {});
  ASSERT_EQ(dstar.Solve().status, SearchStatus::kSolved);
  const CellId goal = map.geometry().Id(q.goal);
  map.SetKnown(goal, 1.0f);
  dstar.NotifyCellsChanged(map.Finalize());
  const SearchSummary blocked = dstar.Solve();
  EXPECT_EQ(blocked.status, SearchStatus::kInvalidGoal);
  EXPECT_NE(blocked.message.find("blocked"), std::string::npos) << blocked.message;
  map.SetKnown(goal, 0.0f);
  dstar.NotifyCellsChanged(map.Finalize());
  const SearchSummary again = dstar.Solve();
  ASSERT_EQ(again.status, SearchStatus::kSolved);
  EXPECT_FALSE(again.reinitialized);
  EXPECT_TRUE(RelativelyEqual(again.cost, Oracle(graph, q)));
}

TEST(DStarLite, GoalEnclosedGivesNoPathAndOpeningAWallFindsIt) {
  DenseRiskMap map = OpenField(20, 20, 1);
  GridGraph2D<DenseRiskMap> graph(map, CostModelOptions::Distance(), 0);
  SearchQuery q{Cell{2, 2, 0}, kAnyHeading, Cell{15, 12, 0}};
  DStarLite dstar(graph);
  dstar.Initialize(q, {});
  ASSERT_EQ(dstar.Solve().status, SearchStatus::kSolved);
  const GridGeometry& geo = map.geometry();
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (dx || dy) map.SetKnown(geo.Id(15 + dx, 12 + dy, 0), 1.0f);
  dstar.NotifyCellsChanged(map.Finalize());
  EXPECT_EQ(dstar.Solve().status, SearchStatus::kNoPath);
  map.SetKnown(geo.Id(14, 12, 0), 0.0f);
  dstar.NotifyCellsChanged(map.Finalize());
  const SearchSummary s = dstar.Solve();
  ASSERT_EQ(s.status, SearchStatus::kSolved);
  EXPECT_TRUE(RelativelyEqual(s.cost, Oracle(graph, q)));
  EXPECT_EQ(s.path[s.path.size() - 2], (Cell{14, 12, 0}));
}

TEST(DStarLite, StartCellBecomesOccupiedGivesInvalidStartUntilTheStartMoves) {
  DenseRiskMap map = OpenField(9, 9, 5);
  PoseGraph<DenseRiskMap> graph(map, testing::FullCostModel());
  SearchQuery q{Cell{1, 1, 1}, 0, Cell{7, 6, 3}};
  DStarLite dstar(graph);
  dstar.Initialize(q, {});
  const SearchSummary first = dstar.Solve();
  ASSERT_EQ(first.status, SearchStatus::kSolved);
  map.SetKnown(map.geometry().Id(q.start), 1.0f);
  dstar.NotifyCellsChanged(map.Finalize());
  const SearchSummary s = dstar.Solve();
  EXPECT_EQ(s.status, SearchStatus::kInvalidStart);
  EXPECT_NE(s.message.find("blocked"), std::string::npos) << s.message;
  dstar.MoveStart(Cell{2, 1, 1}, 0);
  const SearchSummary moved = dstar.Solve();
  ASSERT_EQ(moved.status, SearchStatus::kSolved);
  EXPECT_TRUE(RelativelyEqual(moved.cost, Oracle(graph, dstar.query())));
  EXPECT_GT(dstar.k_m(), 0.0);
}

TEST(DStarLite, RepeatedChangesAtTheSameCellMatchFreshSearch) {
  DenseRiskMap map = testing::RandomMap(testing::CasePose::MapOptions(), 9);
  auto graph = testing::CasePose::Make(map);
  std::mt19937_64 rng(9);
  SearchQuery q{testing::RandomEnterableCell(*graph, rng), kAnyHeading,
                testing::RandomEnterableCell(*graph, rng)};
  DStarLite dstar(*graph);
  dstar.Initialize(q, {});
  SearchSummary s = dstar.Solve();
  ASSERT_EQ(s.status, SearchStatus::kSolved);
  ASSERT_GT(s.path.size(), 2u);
  const CellId cell = map.geometry().Id(s.path[s.path.size() / 2]);
  for (int i = 0; i < 40; ++i) {
    const float occupancy[] = {1.0f, 0.0f, 0.3f, 0.05f, 0.45f};
    if (i % 7 == 6) {
      map.SetUnknown(cell);
    } else {
      map.SetKnown(cell, occupancy[i % 5]);
    }
    dstar.NotifyCellsChanged(map.Finalize());
    s = dstar.Solve();
    const double oracle = Oracle(*graph, q);
    if (std::isinf(oracle)) {
      EXPECT_EQ(s.status, SearchStatus::kNoPath);
      continue;
    }
    ASSERT_EQ(s.status, SearchStatus::kSolved) << i;
    EXPECT_TRUE(RelativelyEqual(s.cost, oracle)) << i;
  }
  std::string error;
  EXPECT_TRUE(dstar.CheckInvariants(&error)) << error;
}

TEST(DStarLite, ChangeFarFromThePathCostsAlmostNothing) {
  DenseRiskMap map = OpenField(64, 64, 1);
  GridGraph2D<DenseRiskMap> graph(map, CostModelOptions::Distance(), 0);
  SearchQuery q{Cell{10, 32, 0}, kAnyHeading, Cell{30, 30, 0}};
  DStarLite dstar(graph);
  dstar.Initialize(q, {});
  const SearchSummary first = dstar.Solve();
  ASSERT_EQ(first.status, SearchStatus::kSolved);
  map.SetKnown(map.geometry().Id(60, 60, 0), 1.0f);
  map.SetKnown(map.geometry().Id(61, 3, 0), 1.0f);
  const std::vector<CellId> changed = map.Finalize();
  dstar.NotifyCellsChanged(changed);
  const SearchSummary s = dstar.Solve();
  ASSERT_EQ(s.status, SearchStatus::kSolved);
  EXPECT_EQ(s.changed_cells, 2);
  EXPECT_EQ(s.expansions, 0);
  EXPECT_EQ(s.HeapOperations(), 0);
  // No vertex the search reached has an edge into or across them: not even a lookahead.
  EXPECT_EQ(s.rhs_updates, 0);
  EXPECT_EQ(s.cost, first.cost);
}

// A risk change whose least possible key lies above the start's waits: the repair does nothing
// for it, yet matches a fresh search. When a wall then raises the start's key beyond it, the
// search processes it before going past it, and again matches a fresh search.
TEST(DStarLite, DistantRiskChangeWaitsUntilTheSearchReachesIt) {
  DenseRiskMap map = OpenField(32, 32, 1);
  for (int y = 0; y < 30; ++y) map.SetKnown(map.geometry().Id(16, y, 0), 1.0f);
  for (int y = 30; y < 32; ++y) map.SetKnown(map.geometry().Id(16, y, 0), 0.45f);  // the gap
  map.Finalize();
  CostModelOptions cost = CostModelOptions::Distance();
  cost.risk_weight = 10.0;
  GridGraph2D<DenseRiskMap> graph(map, cost, 0);
  SearchQuery q{Cell{4, 16, 0}, kAnyHeading, Cell{28, 16, 0}};
  DStarLite dstar(graph);
  dstar.Initialize(q, {});
  ASSERT_EQ(dstar.Solve().status, SearchStatus::kSolved);  // around the wall, through the gap
  const CellId door = map.geometry().Id(16, 16, 0);
  map.SetKnown(door, 0.0f);
  dstar.NotifyCellsChanged(map.Finalize());
  const SearchSummary open = dstar.Solve();
  ASSERT_EQ(open.status, SearchStatus::kSolved);
  EXPECT_NEAR(open.cost, 24.0, 1e-9);  // straight through the door
  // In the gap: reached by the first search, keyed above the straight path's cost now. Its risk
  // falls, which the path around the wall will need.
  const CellId far = map.geometry().Id(16, 30, 0);
  ASSERT_TRUE(std::isfinite(dstar.G(static_cast<VertexId>(far))));  // layer 0: vertex = cell
  map.SetKnown(far, 0.0f);
  dstar.NotifyCellsChanged(map.Finalize());
  EXPECT_EQ(dstar.DeferredCells(), 1u);
  const SearchSummary waited = dstar.Solve();
  ASSERT_EQ(waited.status, SearchStatus::kSolved);
  EXPECT_EQ(waited.changed_cells, 1);
  EXPECT_EQ(waited.deferred_cells, 1);
  EXPECT_EQ(waited.rhs_updates, 0);
  EXPECT_EQ(waited.HeapOperations(), 0);
  EXPECT_NEAR(waited.cost, Oracle(graph, q), 1e-9);
  std::string error;
  EXPECT_TRUE(dstar.CheckInvariants(&error)) << error;
  map.SetKnown(door, 1.0f);  // back around the wall, past the waiting cell
  dstar.NotifyCellsChanged(map.Finalize());
  const SearchSummary closed = dstar.Solve();
  ASSERT_EQ(closed.status, SearchStatus::kSolved);
  EXPECT_GE(closed.deferred_processed, 1);
  EXPECT_EQ(dstar.DeferredCells(), 0u);
  EXPECT_NEAR(closed.cost, Oracle(graph, q), 1e-9);
  EXPECT_GT(closed.cost, open.cost + 10.0);
  EXPECT_TRUE(dstar.CheckInvariants(&error)) << error;
}

// The reused part of the previous path is re-summed only where the back-pointers or the risks of
// the cells entered changed. Under the distance objective a risk change on the path changes no
// cost (so the path and its total stay), but the breakdown's failure terms must follow it.
TEST(DStarLite, RiskChangeOnTheReusedPathReachesTheBreakdown) {
  DenseRiskMap map = OpenField(32, 32, 1);
  GridGraph2D<DenseRiskMap> graph(map, CostModelOptions::Distance(), 0);
  SearchQuery q{Cell{2, 16, 0}, kAnyHeading, Cell{28, 16, 0}};  // a unique straight path
  DStarLite dstar(graph);
  dstar.Initialize(q, {});
  const SearchSummary first = dstar.Solve();
  ASSERT_EQ(first.status, SearchStatus::kSolved);
  ASSERT_EQ(first.breakdown.expected_failures, 0.0);
  map.SetKnown(map.geometry().Id(20, 16, 0), 0.25f);  // enterable (max_cell_risk 0.5)
  dstar.NotifyCellsChanged(map.Finalize());
  dstar.MoveStart(first.path[1]);
  const SearchSummary s = dstar.Solve();
  ASSERT_EQ(s.status, SearchStatus::kSolved);
  EXPECT_EQ(s.path, std::vector<Cell>(first.path.begin() + 1, first.path.end()));
  SearchSummary fresh;
  internal::FillPath(graph, s.vertices, &fresh);
  EXPECT_DOUBLE_EQ(s.breakdown.expected_failures, 0.25);
  EXPECT_DOUBLE_EQ(s.breakdown.expected_failures, fresh.breakdown.expected_failures);
  EXPECT_DOUBLE_EQ(s.breakdown.failure_probability, fresh.breakdown.failure_probability);
  EXPECT_DOUBLE_EQ(s.cost, first.cost - 1.0);
}

TEST(DStarLite, CostModelChangeReinitialisesAndSaysSo) {
  DenseRiskMap map = testing::RandomMap(testing::CasePose::MapOptions(), 21);
  auto graph = testing::CasePose::Make(map);
  std::mt19937_64 rng(21);
  SearchQuery q{testing::RandomEnterableCell(*graph, rng), kAnyHeading,
                testing::RandomEnterableCell(*graph, rng)};
  DStarLite dstar(*graph);
  dstar.Initialize(q, {});
  ASSERT_TRUE(dstar.Solve().solved());
  CostModelOptions cost = testing::FullCostModel();
  cost.risk_weight = 200.0;
  cost.turn = TurnCosts::Quadratic(0.5);
  PoseGraph<DenseRiskMap> changed(map, cost);
  dstar.ResetCostModel(changed);
  const SearchSummary s = dstar.Solve();
  ASSERT_TRUE(s.solved());
  EXPECT_TRUE(s.reinitialized);
  EXPECT_NE(s.note.find("cost model"), std::string::npos) << s.note;
  EXPECT_NE(s.FullReport().find("cost model"), std::string::npos);
  EXPECT_TRUE(RelativelyEqual(s.cost, Oracle(changed, q)));
}

TEST(DStarLite, GrownMapReinitialisesAndSaysSo) {
  DenseRiskMap small = OpenField(10, 10, 4);
  auto graph = std::make_unique<CellGraph3D<DenseRiskMap>>(small, testing::FullCostModel(),
                                                           Connectivity::k26);
  SearchQuery q{Cell{1, 1, 1}, kAnyHeading, Cell{8, 8, 2}};
  DStarLite dstar(*graph);
  dstar.Initialize(q, {});
  ASSERT_TRUE(dstar.Solve().solved());
  DenseRiskMap big = OpenField(16, 12, 5);
  CellGraph3D<DenseRiskMap> grown(big, testing::FullCostModel(), Connectivity::k26);
  dstar.ResetGraph(grown, "the map grew");
  dstar.MoveStart(Cell{2, 1, 1});
  const SearchSummary s = dstar.Solve();
  ASSERT_TRUE(s.solved());
  EXPECT_TRUE(s.reinitialized);
  EXPECT_EQ(s.note, "the map grew");
  EXPECT_TRUE(RelativelyEqual(s.cost, Oracle(grown, dstar.query())));
}

TEST(DStarLite, InterruptedRepairContinuesOnTheNextSolve) {
  DenseRiskMap map = testing::RandomMap(testing::Case2D::MapOptions(), 4);
  auto graph = testing::Case2D::Make(map);
  std::mt19937_64 rng(4);
  SearchQuery q;
  double oracle = std::numeric_limits<double>::infinity();
  while (std::isinf(oracle)) {
    q = SearchQuery{testing::RandomEnterableCell(*graph, rng), kAnyHeading,
                    testing::RandomEnterableCell(*graph, rng)};
    oracle = Oracle(*graph, q);
  }
  DStarLiteOptions o;
  o.stop.max_expansions = 3;
  DStarLite dstar(*graph);
  dstar.Initialize(q, o);
  SearchSummary s;
  int solves = 0;
  do {
    s = dstar.Solve();
    ++solves;
    EXPECT_LE(s.expansions, 3);
  } while (s.status == SearchStatus::kBudgetExhausted && solves < 10000);
  ASSERT_EQ(s.status, SearchStatus::kSolved);
  EXPECT_GT(solves, 1);
  EXPECT_TRUE(RelativelyEqual(s.cost, oracle));
}

TEST(DStarLite, InvalidUseIsReported) {
  DenseRiskMap map = OpenField(8, 8, 1);
  GridGraph2D<DenseRiskMap> graph(map, CostModelOptions::Distance(), 0);
  DStarLite dstar(graph);
  EXPECT_EQ(dstar.Solve().status, SearchStatus::kInvalidOptions);
  DStarLiteOptions bad;
  bad.stop.max_expansions = -1;
  dstar.Initialize(SearchQuery{Cell{0, 0, 0}, kAnyHeading, Cell{5, 5, 0}}, bad);
  const SearchSummary s = dstar.Solve();
  EXPECT_EQ(s.status, SearchStatus::kInvalidOptions);
  EXPECT_NE(s.message.find("max_expansions"), std::string::npos) << s.message;
  dstar.Initialize(SearchQuery{Cell{0, 0, 0}, kAnyHeading, Cell{9, 5, 0}}, {});
  EXPECT_EQ(dstar.Solve().status, SearchStatus::kInvalidGoal);
  dstar.Initialize(SearchQuery{Cell{0, 0, 0}, kAnyHeading, Cell{5, 5, 0}}, {});
  EXPECT_TRUE(dstar.Solve().solved());
  dstar.MoveStart(Cell{-1, 0, 0});
  EXPECT_EQ(dstar.Solve().status, SearchStatus::kInvalidStart);
  dstar.MoveStart(Cell{1, 0, 0});
  const SearchSummary back = dstar.Solve();
  ASSERT_TRUE(back.solved());
  EXPECT_TRUE(RelativelyEqual(back.cost, Oracle(graph, dstar.query())));
}

}  // namespace
}  // namespace riskplan
