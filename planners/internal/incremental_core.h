// The lifecycle D* Lite (planners/dstar_lite.h) and Anytime D* (planners/anytime_dstar.h) share
// (planners-internal): both search backwards from the goal cell with one-step lookaheads, treat
// the start as a virtual vertex s* joined to the start cell's vertices by zero-cost edges, absorb
// start moves into k_m and repair edge-cost changes through the back-pointers. This class holds
// that state and the steps built on it -- setup and re-initialisation, the checks before a Solve,
// seeding the goal, start moves, change processing, the compute-shortest-path loop ({10''}-{28''})
// and path extraction -- once; the two searches supply, as policy members of `Derived` (CRTP),
// only what tells them apart:
//
//   Key KeyOf(VertexId, const Node&) const       the key of an inconsistent vertex
//   bool ReachedStart(const Key& top) const      the loop's termination test {10''}
//   void UpdateVertex(VertexId, Node&, C&)       queueing a vertex whose g or rhs changed, with
//                                                Requeue / Dequeue below (C: the counters)
//   void Search(const StopWatch&, bool seeded, SearchSummary*)
//                                                Solve's body once the checks passed (`seeded`:
//                                                the state was just (re)built), with
//                                                ComputeShortestPath and ExtractPathAlong
//   void OnExpandedOverconsistent(Node&)         after g := rhs (Anytime D*: into CLOSED)
//   bool UsesHeuristic() const                   false: h = 0 and k_m stays 0
//   double StartMoveWeight() const               k_m += weight * h(s_last, s_start)
//   void OnChange()                              the start moved or cells changed
//   void ResetPolicyState()                      when the search (re)starts, before the goal is
//                                                seeded
//   static constexpr bool kPopUnderconsistent    pop an underconsistent top before raising it
//                                                (else UpdateVertex re-keys or removes it)
//   static constexpr bool kCachedPathMayBeCheaper  accept a cached path costing less than rhs(s*)
//                                                (a bound, not an exact value, is known)
//
// Derived declares `friend` this class for its private policy members, forwards its constructor
// and inherits the public interface (Initialize, Solve, MoveStart, NotifyCellsChanged,
// ResetCostModel, ResetGraph, RequestReinitialization, Clear, query, graph, G, Rhs, k_m,
// QueueSize).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/planners/internal/backward_repair.h"
#include "riskplan/planners/internal/banded_key_heap.h"
#include "riskplan/planners/internal/change_processor.h"
#include "riskplan/planners/internal/deferred_changes.h"
#include "riskplan/planners/internal/endpoints.h"
#include "riskplan/planners/internal/lazy_records.h"
#include "riskplan/planners/internal/path_cache.h"
#include "riskplan/planners/internal/stamped_array.h"
#include "riskplan/planners/internal/stop_checker.h"
#include "riskplan/planners/search_graph.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::internal {

template <class Derived, class Graph, class Node, class Options, int kHeapArity = 4>
class IncrementalCore {
 public:
  using Heuristic = HeuristicOf<Graph>;

  explicit IncrementalCore(const Graph& graph) : graph_(&graph), heap_(Positions{&records_}) {}
  IncrementalCore(const IncrementalCore&) = delete;
  IncrementalCore& operator=(const IncrementalCore&) = delete;

  // Setup: a new query (goal, start) and options. The search itself runs in Solve(); invalid
  // options or endpoints are reported there, through the Summary's status.
  void Initialize(const SearchQuery& query, const Options& options) {
    options_ = options;
    query_ = query;
    initialized_ = true;
    RequestReinitialization("");
  }

  // Computes (first call) or repairs (later calls) the path from the current start to the goal
  // cell: BeginSolve's checks and seeding, then Derived's Search. Never restarts unless the state
  // had to be re-initialised (Summary::reinitialized). The Summary's time includes what
  // MoveStart and NotifyCellsChanged spent since the last Solve.
  SearchSummary Solve() {
    StopWatch watch;
    SearchSummary s;
    double pending_seconds = 0.0;
    bool seeded = false;
    if (!BeginSolve(watch, &s, &pending_seconds, &seeded)) return s;
    derived().Search(watch, seeded, &s);
    s.time_in_seconds = pending_seconds + watch.Seconds();
    return s;
  }

