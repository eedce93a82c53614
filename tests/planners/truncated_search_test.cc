// Adaptive A* and MPGAA* after a search the expansion budget cuts short (RTAA*'s update,
// planners/warm_start_astar.h), checked against oracles that share only the graph's successor and
// predecessor functions with the code under test:
// * the smallest open f equals the (N+1)-th smallest g*(v) + h(v) over all vertices, with g* from a
//   forward Dijkstra (A* with a consistent h closes the N vertices of smallest f, whatever its
//   tie-breaking), and the partial path ends at a vertex with that f, along a cheapest path;
// * the learned h stays admissible against a backward Dijkstra from the goal and consistent on
//   every edge;
// * an agent that moves along the partial paths reaches the goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "riskplan/planners/warm_start_astar.h"
#include "tests/support/graph_cases.h"
#include "tests/support/replanning_sequence.h"

namespace riskplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool Near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// Dijkstra over all vertices from `sources` at cost 0; `forward` follows successors, otherwise
// predecessors (distances to the sources).
template <class Graph>
std::vector<double> Distances(const Graph& graph, const std::vector<VertexId>& sources,
                              bool forward) {
  std::vector<double> dist(static_cast<std::size_t>(graph.NumVertices()), kInf);
  using Item = std::pair<double, VertexId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (VertexId s : sources) {
    dist[static_cast<std::size_t>(s)] = 0.0;
    q.push({0.0, s});
  }
  while (!q.empty()) {
    const double d = q.top().first;
    const VertexId u = q.top().second;
    q.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    auto relax = [&](VertexId v, double c) {
      if (d + c < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = d + c;
        q.push({d + c, v});
      }
    };
    if (forward) {
      graph.ForEachSuccessor(u, relax);
    } else {
      graph.ForEachPredecessor(u, relax);
    }
  }
  return dist;
}

template <class Graph>
std::vector<VertexId> VerticesAt(const Graph& graph, const Cell& c, int heading) {
  std::vector<VertexId> out;
  graph.ForEachVertexAt(c, heading, [&](VertexId v) { out.push_back(v); });
  return out;
}

template <class Case>
class TruncatedSearch : public ::testing::Test {
 protected:
  using Graph = typename Case::Graph;

  struct Counts {
    int truncated = 0;
    int learned = 0;  // truncated searches after which some h rose
    int reached = 0;  // agents that reached a reachable goal
    int walks = 0;
  };

