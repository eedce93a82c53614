// A textbook Dijkstra (std::priority_queue, std::vector distances, no lazy reset, no heuristic):
// the oracle the planners are checked against. It shares only the graph's successor function with
// the code under test.
#pragma once

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "riskplan/core/types.h"

namespace riskplan::testing {

// Cost of the cheapest path from any of `sources` (all at cost 0) to any vertex whose cell is
// `goal_cell`; infinity if none.
template <class Graph>
double ReferenceDijkstra(const Graph& graph, const std::vector<VertexId>& sources,
                         CellId goal_cell) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(graph.NumVertices()), inf);
  using Item = std::pair<double, VertexId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (VertexId s : sources) {
    dist[static_cast<std::size_t>(s)] = 0.0;
    q.push({0.0, s});
  }
  while (!q.empty()) {
    const auto [d, u] = q.top();
    q.pop();
    if (d > dist[static_cast<std::size_t>(u)]) continue;
    if (graph.CellIdOf(u) == goal_cell) return d;
    graph.ForEachSuccessor(u, [&](VertexId v, double c) {
      if (d + c < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = d + c;
        q.push({d + c, v});
      }
    });
  }
  return inf;
}

}  // namespace riskplan::testing
