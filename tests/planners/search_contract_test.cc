// Contract tests every planner x graph combination must pass (style.md, OMPL's PlannerTest):
// optimal planners match a textbook Dijkstra on seeded random maps, weighted A* stays within
// alpha, solving twice gives the same answer, bad endpoints and enclosed goals give their
// statuses, and an always-stop condition returns at once.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/bidirectional_search.h"
#include "tests/support/graph_cases.h"
#include "tests/support/reference_dijkstra.h"

namespace riskplan {
namespace {

using testing::ReferenceDijkstra;

template <class Case>
class SearchContract : public ::testing::Test {
 protected:
  using Graph = typename Case::Graph;

  void MakeWorld(std::uint64_t seed) {
    map_ = std::make_unique<DenseRiskMap>(testing::RandomMap(Case::MapOptions(), seed));
    graph_ = Case::Make(*map_);
  }
  double Oracle(const SearchQuery& q) const {
    std::vector<VertexId> sources;
    graph_->ForEachVertexAt(q.start, q.start_heading, [&](VertexId v) { sources.push_back(v); });
    return ReferenceDijkstra(*graph_, sources, map_->geometry().Id(q.goal));
  }
  // Every step of the path is an edge of the graph, and the breakdown adds up to the cost.
  void ExpectValidPath(const SearchSummary& s, const SearchQuery& q) const {
    ASSERT_FALSE(s.vertices.empty());
    EXPECT_EQ(s.path.front(), q.start);
    EXPECT_EQ(s.path.back(), q.goal);
    double sum = 0.0;
    for (std::size_t i = 1; i < s.vertices.size(); ++i) {
      double edge = std::numeric_limits<double>::infinity();
      graph_->ForEachSuccessor(s.vertices[i - 1], [&](VertexId v, double c) {
        if (v == s.vertices[i]) edge = std::min(edge, c);
      });
      ASSERT_TRUE(std::isfinite(edge)) << "step " << i << " is not an edge";
      sum += edge;
    }
    EXPECT_NEAR(sum, s.cost, 1e-9 * std::max(1.0, s.cost));
    EXPECT_NEAR(s.breakdown.total, s.cost, 1e-9 * std::max(1.0, s.cost));
  }

  std::unique_ptr<DenseRiskMap> map_;
  std::unique_ptr<Graph> graph_;
};

using Cases =
    ::testing::Types<testing::Case2D, testing::Case3D<Connectivity::k6>,
                     testing::Case3D<Connectivity::k10>, testing::Case3D<Connectivity::k18>,
                     testing::Case3D<Connectivity::k26>, testing::CasePose>;
TYPED_TEST_SUITE(SearchContract, Cases);

TYPED_TEST(SearchContract, OptimalPlannersMatchReferenceDijkstra) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    this->MakeWorld(seed);
    std::mt19937_64 rng(seed * 7919 + 1);
    BestFirstSearch search(*this->graph_);
    BidirectionalSearch bidirectional(*this->graph_);
    for (int k = 0; k < 5; ++k) {
      SearchQuery q;
      q.start = testing::RandomEnterableCell(*this->graph_, rng);
      q.goal = testing::RandomEnterableCell(*this->graph_, rng);
      const double oracle = this->Oracle(q);
      for (SearchAlgorithm a : {SearchAlgorithm::kDijkstra, SearchAlgorithm::kAStar}) {
        SearchOptions o;
        o.algorithm = a;
        // Every tie-breaking rule is exact; the seed picks one so each is covered.
        o.tie_breaking = static_cast<TieBreaking>((seed + static_cast<std::uint64_t>(k)) % 3);
        const SearchSummary s = search.Solve(q, o);
        SCOPED_TRACE("seed " + std::to_string(seed) + " " + std::string(EnumToString(a)) + " " +
                     std::string(EnumToString(o.tie_breaking)));
        if (std::isinf(oracle)) {
          EXPECT_EQ(s.status, SearchStatus::kNoPath);
          continue;
        }
        ASSERT_EQ(s.status, SearchStatus::kSolved) << s.message;
        EXPECT_EQ(s.quality, ResultQuality::kExact);
        EXPECT_NEAR(s.cost, oracle, 1e-9 * std::max(1.0, oracle));
        this->ExpectValidPath(s, q);
      }
      SearchOptions bo;
      const SearchSummary b = bidirectional.Solve(q, bo);
      SCOPED_TRACE("bidirectional, seed " + std::to_string(seed));
      if (std::isinf(oracle)) {
        EXPECT_EQ(b.status, SearchStatus::kNoPath);
        continue;
      }
      ASSERT_EQ(b.status, SearchStatus::kSolved) << b.message;
      EXPECT_EQ(b.quality, ResultQuality::kExact);
      EXPECT_NEAR(b.cost, oracle, 1e-9 * std::max(1.0, oracle));
      this->ExpectValidPath(b, q);
    }
  }
}

