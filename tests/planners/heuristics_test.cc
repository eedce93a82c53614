// Heuristic properties (thesis ch. 5.2): the distance and smoothness heuristics are admissible
// (never above the true cost to the goal, from an independent Dijkstra) and consistent
// (h(u) <= c(u, v) + h(v) on every edge), on sampled pairs for every graph and several cost
// models; the risk heuristic of eq. 5.8 is not admissible, shown by a counter-example.
#include "riskplan/planners/heuristics.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/support/graph_cases.h"
#include "tests/support/reference_dijkstra.h"

namespace riskplan {
namespace {

CostModelOptions RandomCostModel(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.1, 5.0);
  CostModelOptions c;
  c.horizontal_cost_per_meter = u(rng);
  c.up_cost_per_meter = u(rng);
  c.down_cost_per_meter = u(rng);
  c.risk_weight = u(rng) * 5;
  c.max_cell_risk = 0.5;
  // Independent, not necessarily monotone turn costs.
  c.turn = TurnCosts{u(rng) - 0.1, u(rng), u(rng) * 2, u(rng) * 3, u(rng)};
  return c;
}

// Checks admissibility and consistency of the graph's heuristic towards `goal` at every vertex
// whose true cost is finite. Returns the number of vertices checked.
template <class Graph>
int CheckHeuristic(const Graph& graph, const Cell& goal, const HeuristicOptions& ho) {
  const auto h = graph.MakeHeuristic(goal, ho, false);
  const CellId goal_id = graph.map().geometry().Id(goal);
  // True cost-to-goal of every vertex: Dijkstra on the reversed graph from the goal's vertices.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> to_goal(static_cast<std::size_t>(graph.NumVertices()), inf);
  using Item = std::pair<double, VertexId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  graph.ForEachVertexAt(goal, kAnyHeading, [&](VertexId v) {
    to_goal[static_cast<std::size_t>(v)] = 0.0;
    q.push({0.0, v});
  });
  while (!q.empty()) {
    const auto [d, v] = q.top();
    q.pop();
    if (d > to_goal[static_cast<std::size_t>(v)]) continue;
    graph.ForEachPredecessor(v, [&](VertexId u, double c) {
      if (d + c < to_goal[static_cast<std::size_t>(u)]) {
        to_goal[static_cast<std::size_t>(u)] = d + c;
        q.push({d + c, u});
      }
    });
  }
  int checked = 0;
  for (VertexId u = 0; u < graph.NumVertices(); ++u) {
    const double tu = to_goal[static_cast<std::size_t>(u)];
    if (!std::isfinite(tu)) continue;
    ++checked;
    const double hu = h(u);
    EXPECT_LE(hu, tu + 1e-9) << "not admissible at " << ToString(graph.CellOf(u)) << " vertex "
                             << u;
    if (graph.CellIdOf(u) == goal_id) continue;
    graph.ForEachSuccessor(u, [&](VertexId v, double c) {
      EXPECT_LE(hu, c + h(v) + 1e-9)
          << "not consistent on edge " << u << " -> " << v << " h(u) " << hu << " c " << c
          << " h(v) " << h(v) << " u " << ToString(graph.CellOf(u)) << " v "
          << ToString(graph.CellOf(v)) << " goal " << ToString(goal);
    });
  }
  return checked;
}

template <class Case>
class HeuristicProperties : public ::testing::Test {};
using Cases =
    ::testing::Types<testing::Case2D, testing::Case3D<Connectivity::k6>,
                     testing::Case3D<Connectivity::k10>, testing::Case3D<Connectivity::k18>,
                     testing::Case3D<Connectivity::k26>, testing::CasePose>;
TYPED_TEST_SUITE(HeuristicProperties, Cases);

TYPED_TEST(HeuristicProperties, DistanceAndSmoothnessAreAdmissibleAndConsistent) {
  int checked = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    std::mt19937_64 rng(seed);
    const DenseRiskMap map = testing::RandomMap(TypeParam::MapOptions(), seed);
    const CostModelOptions cost = seed == 0 ? testing::FullCostModel() : RandomCostModel(rng);
    typename TypeParam::Graph graph = *TypeParam::Make(map);
    typename TypeParam::Graph with_cost(graph);
    if constexpr (std::is_same_v<typename TypeParam::Graph, GridGraph2D<DenseRiskMap>>) {
      with_cost = GridGraph2D<DenseRiskMap>(map, cost, 0);
    } else if constexpr (std::is_same_v<typename TypeParam::Graph, PoseGraph<DenseRiskMap>>) {
      with_cost = PoseGraph<DenseRiskMap>(map, cost);
    } else {
      with_cost = CellGraph3D<DenseRiskMap>(map, cost, graph.connectivity());
    }
    const Cell goal = testing::RandomEnterableCell(with_cost, rng);
    HeuristicOptions ho;  // alpha = 1, smoothness on, risk off
    checked += CheckHeuristic(with_cost, goal, ho);
  }
  EXPECT_GT(checked, 100);  // the maps are connected enough for the check to mean something
}

