// The graph concept every search is written against: exactly the members the searches, the
// incremental repairs and the navigation agent call. A graph is a value type over a PlanningMap;
// vertex ids are dense ints 0 .. NumVertices() - 1, so searches keep their per-vertex state in
// flat arrays.
//
// Every graph header checks itself with static_assert(SearchGraph<Graph<PlanningMapArchetype>>),
// so a member that is missing or has the wrong signature fails at the graph's definition rather
// than deep inside a search template.
#pragma once

#include <concepts>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "riskplan/core/check.h"
#include "riskplan/core/types.h"
#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/heuristics.h"
#include "riskplan/planners/planning_map.h"

namespace riskplan {

namespace internal {
// Callables of the shapes the concept passes to the graph's visitors.
inline constexpr auto kVisitVertex = [](VertexId) {};
inline constexpr auto kVisitEdge = [](VertexId, double) {};
inline constexpr auto kVisitCell = [](CellId) {};
}  // namespace internal

template <class G>
concept SearchGraph = requires(const G& g, VertexId v, CellId c, const Cell& cell, int heading,
                               const HeuristicOptions& ho, CostBreakdown* breakdown) {
  // The map it was built on and the cost model its edges price.
  requires PlanningMap<std::remove_cvref_t<decltype(g.map())>>;
  { g.cost() } -> std::convertible_to<const CostModelOptions&>;
  // A short name ("2d", "cell", "pose") for logs and test names.
  { G::kName } -> std::convertible_to<const char*>;
  // Whether a vertex carries a heading (then HeadingOf(v) gives it, and start headings matter).
  { G::kHasHeadings } -> std::convertible_to<bool>;
  requires !G::kHasHeadings || requires {
    { G::HeadingOf(v) } -> std::convertible_to<int>;
  };

  // Vertex ids are 0 .. NumVertices() - 1.
  { g.NumVertices() } -> std::convertible_to<VertexId>;
  // f(v, cost) for every edge u -> v; f(u, cost) for every edge u -> v (backward, incremental).
  g.ForEachSuccessor(v, internal::kVisitEdge);
  g.ForEachPredecessor(v, internal::kVisitEdge);
  // The vertices located at a cell: the one with `heading`, or all of them for kAnyHeading.
  g.ForEachVertexAt(cell, heading, internal::kVisitVertex);
  { g.CellOf(v) } -> std::convertible_to<Cell>;
  { g.CellIdOf(v) } -> std::convertible_to<CellId>;
  // Whether a cell is in the graph's domain (the 2-D graph: its altitude layer).
  { g.ContainsCell(cell) } -> std::convertible_to<bool>;
  // The cell's risk is at most the cost model's ceiling.
  { g.IsEnterable(c) } -> std::convertible_to<bool>;
  // Adds the edge u -> v's distance, turn and risk terms to a breakdown.
  g.AccumulateEdge(v, v, breakdown);
  // Every vertex with an outgoing edge whose cost or existence depends on cell c (a superset is
  // allowed): what an incremental search re-examines when c's risk changes.
  g.ForEachSourceAffectedByCell(c, internal::kVisitVertex);
  // A callable h(v) -> double towards `cell` (reverse: a backward search's heuristic towards the
  // start); admissible unless the options ask for the risk term.
  { g.MakeHeuristic(cell, ho, true)(v) } -> std::convertible_to<double>;
};

// The type of a graph's heuristic callable, for searches that keep one between calls. The
// `reverse` flag of MakeHeuristic is a run-time choice: both directions have this type.
template <class G>
using HeuristicOf =
    decltype(std::declval<const G&>().MakeHeuristic(Cell{}, HeuristicOptions{}, false));

// Vertex ids are 32-bit: a graph indexes at most this many vertices.
inline constexpr std::int64_t kMaxVertices = std::numeric_limits<VertexId>::max();

// Whether a graph of `vertices` vertices can be indexed; otherwise false and a message naming
// the graph and the count (`what`: "the pose-lifted graph", "the cell graph").
inline bool VertexCountFits(std::int64_t vertices, const std::string& what, std::string* error) {
  if (vertices <= kMaxVertices) return true;
  if (error) {
    *error = what + " would have " + std::to_string(vertices) +
             " vertices, more than the 2^31 - 1 a graph can index";
  }
  return false;
}

// A map with only the declarations PlanningMap asks for: the graph headers instantiate their
// templates on it to check SearchGraph without depending on a concrete map.
struct PlanningMapArchetype {
  const GridGeometry& geometry() const;
  double Risk(CellId) const;
  bool IsKnown(CellId) const;
  double PriorRisk(int) const;
};
static_assert(PlanningMap<PlanningMapArchetype>);

}  // namespace riskplan