TYPED_TEST(SearchContract, WeightedAStarStaysWithinAlpha) {
  for (std::uint64_t seed = 100; seed < 130; ++seed) {
    this->MakeWorld(seed);
    std::mt19937_64 rng(seed);
    BestFirstSearch search(*this->graph_);
    SearchQuery q;
    q.start = testing::RandomEnterableCell(*this->graph_, rng);
    q.goal = testing::RandomEnterableCell(*this->graph_, rng);
    const double oracle = this->Oracle(q);
    if (std::isinf(oracle)) continue;
    for (double alpha : {1.5, 3.0}) {
      SearchOptions o;
      o.algorithm = SearchAlgorithm::kWeightedAStar;
      o.heuristic_weight = alpha;
      const SearchSummary s = search.Solve(q, o);
      ASSERT_EQ(s.status, SearchStatus::kSolved);
      EXPECT_EQ(s.quality, ResultQuality::kBoundedSuboptimal);
      EXPECT_LE(s.cost, alpha * oracle + 1e-9);
      EXPECT_GE(s.cost, oracle - 1e-9);
      this->ExpectValidPath(s, q);
    }
    SearchOptions greedy;
    greedy.algorithm = SearchAlgorithm::kGreedy;
    const SearchSummary g = search.Solve(q, greedy);
    ASSERT_EQ(g.status, SearchStatus::kSolved);
    EXPECT_EQ(g.quality, ResultQuality::kHeuristic);
    this->ExpectValidPath(g, q);
  }
}

TYPED_TEST(SearchContract, SolveTwiceGivesTheSameAnswer) {
  this->MakeWorld(7);
  std::mt19937_64 rng(7);
  BestFirstSearch search(*this->graph_);
  SearchQuery q;
  q.start = testing::RandomEnterableCell(*this->graph_, rng);
  q.goal = testing::RandomEnterableCell(*this->graph_, rng);
  const SearchSummary a = search.Solve(q, SearchOptions{});
  const SearchSummary b = search.Solve(q, SearchOptions{});
  search.Clear();
  const SearchSummary c = search.Solve(q, SearchOptions{});
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.vertices, c.vertices);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.expansions, c.expansions);
}

TYPED_TEST(SearchContract, InvalidEndpointsAndEnclosedGoalsGiveTheirStatus) {
  this->MakeWorld(3);
  std::mt19937_64 rng(3);
  BestFirstSearch search(*this->graph_);
  const GridGeometry& geo = this->map_->geometry();
  SearchQuery q;
  q.start = testing::RandomEnterableCell(*this->graph_, rng);
  q.goal = Cell{geo.nx(), 0, 0};
  EXPECT_EQ(search.Solve(q, {}).status, SearchStatus::kInvalidGoal);
  q.goal = q.start;
  q.start = Cell{-1, 0, 0};
  EXPECT_EQ(search.Solve(q, {}).status, SearchStatus::kInvalidStart);

  // Block a cell and enclose another: a known occupied start is invalid, an enclosed goal has no
  // path.
  VoxelGrid grid(geo);
  grid.FillKnown(0.0f);
  const int z = 0;
  const Cell goal{geo.nx() / 2, geo.ny() / 2, z};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dz = -1; dz <= 1; ++dz)
        if ((dx || dy || dz) && geo.Contains({goal.x + dx, goal.y + dy, z + dz}))
          grid.SetKnown(geo.Id({goal.x + dx, goal.y + dy, z + dz}), 1.0f);
  grid.SetKnown(geo.Id({0, 0, 0}), 1.0f);
  DenseRiskMap walled(grid, RiskModelOptions{});
  auto graph = TypeParam::Make(walled);
  BestFirstSearch s2(*graph);
  SearchQuery enclosed{Cell{geo.nx() - 1, geo.ny() - 1, 0}, kAnyHeading, goal};
  const SearchSummary r = s2.Solve(enclosed, {});
  EXPECT_EQ(r.status, SearchStatus::kNoPath) << r.message;
  SearchQuery blocked{Cell{0, 0, 0}, kAnyHeading, Cell{geo.nx() - 1, geo.ny() - 1, 0}};
  const SearchSummary b = s2.Solve(blocked, {});
  EXPECT_EQ(b.status, SearchStatus::kInvalidStart);
  EXPECT_NE(b.message.find("blocked"), std::string::npos) << b.message;
}

TYPED_TEST(SearchContract, AlwaysStopConditionReturnsAtOnce) {
  this->MakeWorld(11);
  std::mt19937_64 rng(11);
  BestFirstSearch search(*this->graph_);
  SearchQuery q;
  q.start = testing::RandomEnterableCell(*this->graph_, rng);
  do {
    q.goal = testing::RandomEnterableCell(*this->graph_, rng);
  } while (q.goal == q.start);
  std::atomic<bool> cancel{true};
  SearchOptions o;
  o.stop.cancel = &cancel;
  const SearchSummary s = search.Solve(q, o);
  EXPECT_EQ(s.status, SearchStatus::kCancelled);
  EXPECT_EQ(s.expansions, 0);

  SearchOptions budget;
  budget.stop.max_expansions = 1;
  const SearchSummary b = search.Solve(q, budget);
  EXPECT_TRUE(b.status == SearchStatus::kBudgetExhausted || b.status == SearchStatus::kNoPath ||
              (b.status == SearchStatus::kSolved && b.expansions <= 1))
      << EnumToString(b.status);
  EXPECT_LE(b.expansions, 1);
}

TEST(SearchOptions, InvalidOptionsNameTheField) {
  SearchOptions o;
  o.heuristic_weight = 0.5;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("heuristic_weight"), std::string::npos) << error;
  o.heuristic_weight = std::nan("");
  EXPECT_FALSE(o.IsValid(&error));
  CostModelOptions c;
  c.up_cost_per_meter = -1.0;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("up_cost_per_meter"), std::string::npos) << error;
  c = CostModelOptions{};
  c.risk_weight = std::nan("");
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("risk_weight"), std::string::npos) << error;
}

}  // namespace
}  // namespace riskplan