  // One agent per seed: repeated budget-stopped searches, moving to the end of each partial path.
  void RunAgent(std::uint64_t seed, Counts* counts) {
    const DenseRiskMap map = testing::RandomMap(Case::MapOptions(), seed);
    const auto graph = Case::Make(map);
    std::mt19937_64 rng(seed * 7919 + 11);
    const Cell goal = testing::RandomEnterableCell(*graph, rng);
    SearchQuery q{testing::RandomEnterableCell(*graph, rng), kAnyHeading, goal};
    const CellId goal_cell = map.geometry().Id(goal);
    const std::vector<double> to_goal =
        Distances(*graph, VerticesAt(*graph, goal, kAnyHeading), /*forward=*/false);
    WarmStartAStar<Graph> planner(*graph);
    WarmStartOptions o;
    o.mode = rng() % 2 == 0 ? WarmStart::kAdaptive : WarmStart::kMultipath;
    o.smoothness_heuristic = rng() % 2 == 0;
    o.stop.max_expansions = 1 + static_cast<std::int64_t>(rng() % 12);
    planner.Initialize(q, o);
    HeuristicOptions hopt;
    hopt.smoothness = o.smoothness_heuristic;
    const auto h0 = graph->MakeHeuristic(goal, hopt, false);
    const auto n = static_cast<std::size_t>(graph->NumVertices());
    const bool reachable = [&] {
      for (VertexId s : VerticesAt(*graph, q.start, kAnyHeading)) {
        if (to_goal[static_cast<std::size_t>(s)] < kInf) return true;
      }
      return false;
    }();
    if (reachable) ++counts->walks;
    for (int step = 0; step < 400; ++step) {
      std::vector<double> h_before(n);
      for (std::size_t v = 0; v < n; ++v) {
        // Before the first search nothing is learned: the graph's heuristic.
        h_before[v] =
            step == 0 ? h0(static_cast<VertexId>(v)) : planner.H(static_cast<VertexId>(v));
      }
      const std::vector<VertexId> sources = VerticesAt(*graph, q.start, q.start_heading);
      const SearchSummary s = planner.Solve();
      if (s.solved()) {
        if (reachable) ++counts->reached;
        return;
      }
      if (s.status != SearchStatus::kBudgetExhausted) {
        EXPECT_FALSE(reachable) << "seed " << seed << ": " << EnumToString(s.status);
        return;
      }
      ++counts->truncated;
      ASSERT_EQ(s.expansions, o.stop.max_expansions);
      ASSERT_FALSE(s.vertices.empty()) << "seed " << seed << ": no partial path";

      // The smallest open f: the (N+1)-th smallest g* + h.
      const std::vector<double> g_star = Distances(*graph, sources, /*forward=*/true);
      std::vector<double> f_star;
      for (std::size_t v = 0; v < n; ++v) {
        if (g_star[v] < kInf) f_star.push_back(g_star[v] + h_before[v]);
      }
      std::sort(f_star.begin(), f_star.end());
      ASSERT_GT(f_star.size(), static_cast<std::size_t>(s.expansions));
      const double f_min = f_star[static_cast<std::size_t>(s.expansions)];
      EXPECT_TRUE(Near(planner.last_open_f_min(), f_min))
          << "seed " << seed << " step " << step << ": " << planner.last_open_f_min() << " vs "
          << f_min;

      // The partial path: from a source, along edges, to a vertex of f = f_min reached cheapest.
      const VertexId end = s.vertices.back();
      EXPECT_NE(std::find(sources.begin(), sources.end(), s.vertices.front()), sources.end());
      double cost = 0.0;
      for (std::size_t i = 1; i < s.vertices.size(); ++i) {
        double c = kInf;
        graph->ForEachSuccessor(s.vertices[i - 1], [&](VertexId w, double e) {
          if (w == s.vertices[i]) c = std::min(c, e);
        });
        ASSERT_LT(c, kInf) << "seed " << seed << ": the partial path leaves the graph";
        cost += c;
      }
      EXPECT_TRUE(Near(cost, s.cost));
      EXPECT_TRUE(Near(cost, g_star[static_cast<std::size_t>(end)]));
      EXPECT_TRUE(Near(cost + h_before[static_cast<std::size_t>(end)], f_min));

      // The learned h: admissible and consistent.
      bool rose = false;
      for (std::size_t v = 0; v < n; ++v) {
        const double h = planner.H(static_cast<VertexId>(v));
        EXPECT_GE(h, h_before[v]);
        if (h > h_before[v]) rose = true;
        if (to_goal[v] < kInf) {
          EXPECT_LE(h, to_goal[v] * (1.0 + 1e-9) + 1e-9)
              << "seed " << seed << " step " << step << ": h(" << v << ") not admissible";
        }
        if (graph->CellIdOf(static_cast<VertexId>(v)) == goal_cell) continue;
        graph->ForEachSuccessor(static_cast<VertexId>(v), [&](VertexId w, double c) {
          EXPECT_LE(h, c + planner.H(w) + 1e-9 * std::max(1.0, h))
              << "seed " << seed << " step " << step << ": h inconsistent on " << v << " -> " << w;
        });
      }
      if (rose) ++counts->learned;
      if (HasFailure()) return;

      // Move along the partial path (the vehicle flies it, then plans again from its end).
      q.start = graph->CellOf(end);
      if constexpr (Graph::kHasHeadings) q.start_heading = Graph::HeadingOf(end);
      planner.MoveStart(q.start, q.start_heading);
    }
    EXPECT_FALSE(reachable) << "seed " << seed << ": the agent did not reach the goal";
  }
};

using Cases = ::testing::Types<testing::Small2D, testing::Small3D26, testing::SmallPose>;
TYPED_TEST_SUITE(TruncatedSearch, Cases);

TYPED_TEST(TruncatedSearch, LearnsAdmissibleConsistentHAndMovesToTheBestOpenVertex) {
  typename TestFixture::Counts counts;
  for (std::uint64_t seed = 0; seed < 40 && !this->HasFailure(); ++seed) {
    this->RunAgent(seed, &counts);
  }
  // The checks above must have been exercised, and the agents must get there.
  EXPECT_GT(counts.truncated, 100);
  EXPECT_GT(counts.learned, counts.truncated / 2);
  EXPECT_EQ(counts.reached, counts.walks);
  this->RecordProperty("truncated_searches", counts.truncated);
}

}  // namespace
}  // namespace riskplan
