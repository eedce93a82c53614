// ARA* and Anytime D*: after random change sequences every answer lies within its reported bound
// of a fresh optimum (and equals it when the bound is 1), paths are valid; the stages reuse the
// search; an interrupted schedule returns the last completed stage's answer.
#include <gtest/gtest.h>

#include <random>

#include "riskplan/planners/anytime_dstar.h"
#include "riskplan/planners/ara_star.h"
#include "riskplan/planners/best_first_search.h"
#include "tests/support/change_sequences.h"
#include "tests/support/graph_cases.h"
#include "tests/support/replanning_sequence.h"

namespace riskplan {
namespace {

using testing::RelativelyEqual;

AnytimeOptions RandomSchedule(std::mt19937_64& rng) {
  AnytimeOptions o;
  switch (rng() % 4) {
    case 0:
      o.weight_schedule = {2.0, 1.25, 1.0625, 1.0};
      break;
    case 1:
      o.weight_schedule = {8.0, 4.0, 2.0};  // ends inflated: bounded answers only
      break;
    case 2:
      o.weight_schedule = {3.0, 1.5};
      break;
    default:
      o.weight_schedule = {1.0};
      break;
  }
  o.inflate_distance_only = rng() % 2 == 0;
  o.smoothness_heuristic = rng() % 2 == 0;
  o.restart_schedule_after_changes = rng() % 3 != 0;
  // Restart after every change, after changes of a few cells only, or never by size.
  const std::int64_t thresholds[] = {0, 2, 1000};
  o.restart_min_changed_cells = thresholds[rng() % 3];
  o.defer_distant_changes = rng() % 4 != 0;
  return o;
}

template <class Case>
class AnytimeProperty : public ::testing::Test {
 protected:
  using Graph = typename Case::Graph;
  template <template <class> class Planner>
  void Run(int sequences, int min_nontrivial_percent = 25) {
    auto make = [](const Graph& g, const SearchQuery& q, std::mt19937_64& rng) {
      auto p = std::make_unique<Planner<Graph>>(g);
      p->Initialize(q, RandomSchedule(rng));
      return p;
    };
    testing::SequenceStats stats;
    for (std::uint64_t seed = 0;
         seed < static_cast<std::uint64_t>(sequences) && !this->HasFailure(); ++seed) {
      testing::RunReplanningSequence<Case>(seed, 8, make, testing::NoCheck(), &stats);
    }
    stats.Record(*this);
    stats.ExpectCoverage(min_nontrivial_percent);
  }
};

using Cases =
    ::testing::Types<testing::Small2D, testing::Small3D10, testing::Small3D26, testing::SmallPose>;
TYPED_TEST_SUITE(AnytimeProperty, Cases);

TYPED_TEST(AnytimeProperty, AraStarStaysWithinItsBoundAfterChanges) {
  this->template Run<AraStar>(150);
}
TYPED_TEST(AnytimeProperty, AnytimeDStarStaysWithinItsBoundAfterChanges) {
  this->template Run<AnytimeDStar>(500);
}

template <class Case>
class AnytimeTies : public AnytimeProperty<Case> {};
using TieCases =
    ::testing::Types<testing::TieHeavy2D, testing::TieHeavy3D26, testing::TieHeavyPose>;
TYPED_TEST_SUITE(AnytimeTies, TieCases);

TYPED_TEST(AnytimeTies, AnytimeDStarStaysWithinItsBoundWithExactCostTies) {
  this->template Run<AnytimeDStar>(150, 5);  // 5 %: as DStarLiteTies (dstar_lite_test.cc)
}

TEST(AraStar, StagesReuseTheSearchAndEndExact) {
  DenseRiskMap map = testing::RandomMap(testing::RiskyMapOptions(24, 24, 6), 12);
  PoseGraph<DenseRiskMap> graph(map, testing::FullCostModel());
  std::mt19937_64 rng(12);
  SearchQuery q{Cell{1, 1, 1}, kAnyHeading, Cell{22, 21, 4}};
  for (const Cell& c : {q.start, q.goal}) {
    map.SetKnown(map.geometry().Id(c), 0.0f);
  }
  map.Finalize();
  AnytimeOptions o;
  o.weight_schedule = {4.0, 2.0, 1.5, 1.25, 1.0};
  AraStar ara(graph);
  ara.Initialize(q, o);
  const SearchSummary s = ara.Solve();
  ASSERT_EQ(s.status, SearchStatus::kSolved) << s.message;
  EXPECT_EQ(s.quality, ResultQuality::kExact);
  const double oracle = testing::FreshCost(graph, q.start, q.start_heading, q.goal);
  EXPECT_TRUE(RelativelyEqual(s.cost, oracle));
  ASSERT_EQ(s.stages.size(), o.weight_schedule.size());
  // The same schedule from scratch (the thesis's pipeline on one graph): weighted A* per stage.
  BestFirstSearch<PoseGraph<DenseRiskMap>> search(graph);
  std::int64_t from_scratch = 0;
  for (double alpha : o.weight_schedule) {
    SearchOptions so;
    so.algorithm = SearchAlgorithm::kWeightedAStar;
    so.heuristic_weight = alpha;
    from_scratch += search.Solve(q, so).expansions;
  }
  EXPECT_LT(s.expansions, from_scratch);
  for (std::size_t i = 1; i < s.stages.size(); ++i) {
    EXPECT_LE(s.stages[i].cost, s.stages[i - 1].cost + 1e-9);  // costs only improve
  }
}

TEST(AraStar, InterruptedScheduleReturnsTheLastCompletedStage) {
  DenseRiskMap map = testing::RandomMap(testing::RiskyMapOptions(30, 30, 1), 2);
  GridGraph2D<DenseRiskMap> graph(map, testing::FullCostModel(), 0);
  SearchQuery q{Cell{0, 0, 0}, kAnyHeading, Cell{29, 29, 0}};
  for (const Cell& c : {q.start, q.goal}) map.SetKnown(map.geometry().Id(c), 0.0f);
  map.Finalize();
  AnytimeOptions o;
  o.weight_schedule = {3.0, 1.0};
  AraStar ara(graph);
  ara.Initialize(q, o);
  const SearchSummary full = ara.Solve();
  if (!full.solved()) GTEST_SKIP() << "seed gives an unreachable goal";
  ASSERT_EQ(full.stages.size(), 2u);
  o.stop.max_expansions = full.stages[0].expansions + 1;
  ara.Initialize(q, o);
  const SearchSummary cut = ara.Solve();
  ASSERT_EQ(cut.status, SearchStatus::kSolved) << cut.message;
  EXPECT_EQ(cut.quality, ResultQuality::kBoundedSuboptimal);
  EXPECT_LE(cut.suboptimality_bound, 3.0);
  EXPECT_NE(cut.note.find("stopped"), std::string::npos) << cut.note;
  EXPECT_LE(cut.cost, cut.suboptimality_bound * full.cost + 1e-9);
}

TEST(AnytimeDStar, ScheduleRunsIncrementallyAcrossChanges) {
  DenseRiskMap map = testing::RandomMap(testing::RiskyMapOptions(20, 20, 5), 31);
  PoseGraph<DenseRiskMap> graph(map, testing::FullCostModel());
  SearchQuery q{Cell{1, 1, 1}, kAnyHeading, Cell{18, 17, 3}};
  for (const Cell& c : {q.start, q.goal}) map.SetKnown(map.geometry().Id(c), 0.0f);
  map.Finalize();
  AnytimeOptions o;
  o.restart_min_changed_cells = 0;  // every change restarts the schedule
  AnytimeDStar ad(graph);
  ad.Initialize(q, o);
  const SearchSummary first = ad.Solve();
  ASSERT_EQ(first.status, SearchStatus::kSolved) << first.message;
  EXPECT_EQ(first.stages.size(), o.weight_schedule.size());
  EXPECT_EQ(first.quality, ResultQuality::kExact);
  EXPECT_TRUE(RelativelyEqual(first.cost, testing::FreshCost(graph, q.start, kAnyHeading, q.goal)));
  // Nothing changed: nothing to do.
  const SearchSummary idle = ad.Solve();
  EXPECT_EQ(idle.expansions, 0);
  EXPECT_EQ(idle.cost, first.cost);
  // A change near the start: the whole schedule runs again, incrementally.
  ad.MoveStart(first.path[1], PoseGraph<DenseRiskMap>::HeadingOf(first.vertices[1]));
  const GridGeometry& geo = map.geometry();
  map.SetKnown(geo.Id(first.path[2]), 1.0f);
  ad.NotifyCellsChanged(map.Finalize());
  const SearchSummary repair = ad.Solve();
  ASSERT_EQ(repair.status, SearchStatus::kSolved) << repair.message;
  EXPECT_EQ(repair.stages.size(), o.weight_schedule.size());
  EXPECT_EQ(repair.quality, ResultQuality::kExact);
  EXPECT_TRUE(RelativelyEqual(
      repair.cost, testing::FreshCost(graph, ad.query().start, ad.query().start_heading, q.goal)));
  EXPECT_LT(repair.expansions, first.expansions);
}

// Below restart_min_changed_cells a change is repaired at the weight reached (the final one),
// with no re-keying of OPEN; at or above it the schedule restarts and every weight change
// re-keys OPEN. Both end equal to a fresh search.
TEST(AnytimeDStar, SmallChangesKeepTheFinalWeightLargeOnesRestart) {
  DenseRiskMap map = testing::RandomMap(testing::RiskyMapOptions(20, 20, 5), 31);
  PoseGraph<DenseRiskMap> graph(map, testing::FullCostModel());
  SearchQuery q{Cell{1, 1, 1}, kAnyHeading, Cell{18, 17, 3}};
  for (const Cell& c : {q.start, q.goal}) map.SetKnown(map.geometry().Id(c), 0.0f);
  map.Finalize();
  AnytimeOptions o;
  o.restart_min_changed_cells = 12;  // one occupied cell changes 7 (its risk halo)
  AnytimeDStar ad(graph);
  ad.Initialize(q, o);
  const SearchSummary first = ad.Solve();
  ASSERT_EQ(first.status, SearchStatus::kSolved) << first.message;
  ASSERT_EQ(first.stages.size(), o.weight_schedule.size());
  // The first search starts at the first weight; each later one changes it and re-keys OPEN.
  EXPECT_EQ(first.weight_changes, static_cast<std::int64_t>(o.weight_schedule.size()) - 1);
  std::int64_t rekeyed = 0;
  for (const StageSummary& st : first.stages) rekeyed += st.rekeyed;
  EXPECT_EQ(rekeyed, first.rekeyed);
  EXPECT_LE(first.rekeyed, first.heap_updates);
  const GridGeometry& geo = map.geometry();
  // One cell made occupied (below 12 changed): one iteration at the final weight, nothing re-keyed.
  ad.MoveStart(first.path[1], PoseGraph<DenseRiskMap>::HeadingOf(first.vertices[1]));
  map.SetKnown(geo.Id(first.path[3]), 1.0f);
  const std::vector<CellId> one = map.Finalize();
  ASSERT_LT(static_cast<std::int64_t>(one.size()), o.restart_min_changed_cells);
  ad.NotifyCellsChanged(one);
  const SearchSummary small = ad.Solve();
  ASSERT_EQ(small.status, SearchStatus::kSolved) << small.message;
  ASSERT_EQ(small.stages.size(), 1u);
  EXPECT_EQ(small.stages[0].heuristic_weight, 1.0);
  EXPECT_EQ(small.weight_changes, 0);
  EXPECT_EQ(small.rekeyed, 0);
  EXPECT_EQ(small.quality, ResultQuality::kExact);
  EXPECT_TRUE(RelativelyEqual(
      small.cost, testing::FreshCost(graph, ad.query().start, ad.query().start_heading, q.goal)));
  // Six cells made risky, two apart (at least 12 changed): the whole schedule again.
  for (int i = 0; i < 6; ++i) {
    const Cell c{small.path[2].x + 2 * i, small.path[2].y, small.path[2].z};
    if (!geo.Contains(c) || c == q.goal) continue;
    map.SetKnown(geo.Id(c), 0.9f);
  }
  const std::vector<CellId> large = map.Finalize();
  ASSERT_GE(static_cast<std::int64_t>(large.size()), o.restart_min_changed_cells);
  ad.NotifyCellsChanged(large);
  const SearchSummary restarted = ad.Solve();
  ASSERT_EQ(restarted.status, SearchStatus::kSolved) << restarted.message;
  EXPECT_EQ(restarted.stages.size(), o.weight_schedule.size());
  EXPECT_EQ(restarted.stages[0].heuristic_weight, o.weight_schedule.front());
  EXPECT_EQ(restarted.weight_changes, static_cast<std::int64_t>(o.weight_schedule.size()));
  EXPECT_EQ(restarted.quality, ResultQuality::kExact);
  EXPECT_TRUE(RelativelyEqual(
      restarted.cost,
      testing::FreshCost(graph, ad.query().start, ad.query().start_heading, q.goal)));
}

TEST(AnytimeDStar, InterruptedRepairAnswersAndContinues) {
  DenseRiskMap map = testing::RandomMap(testing::RiskyMapOptions(16, 16, 4), 8);
  CellGraph3D<DenseRiskMap> graph(map, testing::FullCostModel(), Connectivity::k26);
  SearchQuery q{Cell{0, 0, 0}, kAnyHeading, Cell{15, 15, 3}};
  for (const Cell& c : {q.start, q.goal}) map.SetKnown(map.geometry().Id(c), 0.0f);
  map.Finalize();
  const double oracle = testing::FreshCost(graph, q.start, kAnyHeading, q.goal);
  if (std::isinf(oracle)) GTEST_SKIP() << "seed gives an unreachable goal";
  AnytimeOptions o;
  o.weight_schedule = {3.0, 1.0};
  o.stop.max_expansions = 4;
  AnytimeDStar ad(graph);
  ad.Initialize(q, o);
  SearchSummary s;
  int solves = 0;
  bool saw_bounded = false;
  do {
    s = ad.Solve();
    ++solves;
    if (s.solved() && s.quality == ResultQuality::kBoundedSuboptimal) {
      saw_bounded = true;
      EXPECT_LE(s.cost, 3.0 * oracle + 1e-9);
    }
  } while (!(s.solved() && s.quality == ResultQuality::kExact) && solves < 100000);
  EXPECT_TRUE(saw_bounded);
  EXPECT_TRUE(RelativelyEqual(s.cost, oracle));
}

TEST(AnytimeOptions, InvalidSchedulesNameTheField) {
  AnytimeOptions o;
  std::string error;
  o.weight_schedule = {};
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("weight_schedule"), std::string::npos);
  o.weight_schedule = {2.0, 0.5};
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("weight_schedule[1]"), std::string::npos) << error;
  o.weight_schedule = {2.0, 2.0};
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("decreasing"), std::string::npos) << error;
  o.weight_schedule = {2.0, 1.0};
  EXPECT_TRUE(o.IsValid(&error));
  o.restart_min_changed_cells = -1;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("restart_min_changed_cells = -1"), std::string::npos) << error;
}

}  // namespace
}  // namespace riskplan
