// The contract every registered planner (planners/planner_registry.h) must pass on every graph it
// runs on, built through its descriptor's hooks (planners/planner_hooks.h) for each entry of the
// registry's list, so that a planner added to the registry is covered without touching this file
// (a list of this file's own planners goes through the same checks):
//   * one-shot planners: status and cost against the independent textbook Dijkstra on seeded
//     random maps -- equal for exact answers, within the reported bound for bounded ones, never
//     below the optimum -- and every path an edge sequence of the graph;
//   * replanning planners: after seeded random sequences of map changes and start moves, the same
//     against a fresh search on the current map (tests/support/replanning_sequence.h).
// Planners that build their own graphs (the staged pipeline) are held to the pose graph, on which
// their last, exact stage runs.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <type_traits>

#include "riskplan/planners/planner.h"
#include "riskplan/planners/planner_factory.h"
#include "riskplan/planners/planner_registry.h"
#include "riskplan/planners/search_graph.h"
#include "tests/support/change_sequences.h"
#include "tests/support/graph_cases.h"
#include "tests/support/reference_dijkstra.h"
#include "tests/support/replanning_sequence.h"

namespace riskplan {
namespace {

// Every graph satisfies the concept on the map the tests use; a graph without one of the members
// the searches call does not.
static_assert(SearchGraph<GridGraph2D<DenseRiskMap>>);
static_assert(SearchGraph<CellGraph3D<DenseRiskMap>>);
static_assert(SearchGraph<PoseGraph<DenseRiskMap>>);
struct GraphWithoutPredecessors : GridGraph2D<DenseRiskMap> {
  using GridGraph2D::GridGraph2D;
  template <class F>
  void ForEachPredecessor(VertexId, F&&) const = delete;
};
static_assert(!SearchGraph<GraphWithoutPredecessors>);
static_assert(!SearchGraph<int>);

template <class Graph>
constexpr GraphKind KindOf() {
  if constexpr (Graph::kHasHeadings) {
    return GraphKind::kPose;
  } else if constexpr (requires(const Graph& g) { g.layer(); }) {
    return GraphKind::k2D;
  } else {
    return GraphKind::kCell;
  }
}

// Whether the contract runs `t` on graphs of kind `g` (see the file comment).
bool HeldTo(const PlannerTraits& t, GraphKind g) {
  if (t.own_graphs) return g == GraphKind::kPose && (t.graphs & GraphBit(GraphKind::kPose));
  return (t.graphs & GraphBit(g)) != 0;
}

// Small maps for the many change sequences, the contract tests' maps for the one-shot checks.
template <class Small, class Large>
struct CasePair {
  using SmallCase = Small;
  using LargeCase = Large;
};
using Small3D6 = testing::SmallMap<testing::Case3D<Connectivity::k6>, 6, 6, 4>;
using Small3D18 = testing::SmallMap<testing::Case3D<Connectivity::k18>, 6, 6, 4>;
using Cases = ::testing::Types<CasePair<testing::Small2D, testing::Case2D>,
                               CasePair<Small3D6, testing::Case3D<Connectivity::k6>>,
                               CasePair<testing::Small3D10, testing::Case3D<Connectivity::k10>>,
                               CasePair<Small3D18, testing::Case3D<Connectivity::k18>>,
                               CasePair<testing::Small3D26, testing::Case3D<Connectivity::k26>>,
                               CasePair<testing::SmallPose, testing::CasePose>>;

template <class Pair>
class PlannerContract : public ::testing::Test {};
TYPED_TEST_SUITE(PlannerContract, Cases);

// The answer `s` against the optimum `oracle` (+inf: no path), by the quality it reports.
void ExpectAgreesWithOracle(const SearchSummary& s, double oracle) {
  if (std::isinf(oracle)) {
    EXPECT_EQ(s.status, SearchStatus::kNoPath) << s.message;
    return;
  }
  ASSERT_EQ(s.status, SearchStatus::kSolved) << s.message;
  EXPECT_GE(s.cost, oracle * (1.0 - 1e-9) - 1e-9) << "below the optimum " << oracle;
  switch (s.quality) {
    case ResultQuality::kExact:
      EXPECT_TRUE(testing::RelativelyEqual(s.cost, oracle)) << s.cost << " vs oracle " << oracle;
      break;
    case ResultQuality::kBoundedSuboptimal:
      EXPECT_GE(s.suboptimality_bound, 1.0);
      EXPECT_LE(s.cost, s.suboptimality_bound * oracle * (1.0 + 1e-9) + 1e-9);
      break;
    default:
      break;  // a heuristic answer only promises a valid path
  }
}

// The one-shot contract of descriptor P on Case's graph, through P's own hooks: every query
// against the reference Dijkstra. Returns the number of queries checked (0: the contract does not
// hold P to this graph); stops at the first failure.
template <class P, class Case>
int CheckOneShotContract() {
  using Graph = typename Case::Graph;
  constexpr PlannerTraits t = P::kTraits;
  if constexpr (!t.one_shot) {
    return 0;
  } else {
    if (!HeldTo(t, KindOf<Graph>())) return 0;
    SCOPED_TRACE(std::string(t.name) + " on " + Graph::kName);
    int checked = 0;
    for (double weight : {1.0, 1.5}) {
      for (std::uint64_t seed = 0; seed < 12; ++seed) {
        const DenseRiskMap map = testing::RandomMap(Case::MapOptions(), seed);
        CostModelOptions cost = testing::FullCostModel();
        if (t.safest_objective) cost.objective = Objective::kSafest;
        const auto graph = Case::Make(map, cost);
        SearchCache<Graph> searches(*graph);
        std::unique_ptr<OneShotOnMap> own;  // own graphs: built on the map
        if constexpr (t.own_graphs) {
          PipelineOptions pipeline;
          pipeline.fallback_2d = false;
          own = P::MakeOnMap(map, cost, pipeline);
        }
        std::mt19937_64 rng(seed * 7919 + 3);
        for (int k = 0; k < 4; ++k) {
          SearchQuery q;
          q.start = testing::RandomEnterableCell(*graph, rng);
          q.goal = testing::RandomEnterableCell(*graph, rng);
          SearchOptions so;
          so.heuristic_weight = weight;
          SearchSummary s;
          if constexpr (t.own_graphs) {
            s = own->Solve(q);
          } else {
            s = P::Solve(searches, q, so);
          }
          SCOPED_TRACE("weight " + std::to_string(weight) + ", seed " + std::to_string(seed) +
                       ": " + s.BriefReport());
          const double oracle = testing::FreshCost(*graph, q.start, q.start_heading, q.goal);
          ExpectAgreesWithOracle(s, oracle);
          // With weight 1 only the greedy search may give up exactness.
          if (weight == 1.0 && s.solved() && !std::is_same_v<P, GreedyPlanner>) {
            EXPECT_EQ(s.quality, ResultQuality::kExact);
          }
          if (s.solved()) testing::ExpectValidPath(*graph, s, q.start, q.start_heading, q.goal);
          if (::testing::Test::HasFailure()) return checked;
          ++checked;
        }
      }
    }
    return checked;
  }
}

// The replanning contract of descriptor P on Case's graph: seeded random sequences of map changes
// and start moves, each replan against a fresh search. Returns whether P is held to this graph.
template <class P, class Case>
bool CheckReplanningContract() {
  using Graph = typename Case::Graph;
  constexpr PlannerTraits t = P::kTraits;
  if (!t.replanning || !HeldTo(t, KindOf<Graph>())) return false;
  SCOPED_TRACE(std::string(t.name) + " on " + Graph::kName);
  auto make = [](const Graph& g, const SearchQuery& q, std::mt19937_64&) {
    auto p = MakeReplanner<P>(g, q, ReplannerOptions{});
    EXPECT_NE(p, nullptr) << "no replanning factory";
    return p;
  };
  testing::SequenceStats stats;
  for (std::uint64_t seed = 0; seed < 120 && !::testing::Test::HasFailure(); ++seed) {
    testing::RunReplanningSequence<Case>(seed, 8, make, testing::NoCheck(), &stats);
  }
  EXPECT_GT(stats.repairs, 400);
  // Most replans must be solved ones, so the sequences test repairs, not only failures.
  EXPECT_GT(stats.outcomes[SearchStatus::kSolved], stats.repairs / 2);
  return true;
}

// check.template operator()<P>() summed over every planner P of `List`, up to the first failure.
template <class List, class Check>
int SumOverPlanners(List list, Check check) {
  int total = 0;
  ForEachPlanner(list, [&]<class P>() {
    if (!::testing::Test::HasFailure()) total += check.template operator()<P>();
  });
  return total;
}

// The one-shot contract over every planner of `List` on the pair's large graph: the number of
// queries checked.
template <class Pair, class List>
int CheckOneShotPlanners(List list) {
  return SumOverPlanners(
      list, []<class P>() { return CheckOneShotContract<P, typename Pair::LargeCase>(); });
}

// The replanning contract over every planner of `List` on the pair's small graph: the number of
// planners run.
template <class Pair, class List>
int CheckReplanningPlanners(List list) {
  return SumOverPlanners(list, []<class P>() {
    return CheckReplanningContract<P, typename Pair::SmallCase>() ? 1 : 0;
  });
}

TYPED_TEST(PlannerContract, OneShotPlannersMatchReferenceDijkstra) {
  EXPECT_GT(CheckOneShotPlanners<TypeParam>(RegisteredPlanners{}), 0);
}

TYPED_TEST(PlannerContract, ReplanningPlannersAfterRandomChangesMatchFreshSearch) {
  EXPECT_GT(CheckReplanningPlanners<TypeParam>(RegisteredPlanners{}), 0);
}

// A planner that only this file registers, in a list of its own: the uniform-cost search under
// another name, with the backward repeated A* as its replanning form, on two of the three graphs.
// The contract machinery the registry's planners pass through takes it up with no other edit.
struct UniformCostOnTwoGraphs {
  static constexpr PlannerTraits kTraits{
      .name = "uniform-cost-two-graphs",
      .one_shot = true,
      .replanning = true,
      .graphs = GraphBit(GraphKind::k2D) | GraphBit(GraphKind::kPose),
      .summary = "uniform-cost search; replanning: backward A* from scratch"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& searches, const SearchQuery& q, SearchOptions o) {
    o.algorithm = SearchAlgorithm::kDijkstra;
    return searches.template Get<BestFirstSearch<Graph>>().Solve(q, o);
  }
  template <SearchGraph Graph>
  static std::unique_ptr<ReplanningPlanner> MakeReplanner(const Graph& graph, const SearchQuery& q,
                                                          const ReplannerOptions& options) {
    return BackwardAStarPlanner::MakeReplanner(graph, q, options);
  }
};

TYPED_TEST(PlannerContract, PlannerOutsideTheRegistryIsCheckedByTheSameContract) {
  using Graph = typename TypeParam::LargeCase::Graph;
  using Extra = PlannerList<UniformCostOnTwoGraphs>;
  const bool held = HeldTo(UniformCostOnTwoGraphs::kTraits, KindOf<Graph>());
  EXPECT_EQ(CheckOneShotPlanners<TypeParam>(Extra{}), held ? 2 * 12 * 4 : 0);
  EXPECT_EQ(CheckReplanningPlanners<TypeParam>(Extra{}), held ? 1 : 0);
}

// A planner that claims exact answers from the greedy search: the contract must reject it.
struct GreedyClaimingExactness {
  static constexpr PlannerTraits kTraits{
      .name = "greedy-claiming-exactness",
      .one_shot = true,
      .summary = "greedy best-first search that claims exact answers (must be rejected)"};
  template <SearchGraph Graph>
  static SearchSummary Solve(SearchCache<Graph>& searches, const SearchQuery& q, SearchOptions o) {
    o.algorithm = SearchAlgorithm::kGreedy;
    SearchSummary s = searches.template Get<BestFirstSearch<Graph>>().Solve(q, o);
    s.quality = ResultQuality::kExact;
    return s;
  }
};

TEST(PlannerContractChecks, RejectAPlannerThatOverstatesItsAnswers) {
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    CheckOneShotContract<GreedyClaimingExactness, testing::Case2D>();
  }
  ASSERT_GT(failures.size(), 0);
  EXPECT_NE(std::string(failures.GetTestPartResult(0).message()).find("vs oracle"),
            std::string::npos)
      << failures.GetTestPartResult(0).message();
}

// The registry's names round-trip, and each use accepts exactly the planners its traits offer.
TEST(PlannerRegistry, NamesRoundTripPerUse) {
  for (std::size_t i = 0; i < kPlanners.size(); ++i) {
    const PlannerTraits& t = kPlanners[i];
    EXPECT_EQ(EnumToString(KindAt(i)), t.name);
    for (PlannerUse use : {PlannerUse::kOneShot, PlannerUse::kReplanOnGraph, PlannerUse::kReplan,
                           PlannerUse::kMission}) {
      PlannerKind parsed{};
      std::string error;
      const bool ok = PlannerFromString(t.name, use, &parsed, &error);
      EXPECT_EQ(ok, Offers(t, use)) << t.name;
      if (ok) {
        EXPECT_EQ(parsed, KindAt(i));
      } else {
        EXPECT_NE(error.find(PlannerNames(use)), std::string::npos) << error;
      }
    }
  }
  PlannerKind k{};
  std::string error;
  EXPECT_FALSE(PlannerFromString("dstar", PlannerUse::kMission, &k, &error));
  EXPECT_NE(error.find("unknown planner 'dstar'"), std::string::npos) << error;
}

// The names each use lists, in the order the CLI's help and messages show them.
TEST(PlannerRegistry, UsesListTheirPlannersInOrder) {
  EXPECT_EQ(PlannerNames(PlannerUse::kOneShot),
            "dijkstra, astar, weighted-astar, greedy, bidirectional, safest, staged");
  EXPECT_EQ(PlannerNames(PlannerUse::kReplanOnGraph),
            "astar, backward-astar, dstar-lite, adaptive-astar, mpgaa, ara, anytime-dstar");
  EXPECT_EQ(PlannerNames(PlannerUse::kReplan),
            "astar, backward-astar, dstar-lite, adaptive-astar, mpgaa, ara, anytime-dstar, staged");
  EXPECT_EQ(PlannerNames(PlannerUse::kMission),
            "dijkstra, astar, weighted-astar, greedy, bidirectional, safest, staged, "
            "backward-astar, dstar-lite, adaptive-astar, mpgaa, ara, anytime-dstar");
}

// A kind without a replanning form gets no replanner, and one-shot options reject it.
TEST(PlannerRegistry, FactoriesRefuseFormsTheTraitsDoNotOffer) {
  const DenseRiskMap map = testing::RandomMap(testing::Case2D::MapOptions(), 1);
  const auto graph = testing::Case2D::Make(map);
  for (std::size_t i = 0; i < kPlanners.size(); ++i) {
    const PlannerTraits& t = kPlanners[i];
    const auto p = MakeReplanningPlanner(KindAt(i), *graph, SearchQuery{}, ReplannerOptions{});
    EXPECT_EQ(p != nullptr, t.replanning) << t.name;
    PlannerOptions po;
    po.planner = KindAt(i);
    std::string error;
    EXPECT_EQ(po.IsValid(&error), t.one_shot) << t.name << ": " << error;
  }
}

}  // namespace
}  // namespace riskplan
