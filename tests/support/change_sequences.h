// Seeded random map changes and path checks for the incremental and warm-started searches:
// a sensor-like stream of cell updates (cost increases, decreases, cells becoming known or
// unknown) around the start, along the path or anywhere, plus the oracle every repair is held to:
// a fresh textbook Dijkstra on the current map.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/search_summary.h"
#include "tests/support/reference_dijkstra.h"

namespace riskplan::testing {

enum class ChangeKind { kBlock, kFree, kRisky, kUnknown };

// Applies `count` random changes to `map` and returns DenseRiskMap::Finalize()'s changed cells.
// Cells are drawn near `near` (within 2 cells; where sensors see), from `path`, or anywhere. The
// last cell of `path` (the goal) is changed only one time in eight it is drawn, so most sequences
// keep a reachable goal.
template <class Graph>
std::vector<CellId> RandomChanges(const Graph& graph, DenseRiskMap& map, std::mt19937_64& rng,
                                  int count, const Cell& near, const std::vector<Cell>& path) {
  const GridGeometry& geo = map.geometry();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    Cell c;
    const double where = u(rng);
    if (where < 0.45) {
      c = Cell{near.x + static_cast<int>(rng() % 5) - 2, near.y + static_cast<int>(rng() % 5) - 2,
               near.z + static_cast<int>(rng() % 3) - 1};
    } else if (where < 0.8 && !path.empty()) {
      c = path[rng() % path.size()];
    } else {
      c = Cell{static_cast<int>(rng() % geo.nx()), static_cast<int>(rng() % geo.ny()),
               static_cast<int>(rng() % geo.nz())};
    }
    if (!graph.ContainsCell(c)) continue;
    if (!path.empty() && c == path.back() && rng() % 8 != 0) continue;
    const CellId id = geo.Id(c);
    if (!map.IsKnown(id)) {  // unknown -> known: mostly free, sometimes an obstacle
      map.SetKnown(id, u(rng) < 0.7 ? static_cast<float>(0.05 * u(rng)) : 1.0f);
      continue;
    }
    switch (static_cast<ChangeKind>(rng() % 4)) {
      case ChangeKind::kBlock:
        map.SetKnown(id, 1.0f);
        break;
      case ChangeKind::kFree:
        map.SetKnown(id, 0.0f);
        break;
      case ChangeKind::kRisky:
        map.SetKnown(id, static_cast<float>(0.4 * u(rng)));
        break;
      case ChangeKind::kUnknown:
        map.SetUnknown(id);
        break;
    }
  }
  return map.Finalize();
}

// The fresh-search oracle: cheapest cost from the start vertices to the goal cell.
template <class Graph>
double FreshCost(const Graph& graph, const Cell& start, int heading, const Cell& goal) {
  std::vector<VertexId> sources;
  graph.ForEachVertexAt(start, heading, [&](VertexId v) { sources.push_back(v); });
  return ReferenceDijkstra(graph, sources, graph.map().geometry().Id(goal));
}

// Every step of the path is an edge of the current graph, it runs from a start vertex to the goal
// cell, and its edge costs add up to the reported cost and breakdown.
template <class Graph>
void ExpectValidPath(const Graph& graph, const SearchSummary& s, const Cell& start, int heading,
                     const Cell& goal) {
  ASSERT_FALSE(s.vertices.empty());
  ASSERT_EQ(s.path.size(), s.vertices.size());
  EXPECT_EQ(s.path.front(), start);
  EXPECT_EQ(s.path.back(), goal);
  bool from_start = false;
  graph.ForEachVertexAt(start, heading, [&](VertexId v) { from_start |= v == s.vertices.front(); });
  EXPECT_TRUE(from_start) << "the path does not begin at a start vertex";
  double sum = 0.0;
  for (std::size_t i = 1; i < s.vertices.size(); ++i) {
    double edge = std::numeric_limits<double>::infinity();
    graph.ForEachSuccessor(s.vertices[i - 1], [&](VertexId v, double c) {
      if (v == s.vertices[i]) edge = std::min(edge, c);
    });
    ASSERT_TRUE(std::isfinite(edge)) << "step " << i << " is not an edge of the current graph";
    sum += edge;
  }
  EXPECT_NEAR(sum, s.cost, 1e-9 * std::max(1.0, s.cost));
  EXPECT_NEAR(s.breakdown.total, s.cost, 1e-9 * std::max(1.0, s.cost));
}

inline bool RelativelyEqual(double a, double b, double tol = 1e-9) {
  return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

}  // namespace riskplan::testing
