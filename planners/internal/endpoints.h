// Validation of a query's endpoints against a graph (planners-internal).
#pragma once

#include <sstream>
#include <string>

#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::internal {

template <class Graph>
bool CheckEndpoint(const Graph& graph, const Cell& c, const char* what, SearchStatus status,
                   SearchSummary* summary) {
  const bool inside = graph.ContainsCell(c);
  if (inside && graph.IsEnterable(graph.map().geometry().Id(c))) return true;
  // Only now build the message: a std::ostringstream costs about a microsecond, which every
  // repair of an incremental search would pay twice.
  std::ostringstream msg;
  if (!inside) {
    msg << what << " " << ToString(c) << " is outside the " << Graph::kName << " graph";
  } else {
    msg << what << " " << ToString(c) << " is blocked: risk "
        << graph.map().Risk(graph.map().geometry().Id(c)) << " exceeds max_cell_risk "
        << graph.cost().max_cell_risk;
  }
  summary->status = status;
  summary->message = msg.str();
  return false;
}

// The checks before a replanning search's Solve: it was initialised and its options are valid.
// False, with s's status and message saying why, when it may not run.
template <class Options>
bool ValidateSetup(bool initialized, const Options& options, SearchSummary* s) {
  if (!initialized) {
    s->status = SearchStatus::kInvalidOptions;
    s->message = "Solve() called before Initialize()";
    return false;
  }
  std::string error;
  if (!options.IsValid(&error)) {
    s->status = SearchStatus::kInvalidOptions;
    s->message = error;
    return false;
  }
  return true;
}

template <class Graph>
bool ValidateQuery(const Graph& graph, const SearchQuery& q, SearchSummary* summary) {
  if (q.start_heading != kAnyHeading && (q.start_heading < 0 || q.start_heading >= kNumHeadings)) {
    summary->status = SearchStatus::kInvalidStart;
    summary->message = "start heading " + std::to_string(q.start_heading) +
                       " is not a heading (0..9, or -1 for any)";
    return false;
  }
  return CheckEndpoint(graph, q.start, "start", SearchStatus::kInvalidStart, summary) &&
         CheckEndpoint(graph, q.goal, "goal", SearchStatus::kInvalidGoal, summary);
}

// Fills path cells, vertices and the cost breakdown from a vertex sequence.
template <class Graph>
void FillPath(const Graph& graph, std::vector<VertexId> vertices, SearchSummary* summary) {
  summary->breakdown = CostBreakdown{};
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    graph.AccumulateEdge(vertices[i - 1], vertices[i], &summary->breakdown);
  }
  summary->path.clear();
  for (VertexId v : vertices) summary->path.push_back(graph.CellOf(v));
  summary->vertices = std::move(vertices);
}

}  // namespace riskplan::internal
