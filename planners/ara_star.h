// ARA* (Likhachev, Gordon & Thrun, "ARA*: Anytime A* with Provable Bounds on Sub-Optimality",
// NIPS 2003; procedures ImprovePath and Main of its figure 3) over any graph of the planners'
// graph concept: the inflation schedule of the thesis's staged pipeline (ch. 5.3) with the search
// reused between stages instead of restarted.
//
//   f(s) = g(s) + alpha * h_d(s) + h_s(s)      (eq. 5.9; AnytimeOptions::inflate_distance_only)
//
// Within a stage a vertex is expanded at most once (CLOSED); a closed vertex whose g improves
// goes to INCONS. Between stages INCONS moves into OPEN, OPEN is re-keyed for the next alpha and
// CLOSED is emptied, so the next stage only re-expands what the smaller weight changes. A stage
// ends when min over goal vertices of g <= min_OPEN f (the goal is a cell: its vertices are never
// expanded, their best g is f(goal)). After a stage, the path is within
//   eps' = min(alpha, g(goal) / min_{s in OPEN u INCONS u goal} (g(s) + h_d(s) + h_s(s)))
// of optimal (ARA*'s bound; h_d + h_s is admissible), reported as the suboptimality bound, and
// as kExact when it reaches 1. The stop condition is shared by all stages: when it interrupts a
// stage, the Summary carries the last completed stage's path and bound (an anytime answer), or
// the stop status if none completed.
//
// Each Solve starts from scratch on the current map (lazily reset state); map changes between
// solves are the business of Anytime D* (planners/anytime_dstar.h). Interface as D* Lite's.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "riskplan/planners/anytime_options.h"
#include "riskplan/planners/internal/endpoints.h"
#include "riskplan/planners/internal/key_heap.h"
#include "riskplan/planners/internal/lazy_records.h"
#include "riskplan/planners/internal/scratch_lifecycle.h"
#include "riskplan/planners/internal/stage_recorder.h"
#include "riskplan/planners/search_graph.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan {

namespace internal {

struct AraNode {
  double g;
  double hd;  // distance part of the heuristic
  double hs;  // smoothness part
  VertexId parent;
  std::int32_t heap;
  std::uint32_t closed;  // stage number in which it was expanded
  std::uint32_t incons;  // stage number in which it was put into INCONS
  std::uint32_t stamp;
  static void Init(AraNode& n) {
    n.g = std::numeric_limits<double>::infinity();
    n.hd = -1.0;  // not computed yet
    n.hs = 0.0;
    n.parent = kInvalidVertex;
    n.heap = -1;
    n.closed = 0;
    n.incons = 0;
  }
};

}  // namespace internal

template <class Graph>
class AraStar : public internal::ScratchLifecycle<AnytimeOptions> {
 public:
  using Heuristic = HeuristicOf<Graph>;

  explicit AraStar(const Graph& graph) : graph_(&graph), heap_(Positions{&records_}) {}
  AraStar(const AraStar&) = delete;
  AraStar& operator=(const AraStar&) = delete;

  void ResetCostModel(const Graph& graph) { graph_ = &graph; }
  void ResetGraph(const Graph& graph, const std::string& /*reason*/) { graph_ = &graph; }
  void Clear() {
    records_.Release();
    heap_.Release();
    incons_ = {};
  }