  // The robot moved (or the caller wants a path from elsewhere). Keys stay valid through k_m:
  // k_m += weight * h(s_last, s_start) ({38''}-{39''}); no vertex is touched.
  void MoveStart(const Cell& cell, int heading = kAnyHeading) {
    StopWatch watch;
    query_.start = cell;
    query_.start_heading = heading;
    if (!initialized_ || reinit_pending_) return;
    derived().OnChange();
    if (graph_->ContainsCell(cell)) {
      if (!(cell == last_start_) && derived().UsesHeuristic()) {
        k_m_ += derived().StartMoveWeight() * StartMoveStep(*graph_, last_start_, cell);
        heuristic_.emplace(graph_->MakeHeuristic(cell, HeuristicOptions{}, true));
        ForgetHeuristicValues();
      }
      last_start_ = cell;
      SetStartVertices();
    } else {
      start_vertices_.clear();  // reported as kInvalidStart by Solve
      start_cell_ = kInvalidCell;
    }
    counters_.seconds += watch.Seconds();
  }

  // The risk of these cells changed (DenseRiskMap::Finalize's result: any order, duplicates
  // allowed). Re-examines every vertex whose outgoing edges depend on them ({40''}-{47''},
  // internal/change_processor.h), now or, for a cell that stays enterable and whose change
  // cannot reach the start's key yet, when the search gets there ("Deferred changes" below).
  void NotifyCellsChanged(std::span<const CellId> cells) {
    if (!initialized_ || reinit_pending_ || cells.empty()) return;
    StopWatch watch;
    derived().OnChange();
    if constexpr (kCachesMoves<Graph, Node>) {  // cached legal-move sets (backward_repair.h)
      for (CellId c : cells) {
        graph_->ForEachSourceAffectedByCell(c, [&](VertexId v) {
          if (records_.Touched(v)) records_.Raw(v).moves = kMovesUnknown;
        });
      }
    }
    std::span<const CellId> now = cells;
    if (options_.defer_distant_changes) {
      now = SplitOffDistantChanges(cells);
      counters_.deferred_cells += static_cast<std::int64_t>(cells.size() - now.size());
    }
    ProcessChanges(now, counters_,
                   [&](VertexId u, Node& n) { derived().UpdateVertex(u, n, counters_); });
    counters_.changed_cells += static_cast<std::int64_t>(cells.size());
    counters_.seconds += watch.Seconds();
  }
  void NotifyCellsChanged(const std::vector<CellId>& cells) {
    NotifyCellsChanged(std::span<const CellId>(cells));
  }

  // The cost model changed (a new graph over the same map with other lambda, turn costs...):
  // every edge changed, so the next Solve starts over and says so.
  void ResetCostModel(const Graph& graph) {
    ResetGraph(graph, "the cost model changed: every edge cost changed, search restarted");
  }
  // Another graph object (rebuilt after the map grew, or over another map): vertex ids may have
  // changed meaning, so the next Solve starts over and reports `reason`.
  void ResetGraph(const Graph& graph, std::string reason) {
    graph_ = &graph;
    RequestReinitialization(std::move(reason));
  }
  // Discards the search state; the next Solve searches from scratch and reports `reason`.
  void RequestReinitialization(std::string reason) {
    reinit_pending_ = true;
    reinit_reason_ = std::move(reason);
    counters_ = RepairCounters{};
  }
  // Releases the memory; the next Solve re-initialises.
  void Clear() {
    records_.Release();
    heap_.Release();
    changes_.Release();
    path_cache_.Release();
    h_cache_.Release();
    deferred_.Release();
    waiting_lookaheads_.Release();
    deferred_now_ = {};
    RequestReinitialization("state released by Clear()");
  }

  const SearchQuery& query() const { return query_; }
  const Graph& graph() const { return *graph_; }
  double G(VertexId v) const {
    const Node* n = records_.Find(v);
    return n ? n->g : kInf;
  }
  double Rhs(VertexId v) const {
    if (IsGoal(v)) return 0.0;
    const Node* n = records_.Find(v);
    return n ? n->rhs : kInf;
  }
  double k_m() const { return k_m_; }
  std::size_t QueueSize() const { return heap_.Size(); }
  // Changed cells still waiting to be processed ("Deferred changes").
  std::size_t DeferredCells() const { return deferred_.Waiting(); }

