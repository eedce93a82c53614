// Anytime D* (Likhachev, Ferguson, Gordon, Stentz & Thrun, "Anytime Dynamic A*: An Anytime,
// Replanning Algorithm", ICAPS 2005; procedures key, UpdateState, ComputeOrImprovePath and Main
// of its figure 3): D* Lite's backward repair (planners/dstar_lite.h) combined with ARA*'s
// inflation schedule (planners/ara_star.h), so the thesis's staged pipeline (ch. 5.3) runs
// incrementally -- across alpha stages and across map updates.
//
//   key(s) = [rhs(s) + alpha * h(s_start, s) + k_m ; rhs(s)]   if g(s) > rhs(s) (overconsistent)
//            [g(s) + h(s_start, s) + k_m ; g(s)]               otherwise (underconsistent)
//
// Underconsistent vertices are keyed without inflation, so cost increases propagate before the
// inflated, overconsistent ones that depend on them (the paper's section 4). Within an iteration
// (one weight) a vertex is expanded as overconsistent at most once: when it becomes inconsistent
// again after that it goes to INCONS, not OPEN. An iteration ends as D* Lite's does (the virtual
// start vertex's key, see dstar_lite.h); then g(s*) <= alpha * optimum, and the path that follows
// the successor minimising c(s, s') + g(s') is reported with bound alpha.
//
// Main's loop per Solve(): if the map changed or the start moved since the last Solve, go back to
// the first weight (AnytimeOptions::restart_schedule_after_changes; else keep the current one),
// then run the remaining weights of the schedule: before each iteration INCONS moves into OPEN,
// CLOSED is emptied and, when the weight changed, OPEN is re-keyed (O(|OPEN|), as the paper does;
// k_m is then reset). Within an unchanged weight a start move is absorbed by k_m, as in D* Lite:
// k_m += alpha * h(s_last, s_start) keeps every key in OPEN a lower bound. The stop condition is
// shared by the iterations of one Solve; when it interrupts one, the Summary carries the last path
// completed in this Solve (the anytime answer) and the next Solve continues.
//
// Positive edge costs are assumed, as for D* Lite. Interface as D* Lite's.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "planners/anytime_options.h"
#include "planners/dstar_lite.h"
#include "planners/internal/backward_repair.h"
#include "planners/internal/endpoints.h"
#include "planners/internal/key_heap.h"
#include "planners/internal/lazy_records.h"
#include "planners/internal/path_cache.h"
#include "planners/search_summary.h"

namespace riskplan {

namespace internal {

struct AnytimeNode {
  double g;
  double rhs;
  std::int32_t heap;
  VertexId bp;           // a successor achieving rhs, as in D* Lite
  std::uint32_t closed;  // iteration in which it was expanded as overconsistent
  std::uint32_t incons;  // iteration in which it was put into INCONS
  std::uint32_t stamp;
  static void Init(AnytimeNode& n) {
    n.g = std::numeric_limits<double>::infinity();
    n.rhs = std::numeric_limits<double>::infinity();
    n.heap = -1;
    n.bp = kInvalidVertex;
    n.closed = 0;
    n.incons = 0;
  }
};

}  // namespace internal

template <class Graph>
class AnytimeDStar {
 public:
  using Heuristic =
      decltype(std::declval<const Graph&>().MakeHeuristic(Cell{}, HeuristicOptions{}, true));

  explicit AnytimeDStar(const Graph& graph) : graph_(&graph), heap_(Positions{&records_}) {}
  AnytimeDStar(const AnytimeDStar&) = delete;
  AnytimeDStar& operator=(const AnytimeDStar&) = delete;

  void Initialize(const SearchQuery& query, const AnytimeOptions& options) {
    options_ = options;
    query_ = query;
    initialized_ = true;
    RequestReinitialization("");
  }