  // Runs the whole schedule from scratch (ARA*'s Main).
  SearchSummary Solve() {
    StopWatch watch;
    SearchSummary s;
    s.changed_cells = TakeChangedCells();
    if (!ValidateSetup(&s)) return s;
    if (!internal::ValidateQuery(*graph_, query_, &s)) return s;
    Begin(&s);
    double bound = kInf;
    for (std::size_t i = 0; i < options_.weight_schedule.size(); ++i) {
      const double alpha = options_.weight_schedule[i];
      const internal::StageRecorder stage(Graph::kName, alpha, s);
      if (i > 0) NextStage(alpha, &s);
      alpha_ = alpha;
      const bool completed = ImprovePath(&s, watch);
      stage.Record(completed, best_goal_g_, &s);
      if (!completed) break;
      if (std::isinf(best_goal_g_)) {
        s.status = SearchStatus::kNoPath;
        s.message = "the goal is not reachable from the start";
        break;
      }
      bound = std::min(alpha, best_goal_g_ / LowerBound());
      if (bound <= 1.0) break;
    }
    if (std::isfinite(bound)) {
      const SearchStatus stopped = s.status;
      const std::string why = s.message;
      ExtractPath(&s);
      if (stopped != SearchStatus::kSolved && stopped != SearchStatus::kNoPath) {
        s.note = "stopped during stage " + std::to_string(s.stages.size()) + " (" + why +
                 "): answer of the last completed stage";
      }
      s.message.clear();
      s.suboptimality_bound = std::max(1.0, bound);
      s.quality = bound <= 1.0 ? ResultQuality::kExact : ResultQuality::kBoundedSuboptimal;
    }
    s.time_in_seconds = watch.Seconds();
    return s;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  using Node = internal::AraNode;
  struct Positions {
    internal::LazyRecords<Node>* records;
    std::int32_t& operator()(VertexId v) const { return records->Raw(v).heap; }
  };

  Node& TouchWithHeuristic(VertexId v) {
    Node& n = records_.Touch(v);
    if (n.hd < 0.0) {
      const double full = (*h_full_)(v);
      n.hs = h_smooth_ ? (*h_smooth_)(v) : 0.0;
      n.hd = std::max(0.0, full - n.hs);
    }
    return n;
  }
  double F(const Node& n) const {
    return options_.inflate_distance_only ? n.g + alpha_ * n.hd + n.hs
                                          : n.g + alpha_ * (n.hd + n.hs);
  }
  internal::Key KeyOf(const Node& n) const { return {F(n), -n.g}; }  // ties: larger g first

  void Begin(SearchSummary* s) {
    records_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    heap_.Forget();
    incons_.clear();
    stage_ = 1;
    alpha_ = options_.weight_schedule.front();
    HeuristicOptions full;
    full.smoothness = options_.smoothness_heuristic;
    h_full_.emplace(graph_->MakeHeuristic(query_.goal, full, false));
    h_smooth_.reset();
    if (Graph::kHasHeadings && options_.smoothness_heuristic) {
      HeuristicOptions smooth = full;
      smooth.distance_weight = 0.0;
      h_smooth_.emplace(graph_->MakeHeuristic(query_.goal, smooth, false));
    }
    goal_cell_ = graph_->map().geometry().Id(query_.goal);
    best_goal_g_ = kInf;
    best_goal_ = kInvalidVertex;
    graph_->ForEachVertexAt(query_.start, query_.start_heading, [&](VertexId v) {
      Node& n = TouchWithHeuristic(v);
      n.g = 0.0;
      if (graph_->CellIdOf(v) == goal_cell_) {
        best_goal_g_ = 0.0;
        best_goal_ = v;
        return;
      }
      heap_.Insert(v, KeyOf(n));
      ++s->heap_pushes;
      ++s->key_updates;
    });
  }

  // Main's loop body between stages: INCONS into OPEN, re-key OPEN, CLOSED emptied.
  void NextStage(double alpha, SearchSummary* s) {
    alpha_ = alpha;
    for (VertexId v : incons_) {
      if (records_.Raw(v).heap < 0) {
        heap_.Insert(v, internal::Key{});
        ++s->heap_pushes;
      }
    }
    incons_.clear();
    heap_.RekeyAll([&](VertexId v) { return KeyOf(records_.Raw(v)); });
    s->key_updates += static_cast<std::int64_t>(heap_.Size());
    s->heap_updates += static_cast<std::int64_t>(heap_.Size());
    ++stage_;  // empties CLOSED and INCONS marks
  }

  // min over OPEN, INCONS and the goal of g + h (uninflated): a lower bound of the optimum.
  double LowerBound() const {
    double lb = best_goal_g_;
    for (std::size_t i = 0; i < heap_.Size(); ++i) {
      const Node& n = records_.Raw(heap_.At(i).v);
      lb = std::min(lb, n.g + n.hd + n.hs);
    }
    for (VertexId v : incons_) {
      const Node& n = records_.Raw(v);
      lb = std::min(lb, n.g + n.hd + n.hs);
    }
    return lb;
  }

  // ImprovePath. Returns false when the stop condition interrupted it (status set).
  bool ImprovePath(SearchSummary* s, const StopWatch& watch) {
    internal::StopChecker stop_checker(options_.stop, watch);
    if (stop_checker.CancelledAtStart(s)) return false;
    while (!heap_.Empty()) {
      const typename Heap::Entry top = heap_.Top();
      if (!(best_goal_g_ > top.key.k1)) break;  // f(goal) <= min_OPEN f
      if (stop_checker.ShouldStop(s->expansions, s)) return false;
      const VertexId u = top.v;
      heap_.Pop();
      ++s->heap_pops;
      Node& nu = records_.Raw(u);
      nu.closed = stage_;
      ++s->expansions;
      const double gu = nu.g;
      graph_->ForEachSuccessor(u, [&](VertexId w, double c) {
        const double ng = gu + c;
        Node& nw = TouchWithHeuristic(w);
        if (!(ng < nw.g)) return;
        nw.g = ng;
        nw.parent = u;
        ++s->generated;
        if (graph_->CellIdOf(w) == goal_cell_) {
          if (ng < best_goal_g_) best_goal_g_ = ng, best_goal_ = w;
          return;
        }
        if (nw.closed != stage_) {
          if (nw.heap >= 0) {
            heap_.Update(w, KeyOf(nw));
            ++s->heap_updates;
          } else {
            heap_.Insert(w, KeyOf(nw));
            ++s->heap_pushes;
          }
          ++s->key_updates;
        } else if (nw.incons != stage_) {
          nw.incons = stage_;
          incons_.push_back(w);
          ++s->reopened;
        }
      });
    }
    s->status = SearchStatus::kSolved;
    return true;
  }

  void ExtractPath(SearchSummary* s) {
    std::vector<VertexId> rev;
    for (VertexId v = best_goal_; v != kInvalidVertex; v = records_.Raw(v).parent) {
      rev.push_back(v);
      if (rev.size() > static_cast<std::size_t>(graph_->NumVertices())) break;
    }
    internal::FillPath(*graph_, std::vector<VertexId>(rev.rbegin(), rev.rend()), s);
    s->cost = s->breakdown.total;
    s->status = SearchStatus::kSolved;
  }

  using Heap = internal::IndexedKeyHeap<Positions>;

  const Graph* graph_;
  internal::LazyRecords<Node> records_;
  Heap heap_;
  std::vector<VertexId> incons_;
  std::optional<Heuristic> h_full_, h_smooth_;
  std::uint32_t stage_ = 1;
  double alpha_ = 1.0;
  CellId goal_cell_ = kInvalidCell;
  double best_goal_g_ = kInf;
  VertexId best_goal_ = kInvalidVertex;
};

}  // namespace riskplan
