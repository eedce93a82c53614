// The repeated-search baseline: replanning from scratch after every change, with the
// search state reset lazily (generation stamps, planners/search_state.h) so a replan costs what
// it searches and nothing for clearing arrays -- the fair comparison for the incremental searches
// (design.md section 5). It has D* Lite's interface (Initialize, Solve, MoveStart,
// NotifyCellsChanged, ResetCostModel), so experiments can swap one for the other.
//
// Forward: A* (or Dijkstra) from the start vertices to the goal cell, BestFirstSearch itself.
// Backward: the same best-first search from the goal cell's vertices (all at g = 0) over
// predecessor edges to the start, with the graph's reverse heuristic h(start, v) (a lower bound of
// the cost FROM the start TO v); it ends when a start vertex is popped. Its path is read off the
// parent pointers, which point towards the goal. D* Lite searches in this direction, so the
// backward baseline separates the effect of the direction from that of reuse.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "planners/best_first_search.h"
#include "planners/internal/endpoints.h"
#include "planners/internal/improvement.h"
#include "planners/internal/open_list.h"
#include "planners/internal/stop_checker.h"
#include "planners/search_options.h"
#include "planners/search_state.h"
#include "planners/search_summary.h"

namespace riskplan {

enum class SearchDirection { kForward, kBackward };
template <>
struct EnumNames<SearchDirection> {
  static constexpr std::array<std::pair<SearchDirection, std::string_view>, 2> kNames{
      {{SearchDirection::kForward, "forward"}, {SearchDirection::kBackward, "backward"}}};
};

struct RepeatedSearchOptions {
  SearchDirection direction = SearchDirection::kForward;
  // Algorithm, weight and stop conditions of each search. The backward search supports kDijkstra,
  // kAStar and kWeightedAStar; its reverse heuristic has no smoothness or risk term.
  SearchOptions search;

  bool IsValid(std::string* error) const {
    if (direction == SearchDirection::kBackward && search.algorithm == SearchAlgorithm::kGreedy) {
      if (error) *error = "search.algorithm = greedy is not offered by the backward search";
      return false;
    }
    return search.IsValid(error);
  }
};

template <class Graph>
class RepeatedSearch {
 public:
  explicit RepeatedSearch(const Graph& graph) : graph_(&graph), forward_(graph) {}

  void Initialize(const SearchQuery& query, const RepeatedSearchOptions& options) {
    query_ = query;
    options_ = options;
    initialized_ = true;
  }
  // A search from scratch on the current graph (lazily reset state).
  SearchSummary Solve() {
    SearchSummary s;
    std::string error;
    if (!initialized_) {
      s.status = SearchStatus::kInvalidOptions;
      s.message = "Solve() called before Initialize()";
      return s;
    }
    if (!options_.IsValid(&error)) {
      s.status = SearchStatus::kInvalidOptions;
      s.message = error;
      return s;
    }
    if (options_.direction == SearchDirection::kForward) {
      s = forward_.Solve(query_, options_.search);
    } else {
      s = SolveBackward();
    }
    s.key_updates = s.heap_pushes;  // every push gives a vertex a new key
    s.changed_cells = pending_changed_cells_;
    pending_changed_cells_ = 0;
    return s;
  }
  void MoveStart(const Cell& cell, int heading = kAnyHeading) {
    query_.start = cell;
    query_.start_heading = heading;
  }
  // Nothing to repair: the next search reads the current map. Only counted.
  void NotifyCellsChanged(std::span<const CellId> cells) {
    pending_changed_cells_ += static_cast<std::int64_t>(cells.size());
  }
  void NotifyCellsChanged(const std::vector<CellId>& cells) {
    NotifyCellsChanged(std::span<const CellId>(cells));
  }
  void ResetCostModel(const Graph& graph) { ResetGraph(graph, ""); }
  void ResetGraph(const Graph& graph, const std::string& /*reason*/) {
    graph_ = &graph;
    forward_ = BestFirstSearch<Graph>(graph);
    state_.Release();
  }
  void Clear() {
    forward_.Clear();
    state_.Release();
    open_.Release();
  }
  const SearchQuery& query() const { return query_; }

