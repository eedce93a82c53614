// The 2-D grid graph's edges against the rule written out cell by cell (8 moves, no corner
// cutting, cost = c_h * length + the objective's risk term of the entered cell), and the open
// list's pop order against a sort.
#include "riskplan/planners/grid_graph_2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "riskplan/planners/internal/open_list.h"
#include "tests/support/graph_cases.h"
#include "tests/support/random_maps.h"

namespace riskplan {
namespace {

using Edges = std::map<VertexId, double>;

// The edges out of (x, y) by the rule, enumerated independently of the graph's code.
Edges ExpectedEdges(const DenseRiskMap& map, const CostModelOptions& cost, int x, int y) {
  const GridGeometry& g = map.geometry();
  const auto enterable = [&](int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < g.nx() && cy < g.ny() &&
           cost.AllowsCellRisk(map.Risk(g.Id(Cell{cx, cy, 0})));
  };
  Edges out;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      if (!enterable(x + dx, y + dy)) continue;
      if (dx != 0 && dy != 0 && (!enterable(x + dx, y) || !enterable(x, y + dy))) continue;
      const double length = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * g.resolution();
      const double risk = map.Risk(g.Id(Cell{x + dx, y + dy, 0}));
      out[(x + dx) + g.nx() * (y + dy)] =
          cost.horizontal_cost_per_meter * length + cost.RiskCost(risk);
    }
  }
  return out;
}

void ExpectEdgesFollowTheRule(const DenseRiskMap& map, const CostModelOptions& cost) {
  const GridGraph2D<DenseRiskMap> graph(map, cost, 0);
  const GridGeometry& g = map.geometry();
  // Edges into each vertex, from the successor lists, to compare with ForEachPredecessor.
  std::vector<Edges> into(static_cast<std::size_t>(graph.NumVertices()));
  for (int y = 0; y < g.ny(); ++y) {
    for (int x = 0; x < g.nx(); ++x) {
      const VertexId u = x + g.nx() * y;
      // A blocked cell is never entered, so the search never asks for its edges.
      if (!graph.VertexEnterable(u)) continue;
      Edges got;
      graph.ForEachSuccessor(u, [&](VertexId v, double c) {
        EXPECT_FALSE(got.count(v)) << "edge " << u << " -> " << v << " twice";
        got[v] = c;
        into[static_cast<std::size_t>(v)][u] = c;
      });
      const Edges want = ExpectedEdges(map, cost, x, y);
      ASSERT_EQ(got.size(), want.size()) << "cell (" << x << ", " << y << ")";
      for (const auto& [v, c] : want) {
        ASSERT_TRUE(got.count(v)) << "missing edge " << u << " -> " << v;
        EXPECT_NEAR(got[v], c, 1e-12 * std::max(1.0, c)) << u << " -> " << v;
      }
    }
  }
  for (VertexId v = 0; v < graph.NumVertices(); ++v) {
    Edges got;
    graph.ForEachPredecessor(v, [&](VertexId u, double c) { got[u] = c; });
    const Edges& want = into[static_cast<std::size_t>(v)];
    ASSERT_EQ(got.size(), want.size()) << "predecessors of " << v;
    for (const auto& [u, c] : want) {
      ASSERT_TRUE(got.count(u)) << "missing edge " << u << " -> " << v;
      EXPECT_NEAR(got[u], c, 1e-12 * std::max(1.0, c)) << u << " -> " << v;
    }
  }
}

TEST(GridGraph2D, EdgesFollowTheMoveRuleWithRiskCosts) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const DenseRiskMap map = testing::RandomMap(testing::RiskyMapOptions(13, 11, 1), seed);
    ExpectEdgesFollowTheRule(map, testing::FullCostModel());
  }
}

TEST(GridGraph2D, EdgesFollowTheMoveRuleWithDistanceCosts) {
  for (double blocked : {0.1, 0.3, 0.5}) {
    testing::RandomMapOptions o;
    o.nx = 17;
    o.ny = 9;
    o.blocked_fraction = blocked;
    o.resolution = 0.5;
    const DenseRiskMap map = testing::RandomMap(o, 7);
    ExpectEdgesFollowTheRule(map, CostModelOptions::Distance());
  }
}