  SearchSummary Solve() {
    StopWatch watch;
    SearchSummary s;
    counters_.MoveInto(&s);
    const double pending_seconds = s.time_in_seconds;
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
    if (records_.size() != static_cast<std::size_t>(graph_->NumVertices()) && !reinit_pending_) {
      RequestReinitialization("the graph changed size: vertex ids changed meaning");
    }
    if (!internal::ValidateQuery(*graph_, query_, &s)) {
      s.time_in_seconds = pending_seconds + watch.Seconds();
      return s;
    }
    const std::vector<double>& schedule = options_.weight_schedule;
    if (reinit_pending_) {
      s.reinitialized = true;
      s.note = reinit_reason_.empty() ? "first search" : reinit_reason_;
      Seed(&s);
    } else if (changed_) {
      if (options_.restart_schedule_after_changes) stage_ = 0;
      BeginIteration(schedule[stage_], &s);
    }
    changed_ = false;
    SearchSummary best;  // the last path completed in this Solve
    bool have_best = false;
    for (;;) {
      if (completed_) {
        if (stage_ + 1 >= schedule.size()) break;
        ++stage_;
        BeginIteration(schedule[stage_], &s);
      }
      StopWatch stage_watch;
      const std::int64_t expansions_before = s.expansions;
      const bool ok = ComputeOrImprovePath(&s, watch);
      StageSummary st;
      st.graph = Graph::kName;
      st.heuristic_weight = alpha_;
      st.expansions = s.expansions - expansions_before;
      st.time_in_seconds = stage_watch.Seconds();
      st.cost = rhs_start_;
      st.status =
          ok ? (std::isinf(rhs_start_) ? SearchStatus::kNoPath : SearchStatus::kSolved) : s.status;
      s.stages.push_back(st);
      if (!ok) break;
      completed_ = true;
      if (std::isinf(rhs_start_)) break;
      best = SearchSummary{};
      have_best = ExtractPath(&best);
      if (have_best) {
        best.suboptimality_bound = alpha_;
        best.quality = alpha_ <= 1.0 ? ResultQuality::kExact : ResultQuality::kBoundedSuboptimal;
      }
    }
    if (completed_ && !have_best && std::isfinite(rhs_start_)) {  // nothing left to improve
      have_best = ExtractPath(&best);
      best.suboptimality_bound = alpha_;
      best.quality = alpha_ <= 1.0 ? ResultQuality::kExact : ResultQuality::kBoundedSuboptimal;
    }
    if (have_best) {
      if (s.status != SearchStatus::kSolved) {
        s.note = "stopped at weight " + std::to_string(alpha_) + " (" + s.message +
                 "): answer of the last completed weight";
        s.message.clear();
      }
      s.status = SearchStatus::kSolved;
      s.path = std::move(best.path);
      s.vertices = std::move(best.vertices);
      s.breakdown = best.breakdown;
      s.cost = best.cost;
      s.quality = best.quality;
      s.suboptimality_bound = best.suboptimality_bound;
    } else if (s.status == SearchStatus::kSolved) {
      s.status = SearchStatus::kNoPath;
      s.message = std::isinf(rhs_start_) ? "the goal is not reachable from the start"
                                         : "internal error: no path along the g-values";
    }
    s.time_in_seconds = pending_seconds + watch.Seconds();
    return s;
  }

  void MoveStart(const Cell& cell, int heading = kAnyHeading) {
    StopWatch watch;
    query_.start = cell;
    query_.start_heading = heading;
    if (!initialized_ || reinit_pending_) return;
    changed_ = true;
    if (graph_->ContainsCell(cell)) {
      if (!(cell == last_start_)) {
        // Both key forms grow by at most alpha * h(s_last, s_start).
        k_m_ += alpha_ * internal::StartMoveStep(*graph_, last_start_, cell);
        heuristic_.emplace(graph_->MakeHeuristic(cell, HeuristicOptions{}, true));
      }
      last_start_ = cell;
      SetStartVertices();
    } else {
      start_vertices_.clear();
      start_cell_ = kInvalidCell;
    }
    counters_.seconds += watch.Seconds();
  }

  void NotifyCellsChanged(std::span<const CellId> cells) {
    if (!initialized_ || reinit_pending_ || cells.empty()) return;
    StopWatch watch;
    changed_ = true;
    changes_.Process(*graph_, cells, records_, goal_cell_, counters_,
                     [&](VertexId u, Node& n) { UpdateState(u, n, counters_); });
    counters_.seconds += watch.Seconds();
  }
  void NotifyCellsChanged(const std::vector<CellId>& cells) {
    NotifyCellsChanged(std::span<const CellId>(cells));
  }

  void ResetCostModel(const Graph& graph) {
    ResetGraph(graph, "the cost model changed: every edge cost changed, search restarted");
  }
  void ResetGraph(const Graph& graph, std::string reason) {
    graph_ = &graph;
    RequestReinitialization(std::move(reason));
  }
  void RequestReinitialization(std::string reason) {
    reinit_pending_ = true;
    reinit_reason_ = std::move(reason);
    counters_ = internal::RepairCounters{};
  }
  void Clear() {
    records_.Release();
    heap_.Release();
    incons_ = {};
    changes_.Release();
    path_cache_.Release();
    RequestReinitialization("state released by Clear()");
  }