 protected:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  // The heap band's width above the start key, relative to it. 3-D navigation (`riskplan navigate
  // --world default --problems 5 --seed 1 --planners staged,anytime-dstar`, two alternating runs
  // each): 0.02, 0.05 and 0.1 gave the same median replan (134.8-145.6 us), 0.05 the lowest p95
  // (2.6 ms against 4.0-5.1 ms: a narrower band is flushed more often, a wider one sifts more).
  static constexpr double kQueueBand = 0.05;
  struct Positions {
    LazyRecords<Node>* records;
    std::int32_t& operator()(VertexId v) const { return records->Raw(v).heap; }
  };
  using Heap = BandedKeyHeap<Positions, kHeapArity>;

  Derived& derived() { return static_cast<Derived&>(*this); }
  const Derived& derived() const { return static_cast<const Derived&>(*this); }

  bool IsGoal(VertexId v) const { return graph_->CellIdOf(v) == goal_cell_; }
  // h(s_start, v). On graphs with headings the reverse heuristic depends on v's cell alone (the
  // pose graph's has no smoothness term: planners/pose_graph.h), while a repair computes keys of
  // the same cells over and over (each of ten headings, each update, each lazy re-key) and the
  // 3-D distance bound costs a hundred or so instructions: so it is computed once per cell and
  // start, in a cache stamped with the start (heuristic_generation_).
  double H(VertexId v) const {
    if (!heuristic_) return 0.0;
    if constexpr (Graph::kHasHeadings) {
      HeuristicCacheEntry& e = h_cache_[static_cast<std::size_t>(graph_->CellIdOf(v))];
      if (e.stamp != h_cache_.generation()) {
        e.stamp = h_cache_.generation();
        e.h = (*heuristic_)(v);
      }
      return e.h;
    } else {
      return (*heuristic_)(v);
    }
  }
  // A new start or search: the cached heuristic values are stale.
  void ForgetHeuristicValues() {
    if constexpr (Graph::kHasHeadings) {
      h_cache_.Begin(static_cast<std::size_t>(graph_->map().geometry().NumCells()));
    }
  }
  Lookahead ComputeRhs(VertexId u) const {
    return MinLookahead(*graph_, u, [this](VertexId v) { return G(v); });
  }

  // The start of every Solve: counters carried over from the calls since the last one, the
  // checks of the options, the graph's size and the endpoints, and (first call, or after a
  // re-initialisation was requested) seeding. False when the search cannot run: `s` then says
  // why. `pending_seconds`: the time spent in MoveStart / NotifyCellsChanged since, which the
  // Summary's time includes.
  bool BeginSolve(const StopWatch& watch, SearchSummary* s, double* pending_seconds, bool* seeded) {
    counters_.MoveInto(s);
    *pending_seconds = s->time_in_seconds;
    *seeded = false;
    if (!ValidateSetup(initialized_, options_, s)) return false;
    if (records_.size() != static_cast<std::size_t>(graph_->NumVertices()) && !reinit_pending_) {
      RequestReinitialization("the graph changed size (" + std::to_string(records_.size()) +
                              " -> " + std::to_string(graph_->NumVertices()) +
                              " vertices): vertex ids changed meaning");
    }
    if (!ValidateQuery(*graph_, query_, s)) {
      s->time_in_seconds = *pending_seconds + watch.Seconds();
      return false;
    }
    if (reinit_pending_) {
      s->reinitialized = true;
      s->note = reinit_reason_.empty() ? "first search" : reinit_reason_;
      Seed(s);
      *seeded = true;
    }
    return true;
  }

  // rhs(s*) and whether a queued start vertex supporting it is underconsistent (see "Goal and
  // start" in dstar_lite.h).
  void UpdateStartRhs() {
    rhs_start_ = kInf;
    for (VertexId v : start_vertices_) rhs_start_ = std::min(rhs_start_, G(v));
    start_underconsistent_ = false;
    for (VertexId v : start_vertices_) {
      const Node* n = records_.Find(v);
      if (n != nullptr && n->g == rhs_start_ && n->g < Rhs(v) && n->heap != Heap::kAbsent) {
        start_underconsistent_ = true;
      }
    }
    start_dirty_ = false;
  }
  void SetStartVertices() {
    start_vertices_.clear();
    graph_->ForEachVertexAt(query_.start, query_.start_heading,
                            [&](VertexId v) { start_vertices_.push_back(v); });
    start_cell_ = graph_->map().geometry().Id(query_.start);
    start_dirty_ = true;
  }