// Pushes, pops and replace-tops in random order; every pop must return the smallest entry left
// by the entry's own order, compared with a sorted copy.
template <class Entry, class Make>
void ExpectHeapOrder(Make make) {
  std::mt19937_64 rng(11);
  internal::BasicOpenList<Entry> heap;
  std::vector<Entry> mirror;
  const auto pop_min = [&] {
    auto it = std::min_element(mirror.begin(), mirror.end(), Entry::Less);
    const Entry e = *it;
    mirror.erase(it);
    return e;
  };
  for (int step = 0; step < 20000; ++step) {
    const int roll = static_cast<int>(rng() % 10);
    if (roll < 5 || mirror.empty()) {
      const Entry e = make(rng, step);
      heap.Push(e);
      mirror.push_back(e);
    } else if (roll < 8) {
      const Entry want = pop_min();
      const Entry got = heap.Pop();
      ASSERT_FALSE(Entry::Less(got, want) || Entry::Less(want, got)) << "step " << step;
    } else {
      const Entry top = heap.Top();
      const Entry want = pop_min();
      ASSERT_FALSE(Entry::Less(top, want) || Entry::Less(want, top)) << "step " << step;
      const Entry e = make(rng, step);
      heap.ReplaceTop(e);
      mirror.push_back(e);
    }
    ASSERT_EQ(heap.Size(), mirror.size());
  }
}

TEST(OpenList, PopsInKeyOrder) {
  // Few distinct f values, so that the tie decides often.
  ExpectHeapOrder<internal::OpenEntry>([](std::mt19937_64& rng, int step) {
    return internal::OpenEntry{static_cast<double>(rng() % 50) * 0.5, static_cast<float>(rng() % 7),
                               static_cast<VertexId>(step)};
  });
  const internal::TieCode tie(TieBreaking::kLargerG);
  ExpectHeapOrder<internal::RoundedOpenEntry>([&](std::mt19937_64& rng, int step) {
    const double f = static_cast<double>(rng() % 50) * 0.5;
    return internal::RoundedOpenEntry{internal::OrderedBits(internal::OrderKey(f)),
                                      static_cast<VertexId>(step % 97),
                                      tie(static_cast<double>(rng() % 7))};
  });
}

TEST(OpenList, RoundedKeysOrderLikeTheirValues) {
  // f, then the tie under each rule, then the vertex: the order of the floating-point keys.
  const std::vector<double> values = {-3.5, -1e-300,        0.0, 1e-300, 0.25,
                                      1.0,  std::sqrt(2.0), 2.0, 1e6,    1e300};
  for (double a : values) {
    for (double b : values) {
      EXPECT_EQ(internal::OrderedBits(a) < internal::OrderedBits(b), a < b) << a << " " << b;
    }
  }
  for (TieBreaking rule : {TieBreaking::kLargerG, TieBreaking::kSmallerG, TieBreaking::kNone}) {
    const internal::TieCode code(rule);
    for (double g1 : {0.0, 0.5, 1.0, 7.25, 1000.0}) {
      for (double g2 : {0.0, 0.5, 1.0, 7.25, 1000.0}) {
        EXPECT_EQ(code(g1) < code(g2), internal::TieKey(rule, g1) < internal::TieKey(rule, g2))
            << EnumToString(rule) << " " << g1 << " " << g2;
      }
    }
  }
  // Priorities equal up to rounding noise get the same key; the tie then decides.
  const double a = 3.0 + 2.0 * std::sqrt(2.0), b = std::sqrt(2.0) + 3.0 + std::sqrt(2.0);
  EXPECT_EQ(internal::OrderedBits(internal::OrderKey(a)),
            internal::OrderedBits(internal::OrderKey(b)));
}

}  // namespace
}  // namespace riskplan
