// ReversedGraph turns every edge round: its successors are the base graph's predecessors with the
// same costs, its edge u -> v prices as the base edge v -> u, and its heuristic towards a cell is
// the base graph's reverse heuristic. Checked on every graph against the base graph's own edges.
#include "riskplan/planners/reversed_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "tests/support/graph_cases.h"

namespace riskplan {
namespace {

using Edges = std::vector<std::pair<VertexId, double>>;

template <class Case>
class ReversedGraphTest : public ::testing::Test {};
using Cases = ::testing::Types<testing::Case2D, testing::Case3D<Connectivity::k6>,
                               testing::Case3D<Connectivity::k26>, testing::CasePose>;
TYPED_TEST_SUITE(ReversedGraphTest, Cases);

TYPED_TEST(ReversedGraphTest, SuccessorsAreTheBaseEdgesTurnedRound) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const DenseRiskMap map = testing::RandomMap(TypeParam::MapOptions(), seed);
    const auto graph = TypeParam::Make(map);
    const ReversedGraph<std::remove_cvref_t<decltype(*graph)>> reversed(*graph);
    ASSERT_EQ(reversed.NumVertices(), graph->NumVertices());
    // Every base edge u -> v (cost c) out of an enterable u, collected per target v: the reversed
    // successors of v (a search never stands on a blocked vertex, so predecessors leave those out).
    std::vector<Edges> into(static_cast<std::size_t>(graph->NumVertices()));
    for (VertexId u = 0; u < graph->NumVertices(); ++u) {
      if (!graph->IsEnterable(graph->CellIdOf(u))) continue;
      graph->ForEachSuccessor(u, [&](VertexId v, double c) {
        into[static_cast<std::size_t>(v)].push_back({u, c});
      });
    }
    for (VertexId v = 0; v < graph->NumVertices(); ++v) {
      Edges got;
      reversed.ForEachSuccessor(v, [&](VertexId u, double c) { got.push_back({u, c}); });
      std::sort(got.begin(), got.end());
      Edges want = into[static_cast<std::size_t>(v)];
      std::sort(want.begin(), want.end());
      // Same edges; costs up to the rounding of the graph's own differently ordered sums.
      ASSERT_EQ(got.size(), want.size()) << "vertex " << v << " (seed " << seed << ")";
      for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_EQ(got[i].first, want[i].first) << "vertex " << v << " (seed " << seed << ")";
        EXPECT_NEAR(got[i].second, want[i].second, 1e-12 * want[i].second);
      }
      for (const auto& [u, c] : got) {
        CostBreakdown turned, base;
        reversed.AccumulateEdge(v, u, &turned);
        graph->AccumulateEdge(u, v, &base);
        EXPECT_EQ(turned.total, base.total);
      }
    }
  }
}

TYPED_TEST(ReversedGraphTest, HeuristicIsTheBaseReverseHeuristic) {
  const DenseRiskMap map = testing::RandomMap(TypeParam::MapOptions(), 7);
  const auto graph = TypeParam::Make(map);
  const ReversedGraph<std::remove_cvref_t<decltype(*graph)>> reversed(*graph);
  const Cell target = graph->CellOf(graph->NumVertices() / 2);
  const auto h = reversed.MakeHeuristic(target, HeuristicOptions{}, /*reverse=*/false);
  const auto base = graph->MakeHeuristic(target, HeuristicOptions{}, /*reverse=*/true);
  for (VertexId v = 0; v < graph->NumVertices(); ++v) EXPECT_EQ(h(v), base(v));
}

}  // namespace
}  // namespace riskplan