  // UpdateVertex's queue step for an inconsistent v with key k: inserted, re-keyed, or left.
  template <class Counters>
  void Requeue(VertexId v, const Node& n, const Key& k, Counters& c) {
    if (n.heap != Heap::kAbsent) {
      if (heap_.KeyOf(v) == k) return;
      heap_.Update(v, k);
      ++c.heap_updates;
    } else {
      heap_.Insert(v, k);
      ++c.heap_pushes;
    }
    ++c.key_updates;
  }
  // UpdateVertex's step for a consistent v: out of the queue.
  template <class Counters>
  void Dequeue(VertexId v, const Node& n, Counters& c) {
    if (n.heap != Heap::kAbsent) {
      heap_.Remove(v);
      ++c.heap_updates;
    }
  }

  // Initialize() of the papers ({02''}-{06''}), with lazily reset records. Called by BeginSolve
  // once the endpoints are known to be inside the graph.
  void Seed(SearchSummary* s) {
    records_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    heap_.Forget();
    derived().ResetPolicyState();
    k_m_ = 0.0;
    last_start_ = query_.start;
    goal_cell_ = graph_->map().geometry().Id(query_.goal);
    if (derived().UsesHeuristic()) {
      heuristic_.emplace(graph_->MakeHeuristic(query_.start, HeuristicOptions{}, true));
      ForgetHeuristicValues();
    } else {
      heuristic_.reset();
    }
    SetStartVertices();
    changes_.Snapshot(*graph_);
    deferred_.Begin(static_cast<std::size_t>(graph_->map().geometry().NumCells()));
    waiting_lookaheads_.Begin(static_cast<std::size_t>(graph_->map().geometry().NumCells()));
    path_cache_.Reset();
    graph_->ForEachVertexAt(query_.goal, kAnyHeading, [&](VertexId v) {
      Node& n = records_.Touch(v);
      n.rhs = 0.0;
      derived().UpdateVertex(v, n, *s);
    });
    reinit_pending_ = false;
    reinit_reason_.clear();
  }

  // {10''}-{28''} (Anytime D*'s ComputeOrImprovePath), with lazy re-keying ({14''}). Returns
  // true and sets s->status to kSolved when the loop ends by its own condition; false when the
  // stop condition interrupted it (s says why).
  bool ComputeShortestPath(SearchSummary* s, const StopWatch& watch) {
    StopChecker stop_checker(options_.stop, watch);
    UpdateStartRhs();
    if (stop_checker.CancelledAtStart(s)) return false;
    const auto update = [this, s](VertexId p, Node& m) { derived().UpdateVertex(p, m, *s); };
    for (;;) {
      if (heap_.Empty()) {
        if (ProcessDeferredUpTo(StartLimit(), s)) continue;
        break;
      }
      if (heap_.HeapBandEmpty()) {  // every queued key is at least the bucket's bound
        if (start_dirty_) UpdateStartRhs();
        if (ProcessDeferredUpTo(heap_.Bound().k1, s)) continue;
        if (derived().ReachedStart(heap_.Bound())) {
          if (ProcessDeferredUpTo(StartLimit(), s)) continue;
          break;
        }
        heap_.Flush();
      }
      const typename Heap::Entry top = heap_.Top();
      if (ProcessDeferredUpTo(top.key.k1, s)) continue;
      if (start_dirty_) UpdateStartRhs();
      // {10''}, robust to ties: see "Floating point" in dstar_lite.h.
      if (derived().ReachedStart(top.key)) {
        if (ProcessDeferredUpTo(StartLimit(), s)) continue;
        break;
      }
      if (stop_checker.ShouldStop(s->expansions, s)) return false;
      const VertexId u = top.v;
      Node& n = records_.Raw(u);
      const Key k_new = derived().KeyOf(u, n);  // {13''}
      if (top.key < k_new) {                    // {14''}-{15''}: k_m or h grew
        heap_.Update(u, k_new);
        ++s->heap_updates;
        ++s->key_updates;
        continue;
      }
      ++s->expansions;
      const bool overconsistent = n.g > n.rhs;
      if (overconsistent || Derived::kPopUnderconsistent) {
        heap_.Pop();
        ++s->heap_pops;
      }
      if (graph_->CellIdOf(u) == start_cell_) start_dirty_ = true;
      if (overconsistent) {  // {16''}-{21''}: becomes consistent
        n.g = n.rhs;
        derived().OnExpandedOverconsistent(n);
        LowerPredecessors(*graph_, u, n.g, goal_cell_, records_, s, update);
      } else {  // {22''}-{28''}: g raised to infinity
        const double g_old = n.g;
        n.g = kInf;
        RaisePredecessors(
            *graph_, u, g_old, goal_cell_, records_, s,
            [this](VertexId p, Node& m) {
              return MinLookaheadOf(*graph_, p, m, [this](VertexId v) { return G(v); });
            },
            update);
        derived().UpdateVertex(u, n, *s);  // {28''} for s = u: rhs(u) does not depend on g(u)
      }
    }
    if (start_dirty_) UpdateStartRhs();
    NarrowQueue();
    s->status = SearchStatus::kSolved;
    return true;
  }