 private:
  SearchSummary SolveBackward() {
    StopWatch watch;
    SearchSummary s;
    if (!internal::ValidateQuery(*graph_, query_, &s)) return s;
    RunBackward(&s, watch);
    s.time_in_seconds = watch.Seconds();
    return s;
  }

  void RunBackward(SearchSummary* s, const StopWatch& watch) {
    const SearchOptions& o = options_.search;
    HeuristicOptions hopt;
    hopt.distance_weight = o.algorithm == SearchAlgorithm::kDijkstra ? 0.0
                           : o.algorithm == SearchAlgorithm::kAStar  ? 1.0
                                                                     : o.heuristic_weight;
    const auto h = graph_->MakeHeuristic(query_.start, hopt, /*reverse=*/true);
    const bool exact = hopt.distance_weight <= 1.0;
    internal::StopChecker stop_checker(o.stop, watch);
    const CellId start_cell = graph_->map().geometry().Id(query_.start);
    start_vertices_.clear();
    graph_->ForEachVertexAt(query_.start, query_.start_heading,
                            [&](VertexId v) { start_vertices_.push_back(v); });
    auto is_start = [&](VertexId v) {
      if (graph_->CellIdOf(v) != start_cell) return false;
      for (VertexId w : start_vertices_) {
        if (w == v) return true;
      }
      return false;
    };

    state_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    open_.Clear();
    graph_->ForEachVertexAt(query_.goal, kAnyHeading, [&](VertexId v) {
      bool fresh;
      SearchNode& n = state_.Touch(v, &fresh);
      n.g = 0.0;
      n.h = h(v);
      open_.Push({n.h, 0.0f, v});
      ++s->heap_pushes;
    });
    if (stop_checker.CancelledAtStart(s)) return;
    while (!open_.Empty()) {
      const internal::OpenEntry top = open_.Pop();
      ++s->heap_pops;
      SearchNode& node = const_cast<SearchNode&>(state_.Get(top.v));
      if (top.f > node.g + node.h) continue;  // stale: g improved since this push
      if (is_start(top.v)) {
        std::vector<VertexId> path;
        for (VertexId v = top.v; v != kInvalidVertex; v = state_.Get(v).parent) path.push_back(v);
        internal::FillPath(*graph_, std::move(path), s);
        s->cost = node.g;
        s->status = SearchStatus::kSolved;
        if (exact) {
          s->quality = ResultQuality::kExact;
        } else {
          s->quality = ResultQuality::kBoundedSuboptimal;
          s->suboptimality_bound = o.heuristic_weight;
        }
        return;
      }
      if (stop_checker.ShouldStop(s->expansions, s)) return;
      state_.Close(top.v);
      ++s->expansions;
      const double g = node.g;
      graph_->ForEachPredecessor(top.v, [&](VertexId p, double c) {
        const double ng = g + c;
        bool fresh;
        SearchNode& m = state_.Touch(p, &fresh);
        if (fresh) m.h = h(p);
        if (!internal::Improves(ng, m.g)) return;  // see internal/improvement.h
        if (state_.Closed(p)) {
          if (!exact) return;
          ++s->reopened;
        }
        m.g = ng;
        m.parent = top.v;
        state_.Reopen(p);
        open_.Push({ng + m.h, internal::TieKey(TieBreaking::kLargerG, ng), p});
        ++s->heap_pushes;
        ++s->generated;
      });
    }
    s->status = SearchStatus::kNoPath;
    s->message = "the goal is not reachable from the start";
  }

  const Graph* graph_;
  BestFirstSearch<Graph> forward_;
  SearchQuery query_;
  RepeatedSearchOptions options_;
  bool initialized_ = false;
  std::int64_t pending_changed_cells_ = 0;
  SearchState state_;
  internal::OpenList open_;
  std::vector<VertexId> start_vertices_;
};

}  // namespace riskplan
