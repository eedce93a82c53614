// A graph with every edge turned round: the successors of v are the base graph's predecessors of
// v, with the same costs, and the heuristic towards a cell is the base graph's reverse heuristic
// (a lower bound of the cost FROM that cell). A forward search on it is the base graph's backward
// search, so the backward baseline (planners/repeated_search.h) runs the one best-first loop.
//
// A view for searching only: it holds a pointer to the base graph, which must outlive it, and
// leaves out ForEachSourceAffectedByCell (incremental repair stays on the base graph), so it is
// not a SearchGraph. Path costs are summed on the base graph (its edge order fixes the rounding).
#pragma once

#include "riskplan/planners/search_graph.h"

namespace riskplan {

template <class Graph>
class ReversedGraph {
 public:
  static constexpr const char* kName = Graph::kName;
  static constexpr bool kHasHeadings = Graph::kHasHeadings;

  explicit ReversedGraph(const Graph& base) : base_(&base) {}

  const Graph& base() const { return *base_; }
  decltype(auto) map() const { return base_->map(); }
  const CostModelOptions& cost() const { return base_->cost(); }
  static int HeadingOf(VertexId v) requires Graph::kHasHeadings { return Graph::HeadingOf(v); }

  VertexId NumVertices() const { return base_->NumVertices(); }
  template <class F>
  void ForEachSuccessor(VertexId v, F&& f) const {
    base_->ForEachPredecessor(v, f);
  }
  template <class F>
  void ForEachPredecessor(VertexId v, F&& f) const {
    base_->ForEachSuccessor(v, f);
  }
  template <class F>
  void ForEachVertexAt(const Cell& cell, int heading, F&& f) const {
    base_->ForEachVertexAt(cell, heading, f);
  }
  Cell CellOf(VertexId v) const { return base_->CellOf(v); }
  CellId CellIdOf(VertexId v) const { return base_->CellIdOf(v); }
  bool ContainsCell(const Cell& cell) const { return base_->ContainsCell(cell); }
  bool IsEnterable(CellId c) const { return base_->IsEnterable(c); }
  // The reversed edge u -> v is the base edge v -> u.
  void AccumulateEdge(VertexId u, VertexId v, CostBreakdown* breakdown) const {
    base_->AccumulateEdge(v, u, breakdown);
  }
  auto MakeHeuristic(const Cell& target, const HeuristicOptions& o, bool reverse) const {
    return base_->MakeHeuristic(target, o, !reverse);
  }

 private:
  const Graph* base_;
};

}  // namespace riskplan