  // Deferred changes. A changed cell c that is enterable before and after its change (its risk
  // changed: the edges into c's vertices changed cost, no edge appeared or vanished) can only
  // make a source u inconsistent through an edge u -> w with w at c, and the key u then needs is
  // at least
  //   c(u, w) + g(w) + h(u) + k_m >= g(w) + h(w) + k_m >= B(c) = min over w at c of g(w) + h(w) +
  //   k_m
  // (h consistent; for Anytime D*'s overconsistent keys alpha * h(u) >= h(u)). A rhs(u) that
  // missed the change is wrong only along such an edge, so until the loop's top key or the start's
  // reaches B(c), processing c can change nothing the loop expands or the path reads: the cell
  // waits (internal/deferred_changes.h) and is processed, with every other waiting cell whose
  // bound was reached, before the loop pops a key at or above B(c) or stops below it. Meanwhile:
  // an expansion of w offers the new costs to every predecessor (so B(c), taken with g(w) before,
  // stays a lower bound for the edges still missed); a lookahead at u reads the new costs anyway;
  // a start move raises k_m by at most h(s_last, s_start), which keeps B(c) a lower bound as it
  // keeps the queued keys; a re-key with k_m reset recomputes B (ReboundDeferred). A cell that
  // changes again keeps the lower bound, or is processed at once when it cannot wait (it became
  // blocked, or its bound is below the start's). Cells no vertex of which has a finite g offer
  // nothing (change_processor.h) and are dropped. In the 3-D navigation 62 % of the enterable
  // changed cells with a reached vertex have B above the start's key when they arrive
  // (docs/notes/incremental_candidates.md).
  //
  // Returns the cells to process now: `cells` itself when none waits, else a reordered copy's
  // prefix.
  std::span<const CellId> SplitOffDistantChanges(std::span<const CellId> cells) {
    if (start_dirty_) UpdateStartRhs();
    const double limit = StartLimit();
    if (!std::isfinite(limit)) return cells;
    const CellId num_cells = graph_->map().geometry().NumCells();
    deferred_now_.clear();
    bool any_deferred = false;
    for (CellId c : cells) {
      if (c < 0 || c >= num_cells || !changes_.WasEnterable(c) || !graph_->IsEnterable(c)) {
        if (c >= 0 && c < num_cells) deferred_.Cancel(c);
        deferred_now_.push_back(c);
        continue;
      }
      const double b = DeferredBound(c);
      if (b == kInf) {  // no vertex at c reached: nothing to offer (kept waiting if it was)
        any_deferred = true;
        continue;
      }
      if (b > limit) {
        deferred_.Defer(c, b);
        any_deferred = true;
      } else {
        deferred_.Cancel(c);
        deferred_now_.push_back(c);
      }
    }
    if (!any_deferred) return cells;
    return deferred_now_;
  }
  // B(c) above (+infinity when no vertex at c has a finite g).
  double DeferredBound(CellId c) const {
    double b = kInf;
    if constexpr (Graph::kHasHeadings) {  // h depends on the cell alone (H): one lookup
      VertexId first = kInvalidVertex;
      graph_->ForEachVertexAt(graph_->map().geometry().CellOf(c), kAnyHeading, [&](VertexId w) {
        if (first == kInvalidVertex) first = w;
        b = std::min(b, G(w));
      });
      if (b == kInf) return kInf;
      return b + H(first) + k_m_;
    } else {
      graph_->ForEachVertexAt(graph_->map().geometry().CellOf(c), kAnyHeading,
                              [&](VertexId w) { b = std::min(b, G(w) + H(w)); });
      return b + k_m_;
    }
  }
  // The first key component up to which the start's key counts as reached (its tie tolerance
  // included): waiting cells with a bound up to it are processed before the loop stops.
  double StartLimit() const {
    const double k1 = derived().StartKey().k1;
    return k1 + KeyTieTolerance(k1);
  }
  // Waiting lookaheads (graphs with HasCellLookahead: the pose graph). When an edge out of a
  // source cell s vanishes (a cell its move depends on became blocked) or gets dearer along a
  // back-pointer, the lookaheads of s's vertices must be recomputed, and they can only rise:
  // until then rhs(u) for u at s may lie below its true value, but never below the value it had,
  // so u, and every vertex whose rhs was derived through g(u), keeps a key of at least
  //   L(s) = min over u at s of min(g(u), rhs(u)) + h(u) + k_m
  // (h consistent; alpha * h >= h for Anytime D*'s keys). An offer that lowers rhs(u) meanwhile is
  // an edge of the current graph, so it gives the true value whenever it lies below the old one.
  // So when L(s) lies above the start's key the recomputation waits (waiting_lookaheads_) and is
  // done, like a waiting change, before the loop pops a key at or above L(s) or stops below it.
  // The lookaheads a cell that opened needs are never deferred: its own vertices' rhs was not
  // maintained while it was blocked, so no old value bounds the new one. In the 3-D navigation 76 %
  // of the source cells to recompute have L above the start's key when they are marked
  // (docs/notes/incremental_candidates.md).
  template <class Counters, class Update>
  void ProcessChanges(std::span<const CellId> cells, Counters& counters, Update&& update) {
    if constexpr (HasCellLookahead<Graph>) {
      if (options_.defer_distant_changes) {
        if (start_dirty_) UpdateStartRhs();
        const double limit = StartLimit();
        if (std::isfinite(limit)) {
          changes_.Process(*graph_, cells, records_, goal_cell_, counters, update,
                           [&](CellId source) {
                             const double b = LookaheadBound(source);
                             if (!(b > limit) || b == kInf) return false;
                             waiting_lookaheads_.Defer(source, b);
                             ++counters.deferred_lookaheads;
                             return true;
                           });
          return;
        }
      }
    }
    changes_.Process(*graph_, cells, records_, goal_cell_, counters, update);
  }
  // L(s) above (+infinity when no vertex at s has a finite g or rhs).
  double LookaheadBound(CellId source) const {
    double b = kInf;
    for (int t = 0; t < kNumHeadings; ++t) {
      const Node* n = records_.Find(Graph::VertexOf(source, t));
      if (n != nullptr) b = std::min(b, std::min(n->g, n->rhs));
    }
    if (b == kInf) return kInf;
    return b + H(Graph::VertexOf(source, 0)) + k_m_;
  }
  // Processes every waiting cell and lookahead whose bound is at most `k1` (plus the tie
  // tolerance); true if there was one.
  bool ProcessDeferredUpTo(double k1, SearchSummary* s) {
    if (deferred_.Waiting() == 0 && waiting_lookaheads_.Waiting() == 0) [[likely]]
      return false;
    return ProcessWaitingUpTo(k1, s);
  }
  // Out of line, so that the loop's common path (nothing waits) stays as small as it was.
  [[gnu::noinline]] bool ProcessWaitingUpTo(double k1, SearchSummary* s) {
    const double limit = k1 + KeyTieTolerance(k1);
    const bool cells = deferred_.Waiting() > 0 && deferred_.MinBound() <= limit;
    const bool lookaheads =
        waiting_lookaheads_.Waiting() > 0 && waiting_lookaheads_.MinBound() <= limit;
    if (!cells && !lookaheads) return false;
    RepairCounters counters;
    const auto update = [&](VertexId u, Node& n) { derived().UpdateVertex(u, n, *s); };
    if (cells) {
      deferred_now_.clear();
      deferred_.TakeUpTo(limit, &deferred_now_);
      ProcessChanges(std::span<const CellId>(deferred_now_), counters, update);
    }
    if constexpr (HasCellLookahead<Graph>) {
      if (lookaheads) {
        deferred_now_.clear();
        waiting_lookaheads_.TakeUpTo(limit, &deferred_now_);
        changes_.Recompute(*graph_, std::span<const CellId>(deferred_now_), records_, goal_cell_,
                           counters, update);
      }
    }
    counters.MoveInto(s);
    ++s->deferred_processed;
    return true;
  }
  // After the keys were rebuilt with k_m = 0 (Anytime D*'s re-key at a falling weight).
  void ReboundDeferred() {
    deferred_.Rebound([this](CellId c) { return DeferredBound(c); });
    if constexpr (HasCellLookahead<Graph>) {
      waiting_lookaheads_.Rebound([this](CellId c) { return LookaheadBound(c); });
    }
  }
  // Whether rhs(u) may lag a waiting change or lookahead: some successor of u lies at a waiting
  // cell, or u's own lookahead waits.
  bool LagsDeferredChange(VertexId u) const {
    if (waiting_lookaheads_.Waiting() > 0 && waiting_lookaheads_.IsWaiting(graph_->CellIdOf(u))) {
      return true;
    }
    if (deferred_.Waiting() == 0) return false;
    bool lags = false;
    graph_->ForEachSuccessor(
        u, [&](VertexId w, double) { lags = lags || deferred_.IsWaiting(graph_->CellIdOf(w)); });
    return lags;
  }