TEST(DistanceBound, MatchesClosedFormsForUnitCosts) {
  const CostModelOptions unit = CostModelOptions::Distance();
  const DistanceBound d10(unit, Connectivity::k10, 1.0);
  const DistanceBound d26(unit, Connectivity::k26, 1.0);
  const DistanceBound d6(unit, Connectivity::k6, 1.0);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 500; ++i) {
    const int dx = static_cast<int>(rng() % 21) - 10, dy = static_cast<int>(rng() % 21) - 10,
              dz = static_cast<int>(rng() % 21) - 10;
    // Eq. 5.5.
    EXPECT_NEAR(d10(dx, dy, dz), OctileCells(dx, dy, dz), 1e-12);
    // 3-D octile: (sqrt3 - sqrt2) d_min + (sqrt2 - 1) d_mid + d_max.
    int a[3] = {std::abs(dx), std::abs(dy), std::abs(dz)};
    std::sort(a, a + 3);
    EXPECT_NEAR(d26(dx, dy, dz),
                (std::sqrt(3.0) - std::sqrt(2.0)) * a[0] + (std::sqrt(2.0) - 1) * a[1] + a[2],
                1e-12);
    EXPECT_NEAR(d6(dx, dy, dz), a[0] + a[1] + a[2], 1e-12);
  }
}

// Every cell known and free, with the thesis's height prior (figure 5.1) for the risk model.
DenseRiskMap KnownFreeMap(const GridGeometry& geometry) {
  VoxelGrid grid(geometry);
  grid.FillKnown(0.0f);
  RiskModelOptions risk;
  risk.height_prior = HeightPrior::ThesisFigure51();
  return DenseRiskMap(grid, risk);
}

TEST(RiskHeuristic, IsNotAdmissible) {
  // Eq. 5.8 charges p_prior for every remaining cell; through known free space the true risk is
  // zero, so the heuristic overestimates.
  const DenseRiskMap map = KnownFreeMap(GridGeometry(10, 1, 1, 1.0));
  CostModelOptions cost = CostModelOptions::Distance();
  cost.risk_weight = 10.0;
  const GridGraph2D<DenseRiskMap> graph(map, cost, 0);
  HeuristicOptions ho;
  ho.risk = true;
  const auto h = graph.MakeHeuristic(Cell{9, 0, 0}, ho, false);
  const double true_cost = 9.0;  // nine unit moves through known free cells
  EXPECT_GT(h(0), true_cost);
  EXPECT_NEAR(h(0), 9.0 + 10.0 * 0.5 * (9.0 - 1.0), 1e-12);
}

// The incremental searches compute the reverse heuristic once per cell and start
// (internal/incremental_core.h, H): on the pose graph it must not depend on the heading, for any
// cost model and whatever heuristic options are asked for.
TEST(PoseGraphHeuristic, ReverseDependsOnTheCellAlone) {
  const DenseRiskMap map = KnownFreeMap(GridGeometry(7, 6, 4, 1.0));
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const PoseGraph<DenseRiskMap> graph(map, RandomCostModel(rng));
    HeuristicOptions ho;
    ho.smoothness = trial % 2 == 0;
    ho.risk = trial % 3 == 0;
    const Cell start{static_cast<int>(rng() % 7), static_cast<int>(rng() % 6),
                     static_cast<int>(rng() % 4)};
    const auto h = graph.MakeHeuristic(start, ho, true);
    for (CellId c = 0; c < map.geometry().NumCells(); ++c) {
      const double h0 = h(PoseGraph<DenseRiskMap>::VertexOf(c, 0));
      for (int t = 1; t < kNumHeadings; ++t) {
        ASSERT_EQ(h(PoseGraph<DenseRiskMap>::VertexOf(c, t)), h0)
            << "cell " << c << " heading " << t;
      }
      checked += h0 > 0.0;
    }
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace riskplan