  const SearchQuery& query() const { return query_; }
  double G(VertexId v) const {
    const Node* n = records_.Find(v);
    return n ? n->g : kInf;
  }
  double Rhs(VertexId v) const {
    if (IsGoal(v)) return 0.0;
    const Node* n = records_.Find(v);
    return n ? n->rhs : kInf;
  }
  // The weight of the last iteration run.
  double weight() const { return alpha_; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  using Node = internal::AnytimeNode;
  struct Positions {
    internal::LazyRecords<Node>* records;
    std::int32_t& operator()(VertexId v) const { return records->Raw(v).heap; }
  };
  using Heap = internal::IndexedKeyHeap<Positions>;

  bool IsGoal(VertexId v) const { return graph_->CellIdOf(v) == goal_cell_; }
  double H(VertexId v) const { return (*heuristic_)(v); }
  internal::Key KeyOf(VertexId v, const Node& n) const {
    if (n.g > n.rhs) return {n.rhs + alpha_ * H(v) + k_m_, n.rhs};
    return {n.g + H(v) + k_m_, n.g};
  }
  internal::Key StartKey() const { return {rhs_start_ + k_m_, rhs_start_}; }
  internal::Lookahead ComputeRhs(VertexId u) const {
    return internal::MinLookahead(*graph_, u, [this](VertexId v) { return G(v); });
  }
  void SetStartVertices() {
    start_vertices_.clear();
    graph_->ForEachVertexAt(query_.start, query_.start_heading,
                            [&](VertexId v) { start_vertices_.push_back(v); });
    start_cell_ = graph_->map().geometry().Id(query_.start);
    start_dirty_ = true;
  }
  void UpdateStartRhs() {
    rhs_start_ = kInf;
    for (VertexId v : start_vertices_) rhs_start_ = std::min(rhs_start_, G(v));
    start_underconsistent_ = false;
    for (VertexId v : start_vertices_) {
      const Node* n = records_.Find(v);
      if (n != nullptr && n->g == rhs_start_ && n->g < Rhs(v) && n->heap >= 0) {
        start_underconsistent_ = true;
      }
    }
    start_dirty_ = false;
  }

  // UpdateState's membership part: OPEN if inconsistent and not closed in this iteration, INCONS
  // if inconsistent and closed, neither if consistent. One deviation: a closed vertex that became
  // underconsistent is taken out of CLOSED and goes back into OPEN. In exact arithmetic that
  // cannot happen (the support whose g rose is keyed below it, by the second key component, and
  // expanded first), but on unit-cost grids the first components tie up to rounding, the order
  // can flip, and a vertex left in INCONS with its stale, too-low g breaks the bound (the g-values
  // then lead in a circle). Re-opening it, for the underconsistent and then the overconsistent
  // expansion, gives what the exact order would have.
  template <class Counters>
  void UpdateState(VertexId v, Node& n, Counters& c) {
    if (graph_->CellIdOf(v) == start_cell_) start_dirty_ = true;
    if (n.g < n.rhs && n.closed == iteration_) n.closed = 0;
    if (n.g != n.rhs) {
      if (n.closed != iteration_) {
        const internal::Key k = KeyOf(v, n);
        if (n.heap >= 0) {
          if (heap_.KeyOf(v) == k) return;
          heap_.Update(v, k);
          ++c.heap_updates;
        } else {
          heap_.Insert(v, k);
          ++c.heap_pushes;
        }
        ++c.key_updates;
      } else if (n.incons != iteration_) {
        n.incons = iteration_;
        incons_.push_back(v);
      }
    } else if (n.heap >= 0) {
      heap_.Remove(v);
      ++c.heap_updates;
    }
  }

  void Seed(SearchSummary* s) {
    records_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    heap_.Forget();
    incons_.clear();
    iteration_ = 1;
    stage_ = 0;
    alpha_ = options_.weight_schedule.front();
    completed_ = false;
    k_m_ = 0.0;
    last_start_ = query_.start;
    goal_cell_ = graph_->map().geometry().Id(query_.goal);
    heuristic_.emplace(graph_->MakeHeuristic(query_.start, HeuristicOptions{}, true));
    SetStartVertices();
    changes_.Snapshot(*graph_);
    path_cache_.Reset();
    graph_->ForEachVertexAt(query_.goal, kAnyHeading, [&](VertexId v) {
      Node& n = records_.Touch(v);
      n.rhs = 0.0;
      UpdateState(v, n, *s);
    });
    reinit_pending_ = false;
    reinit_reason_.clear();
  }

  // Main, between iterations: INCONS into OPEN, CLOSED emptied, OPEN re-keyed if alpha changed.
  void BeginIteration(double alpha, SearchSummary* s) {
    const bool rekey = alpha != alpha_;
    alpha_ = alpha;
    ++iteration_;
    if (iteration_ == 0) iteration_ = 1;
    for (VertexId v : incons_) {
      Node& n = records_.Raw(v);
      if (n.g != n.rhs && n.heap < 0) {
        heap_.Insert(v, KeyOf(v, n));
        ++s->heap_pushes;
        ++s->key_updates;
      }
    }
    incons_.clear();
    if (rekey) {
      k_m_ = 0.0;
      heap_.RekeyAll([&](VertexId v) { return KeyOf(v, records_.Raw(v)); });
      s->heap_updates += static_cast<std::int64_t>(heap_.Size());
      s->key_updates += static_cast<std::int64_t>(heap_.Size());
    }
    completed_ = false;
    start_dirty_ = true;
  }

  // ComputeOrImprovePath, with D* Lite's lazy re-keying ({14''}) for the k_m keys.
  bool ComputeOrImprovePath(SearchSummary* s, const StopWatch& watch) {
    internal::StopChecker stop_checker(options_.stop, watch);
    UpdateStartRhs();
    if (stop_checker.CancelledAtStart(s)) return false;
    const auto update = [this, s](VertexId p, Node& m) { UpdateState(p, m, *s); };
    while (!heap_.Empty()) {
      const typename Heap::Entry top = heap_.Top();
      if (start_dirty_) UpdateStartRhs();
      // As D* Lite's {10''}, robust to rounding ties (dstar_lite.h, "Floating point").
      if (top.key.k1 > StartKey().k1 + internal::KeyTieTolerance(rhs_start_ + k_m_) &&
          !start_underconsistent_) {
        break;
      }
      if (stop_checker.ShouldStop(s->expansions, s)) return false;
      const VertexId u = top.v;
      Node& n = records_.Raw(u);
      const internal::Key k_new = KeyOf(u, n);
      if (top.key < k_new) {
        heap_.Update(u, k_new);
        ++s->heap_updates;
        ++s->key_updates;
        continue;
      }
      ++s->expansions;
      heap_.Pop();
      ++s->heap_pops;
      if (graph_->CellIdOf(u) == start_cell_) start_dirty_ = true;
      if (n.g > n.rhs) {
        n.g = n.rhs;
        n.closed = iteration_;
        internal::LowerPredecessors(*graph_, u, n.g, goal_cell_, records_, s, update);
      } else {
        const double g_old = n.g;
        n.g = kInf;
        internal::RaisePredecessors(
            *graph_, u, g_old, goal_cell_, records_, s,
            [this](VertexId p) { return ComputeRhs(p); }, update);
        UpdateState(u, n, *s);
      }
    }
    if (start_dirty_) UpdateStartRhs();
    s->status = SearchStatus::kSolved;
    return true;
  }

  // Back-pointers first (reusing the previous path's valid part, internal/path_cache.h), accepted
  // when the path costs no more than rhs(s*); else the paper's walk over argmin c(s, s') + g(s').
  bool ExtractPath(SearchSummary* s) {
    const auto g_of = [this](VertexId v) { return G(v); };
    const VertexId first = internal::BestStartVertex(start_vertices_, g_of);
    if (first == kInvalidVertex) return false;
    const std::size_t limit = static_cast<std::size_t>(graph_->NumVertices());
    auto bp_of = [&](VertexId v) {
      const Node* n = records_.Find(v);
      return n ? n->bp : kInvalidVertex;
    };
    if (path_cache_.Extract(*graph_, first, goal_cell_, bp_of, limit, s)) {
      if (s->breakdown.total <= rhs_start_ + 1e-9 * std::max(1.0, rhs_start_)) {
        s->cost = s->breakdown.total;
        s->status = SearchStatus::kSolved;
        return true;
      }
    }
    path_cache_.Reset();
    return internal::WalkLookaheadPath(*graph_, first, goal_cell_, g_of, limit, s);
  }

  const Graph* graph_;
  AnytimeOptions options_;
  SearchQuery query_;
  bool initialized_ = false;
  bool reinit_pending_ = true;
  std::string reinit_reason_;
  bool changed_ = false;

  internal::LazyRecords<Node> records_;
  Heap heap_;
  std::vector<VertexId> incons_;
  std::optional<Heuristic> heuristic_;
  std::uint32_t iteration_ = 1;
  std::size_t stage_ = 0;
  double alpha_ = 1.0;
  bool completed_ = false;
  double k_m_ = 0.0;
  Cell last_start_;
  CellId goal_cell_ = kInvalidCell;
  CellId start_cell_ = kInvalidCell;
  std::vector<VertexId> start_vertices_;
  double rhs_start_ = kInf;
  bool start_underconsistent_ = false;
  bool start_dirty_ = true;
  internal::ChangeProcessor<Graph> changes_;
  internal::PathCache<Graph> path_cache_;
  internal::RepairCounters counters_;
};

}  // namespace riskplan