  // Once a search has ended with a finite start key, the queue keeps the keys up to a band above
  // it in its heap and the rest in a bucket (internal/banded_key_heap.h): a repair seldom expands
  // beyond the band, and queueing into the bucket costs no sift.
  void NarrowQueue() {
    if (heap_.Banded()) return;
    const double t = BandThreshold();
    if (std::isfinite(t)) heap_.Narrow(t);
  }
  // The threshold for the current start key: a relative band above it (+infinity when the start
  // key is).
  double BandThreshold() const {
    const double k1 = derived().StartKey().k1;
    if (!std::isfinite(k1)) return kInf;
    return k1 + KeyTieTolerance(k1) + kQueueBand * std::max(1.0, std::abs(k1));
  }

  // The path from the best start vertex: back-pointers, reusing the previous path's still valid
  // goal-side part and its breakdown (internal/path_cache.h), accepted when its cost agrees with
  // rhs(s*) (or, with kCachedPathMayBeCheaper, does not exceed it); otherwise -- rounding ties
  // can leave a back-pointer on an equally good but different successor -- the papers' walk over
  // argmin c(s, s') + g(s') (O(length x degree)). False when no start vertex has a finite g or
  // the g-values do not lead to the goal.
  bool ExtractPathAlong(SearchSummary* s) {
    const auto g_of = [this](VertexId v) { return G(v); };
    const VertexId first = BestStartVertex(start_vertices_, g_of);
    if (first == kInvalidVertex) return false;
    const std::size_t limit = static_cast<std::size_t>(graph_->NumVertices());
    auto bp_of = [&](VertexId v) {
      const Node* n = records_.Find(v);
      return n ? n->bp : kInvalidVertex;
    };
    if (path_cache_.Extract(*graph_, first, goal_cell_, bp_of, limit, s)) {
      const double tol = 1e-9 * std::max(1.0, rhs_start_);
      const bool accept = Derived::kCachedPathMayBeCheaper
                              ? s->breakdown.total <= rhs_start_ + tol
                              : std::abs(s->breakdown.total - rhs_start_) <= tol;
      if (accept) {
        s->cost = s->breakdown.total;
        s->status = SearchStatus::kSolved;
        return true;
      }
    }
    path_cache_.Reset();
    return WalkLookaheadPath(*graph_, first, goal_cell_, g_of, limit, s);
  }

  const Graph* graph_;
  Options options_;
  SearchQuery query_;
  bool initialized_ = false;
  bool reinit_pending_ = true;
  std::string reinit_reason_;

  LazyRecords<Node> records_;
  Heap heap_;
  std::optional<Heuristic> heuristic_;
  struct HeuristicCacheEntry {
    double h;
    std::uint32_t stamp;
  };
  mutable StampedArray<HeuristicCacheEntry> h_cache_;  // per cell, for H() on graphs with headings
  double k_m_ = 0.0;
  Cell last_start_;
  CellId goal_cell_ = kInvalidCell;
  CellId start_cell_ = kInvalidCell;
  std::vector<VertexId> start_vertices_;
  double rhs_start_ = kInf;
  bool start_underconsistent_ = false;
  bool start_dirty_ = true;
  ChangeProcessor<Graph> changes_;
  DeferredChanges deferred_;
  DeferredChanges waiting_lookaheads_;  // source cells whose lookaheads wait (see above)
  std::vector<CellId> deferred_now_;    // scratch: the cells to process now
  PathCache<Graph> path_cache_;
  RepairCounters counters_;
};

}  // namespace riskplan::internal
