// The warm-started A* variants (Adaptive / GAA*, MPGAA*) and the repeated-search baselines
// (forward and backward, lazily reset) after random change sequences must equal a fresh search,
// with valid paths; plus checks that reuse actually happens and that cost decreases are repaired.
#include <gtest/gtest.h>

#include <random>

#include "riskplan/planners/repeated_search.h"
#include "riskplan/planners/warm_start_astar.h"
#include "tests/support/change_sequences.h"
#include "tests/support/graph_cases.h"
#include "tests/support/replanning_sequence.h"

namespace riskplan {
namespace {

using testing::RelativelyEqual;

template <class Case>
class WarmStartProperty : public ::testing::Test {
 protected:
  using Graph = typename Case::Graph;

  template <class Make>
  void Run(Make make, int sequences, int min_nontrivial_percent = 25) {
    testing::SequenceStats stats;
    for (std::uint64_t seed = 0;
         seed < static_cast<std::uint64_t>(sequences) && !this->HasFailure(); ++seed) {
      testing::RunReplanningSequence<Case>(seed, 8, make, testing::NoCheck(), &stats);
    }
    stats.Record(*this);
    EXPECT_GT(stats.repairs, 3 * sequences);
    stats.ExpectCoverage(min_nontrivial_percent);
  }
  static auto MakeWarm(WarmStart mode) {
    return [mode](const Graph& g, const SearchQuery& q, std::mt19937_64& rng) {
      auto p = std::make_unique<WarmStartAStar<Graph>>(g);
      WarmStartOptions o;
      o.mode = mode;
      o.smoothness_heuristic = rng() % 2 == 0;
      p->Initialize(q, o);
      return p;
    };
  }
  static auto MakeRepeated(SearchDirection direction) {
    return [direction](const Graph& g, const SearchQuery& q, std::mt19937_64& rng) {
      auto p = std::make_unique<RepeatedSearch<Graph>>(g);
      RepeatedSearchOptions o;
      o.direction = direction;
      o.search.algorithm = rng() % 3 == 0 ? SearchAlgorithm::kDijkstra : SearchAlgorithm::kAStar;
      p->Initialize(q, o);
      return p;
    };
  }
};

using Cases =
    ::testing::Types<testing::Small2D, testing::Small3D10, testing::Small3D26, testing::SmallPose>;
TYPED_TEST_SUITE(WarmStartProperty, Cases);

TYPED_TEST(WarmStartProperty, AdaptiveAStarMatchesFreshSearchAfterChanges) {
  this->Run(this->MakeWarm(WarmStart::kAdaptive), 400);
}
TYPED_TEST(WarmStartProperty, MultipathAdaptiveAStarMatchesFreshSearchAfterChanges) {
  this->Run(this->MakeWarm(WarmStart::kMultipath), 400, 5);
}
TYPED_TEST(WarmStartProperty, RepeatedForwardSearchMatchesFreshSearch) {
  this->Run(this->MakeRepeated(SearchDirection::kForward), 100);
}
TYPED_TEST(WarmStartProperty, RepeatedBackwardSearchMatchesFreshSearch) {
  this->Run(this->MakeRepeated(SearchDirection::kBackward), 200);
}

template <class Case>
class WarmStartTies : public WarmStartProperty<Case> {};
using TieCases =
    ::testing::Types<testing::TieHeavy2D, testing::TieHeavy3D26, testing::TieHeavyPose>;
TYPED_TEST_SUITE(WarmStartTies, TieCases);

TYPED_TEST(WarmStartTies, MultipathAdaptiveAStarMatchesFreshSearchWithExactCostTies) {
  this->Run(this->MakeWarm(WarmStart::kMultipath), 150, 5);
}

DenseRiskMap OpenField(int nx, int ny, int nz) {
  VoxelGrid grid(GridGeometry(nx, ny, nz, 1.0));
  grid.FillKnown(0.0f);
  return DenseRiskMap(grid, RiskModelOptions{});
}

// A wall with a gap between start and goal: the first search explores the pocket before the
// wall; a repeated search after a move does so again, the warm starts do not.
struct WallWorld {
  WallWorld() : map(OpenField(40, 40, 1)), graph(map, CostModelOptions::Distance(), 0) {
    for (int y = 5; y < 40; ++y) map.SetKnown(map.geometry().Id(20, y, 0), 1.0f);
    map.Finalize();
  }
  DenseRiskMap map;
  GridGraph2D<DenseRiskMap> graph;
  SearchQuery query{Cell{10, 30, 0}, kAnyHeading, Cell{30, 30, 0}};
};

TEST(WarmStartAStar, LearnedHeuristicSavesExpansionsOnTheNextSearch) {
  WallWorld w;
  RepeatedSearch<GridGraph2D<DenseRiskMap>> repeated(w.graph);
  repeated.Initialize(w.query, {});
  WarmStartAStar<GridGraph2D<DenseRiskMap>> adaptive(w.graph);
  WarmStartOptions o;
  o.mode = WarmStart::kAdaptive;
  adaptive.Initialize(w.query, o);
  const SearchSummary first = adaptive.Solve();
  ASSERT_TRUE(first.solved());
  EXPECT_TRUE(first.reinitialized);
  EXPECT_EQ(first.expansions, repeated.Solve().expansions);
  repeated.MoveStart(Cell{11, 29, 0});
  adaptive.MoveStart(Cell{11, 29, 0});
  const SearchSummary r = repeated.Solve();
  const SearchSummary a = adaptive.Solve();
  ASSERT_TRUE(a.solved());
  EXPECT_DOUBLE_EQ(a.cost, r.cost);
  EXPECT_LT(2 * a.expansions, r.expansions) << a.expansions << " vs " << r.expansions;
}

TEST(WarmStartAStar, MultipathStopsOnTheStillValidOldPath) {
  WallWorld w;
  WarmStartAStar<GridGraph2D<DenseRiskMap>> mp(w.graph);
  mp.Initialize(w.query, {});
  const SearchSummary first = mp.Solve();
  ASSERT_TRUE(first.solved());
  mp.MoveStart(first.path[3]);
  const SearchSummary next = mp.Solve();
  ASSERT_TRUE(next.solved());
  EXPECT_LE(next.expansions, 1);
  EXPECT_NE(next.note.find("reused"), std::string::npos) << next.note;
  EXPECT_TRUE(RelativelyEqual(
      next.cost, testing::FreshCost(w.graph, first.path[3], kAnyHeading, w.query.goal)));
}

TEST(WarmStartAStar, CostDecreaseIsRepairedAndTheNewShortcutFound) {
  WallWorld w;
  WarmStartAStar<GridGraph2D<DenseRiskMap>> mp(w.graph);
  mp.Initialize(w.query, {});
  ASSERT_TRUE(mp.Solve().solved());
  // Open the wall right between start and goal: the learned values behind the wall are now far
  // too high and the old path far too long.
  const GridGeometry& geo = w.map.geometry();
  for (int y = 28; y <= 32; ++y) w.map.SetKnown(geo.Id(20, y, 0), 0.0f);
  mp.NotifyCellsChanged(w.map.Finalize());
  const SearchSummary s = mp.Solve();
  ASSERT_TRUE(s.solved());
  EXPECT_GT(s.rhs_updates, 0);
  EXPECT_TRUE(RelativelyEqual(
      s.cost, testing::FreshCost(w.graph, w.query.start, kAnyHeading, w.query.goal)));
  EXPECT_DOUBLE_EQ(s.cost, 20.0);  // straight across
}

TEST(WarmStartAStar, CostModelChangeForgetsWhatWasLearned) {
  DenseRiskMap map = testing::RandomMap(testing::CasePose::MapOptions(), 3);
  auto graph = testing::CasePose::Make(map);
  std::mt19937_64 rng(3);
  SearchQuery q{testing::RandomEnterableCell(*graph, rng), kAnyHeading,
                testing::RandomEnterableCell(*graph, rng)};
  WarmStartAStar mp(*graph);
  mp.Initialize(q, {});
  ASSERT_TRUE(mp.Solve().solved());
  CostModelOptions cost = testing::FullCostModel();
  cost.risk_weight = 0.0;
  PoseGraph<DenseRiskMap> cheaper(map, cost);
  mp.ResetCostModel(cheaper);
  const SearchSummary s = mp.Solve();
  ASSERT_TRUE(s.solved());
  EXPECT_TRUE(s.reinitialized);
  EXPECT_NE(s.note.find("cost model"), std::string::npos);
  EXPECT_TRUE(RelativelyEqual(s.cost, testing::FreshCost(cheaper, q.start, kAnyHeading, q.goal)));
}

}  // namespace
}  // namespace riskplan
