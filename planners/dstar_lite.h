// D* Lite (Koenig & Likhachev, "D* Lite", AAAI 2002), the optimised version of its figure 4
// (lines {01''}-{48''} cited below), over any graph of the planners' graph concept.
//
// The search runs backwards, from the goal towards the moving start: g(s) estimates the cost from
// s to the goal, and
//   rhs(s) = min over edges s -> s' of c(s, s') + g(s')     (the one-step lookahead; 0 at the goal)
// (ForEachSuccessor). A vertex is locally consistent when g(s) == rhs(s); the priority queue U
// holds exactly the inconsistent vertices, keyed by
//   key(s) = [min(g(s), rhs(s)) + h(s_start, s) + k_m ;  min(g(s), rhs(s))]      ({01''})
// where h(s_start, s) is the graph's reverse heuristic (MakeHeuristic(start, ..., reverse=true):
// a consistent lower bound of the cost FROM the start cell TO s) and k_m accumulates
// h(s_last, s_start) over the robot's moves ({38''}), so the keys already in U stay lower bounds
// and need no re-sorting when the start moves. Expanding u (popping it) walks its predecessors
// (ForEachPredecessor), the vertices whose rhs depends on g(u).
//
// Goal and start. The goal is a cell: every vertex at it (all ten headings of the pose graph) has
// rhs = 0 and is never recomputed -- together they act as one virtual goal vertex joined to them
// by zero-cost edges. The start is a pose, or a cell with kAnyHeading; either way it is a virtual
// start vertex s* with zero-cost edges to its vertices (ForEachVertexAt), so rhs(s*) = min g over
// them. s* has no predecessors, so g(s*) is kept equal to rhs(s*) (always consistent, never in U).
// The termination test {10''} then reads: continue while U.TopKey() < [rhs(s*) + k_m; rhs(s*)]
// (made robust to rounding, below), or while a start vertex v with g(v) = rhs(s*) is
// underconsistent (g(v) < rhs(v)). The second
// clause is the paper's "rhs(s_start) > g(s_start)" moved onto the start vertices: over the
// zero-cost edge s* -> v the keys of s* and v tie in both components, so the key test alone
// would accept a stale g(v) after a cost increase.
//
// Edge costs must be positive (every objective with a distance term): with zero-cost edges the
// second key component no longer orders a vertex after its successors, which D* Lite's
// correctness argument needs. The safest objective in risk-free space has zero-cost edges; use a
// static search there.
//
// Edge-cost changes arrive as sets of cells whose risk changed (DenseRiskMap::Finalize(), or the
// OctoMap map's equivalent). A changed cell changes every edge entering it -- in the pose graph all
// ten headings -- and, through the corner-cutting rule, edges beside it. They are processed as
// the optimised version's {40''}-{47''} (internal/change_processor.h): the old edge costs are
// gone, but rhs(u) = c_old(u, bp(u)) + g(bp(u)) is known through the back-pointer, so a cost
// increase recomputes rhs(u) only when the edge was u's argmin, a decrease lowers rhs(u) to
// c_new + g, and an edge into a vertex with g = infinity (nobody's argmin, offering nothing) is
// skipped. A change no search ever reached costs a few record reads and no heap operation.
//
// Invariants after every public call (CheckInvariants verifies them, for tests):
//   * rhs(s) = min_{s'} c(s, s') + g(s') for every s not at the goal whose cell is enterable
//     (current edge costs). The graphs give a blocked cell's vertices outgoing edges but no
//     incoming ones, so they are nobody's successor and their rhs is never read;
//   * s is in U  <=>  g(s) != rhs(s);
//   * a key in U is a lower bound of the vertex's current CalculateKey (lazy re-keying, {14''}).
// After Solve returns kSolved: rhs(s*) is the optimal cost, and following, from the best start
// vertex, the successor s' minimising c(s, s') + g(s') traces an optimal path (Koenig & Likhachev,
// LPA* Theorem on tracing shortest paths, mirrored).
//
// Floating point. Three places of the paper assume exact arithmetic.
//  * An offer c(s, u) + g(u) lowers rhs(s) only when it is better by more than a relative 1e-12
//    (internal/improvement.h): otherwise rounding noise between equal sums makes vertices that
//    were already expanded inconsistent again, and the first search re-expands most of an open
//    map (Summary::reopened counts the consistent vertices whose rhs fell).
//  * {26''} asks whether rhs(s) was supported by u, "rhs(s) = c(s, u) + g_old". The predecessor
//    and successor enumerations of a graph may add the same cost terms in a different order (the
//    pose graph does), so that test is made with a relative tolerance of 1e-12: a false positive
//    only costs one extra rhs recomputation, never correctness.
//  * {10''} relies on the second key component to order vertices whose first components tie. On
//    unit-cost grids mathematically equal first components (g + h along different octile paths)
//    differ in their last bits, so a stale underconsistent vertex tying with the start can look
//    larger and the repair stops early (seen on MovingAI maps: the g-values then lead in a
//    circle). The loop therefore runs until U.TopKey().k1 exceeds the start's k1 by more than a
//    relative 1e-10 -- later than the paper's test, never earlier. The extra expansions are the
//    vertices tied with the start's k1 and with k2 >= rhs(s*), i.e. with h = 0: the start cell's.
//    The heap is still ordered by the exact keys, so every remaining entry is beyond the tie.
//
// Tie-breaking. The paper's second key component min(g, rhs) expands, among vertices whose
// first components tie, those nearest the goal first; on open grids that is every cell of the
// parallelogram of optimal paths, and the loop above runs until the first component exceeds the
// start's, so all of them are expanded. DStarLiteOptions::tie_breaking chooses the order:
// larger g (-min(g, rhs), nearest the start first: the backward analogue of A*'s larger-g rule),
// smaller g (the paper's) or none. While U holds no underconsistent vertex (a count kept by
// UpdateVertex), every queued vertex is overconsistent and its g becomes final when it is
// expanded (a consistent h, as in A*), so the loop may stop as soon as the start is consistent
// and the top key is not below the start's, ties decided by the second component: the first
// search then expands about what forward A* does. While an underconsistent vertex is queued the
// loop keeps the rounding-robust test on the first component alone, and either order of ties is
// then correct (it only decides which tied vertex goes first), but not equally fast: larger g
// first lets a raised vertex be expanded before the tied vertices nearer the goal that decide its
// new value, so a large raise can re-expand each vertex many times (DStarLiteOptions).
//
// Lifecycle (OMPL): construct on a graph; Initialize(query, options) (setup); Solve() any number
// of times -- between calls, MoveStart and NotifyCellsChanged describe what changed, and Solve
// continues the previous search rather than restarting. An interrupted Solve (budget, time,
// cancel) leaves a consistent state, and the next Solve continues it. Changing the cost model
// (lambda, turn costs...) changes every edge at once: ResetCostModel re-initialises, as does a
// graph whose size changed (the map grew), and the next Summary says so (reinitialized, note).
// Clear() releases the memory.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "planners/internal/backward_repair.h"
#include "planners/internal/change_processor.h"
#include "planners/internal/endpoints.h"
#include "planners/internal/key_heap.h"
#include "planners/internal/lazy_records.h"
#include "planners/internal/path_cache.h"
#include "planners/internal/stop_checker.h"
#include "planners/search_options.h"
#include "planners/search_summary.h"

namespace riskplan {

struct DStarLiteOptions {
  // Focus the search with the graph's reverse distance lower bound h(s_start, s); false gives
  // h = 0 (an incremental backward Dijkstra). Either way the result is exact.
  bool use_heuristic = true;
  // Order among keys with equal first components (their second component, below). Smaller g
  // (the paper's) is the default: with larger g first, a repair that raises a large region (a
  // maze corridor found blocked) re-expands its vertices over and over -- 512 M expansions and
  // 176 s for one replan on maze512-4-0, scenario line 8952, against 1.0 M for the whole
  // navigation with smaller g first. docs/PERFORMANCE.md measures the three.
  TieBreaking tie_breaking = TieBreaking::kSmallerG;
  StopCondition stop;

  bool IsValid(std::string* error) const { return stop.IsValid(error); }
};

namespace internal {

// Per-vertex record of the incremental searches: 32 bytes, g and rhs side by side (every
// expansion reads both), the heap position and the back-pointer in the same cache line.
struct IncrementalNode {
  double g;
  double rhs;
  std::int32_t heap;  // position in U, -1 when absent
  VertexId bp;        // a successor achieving rhs (kInvalidVertex at the goal or rhs = inf)
  std::uint32_t stamp;
  std::uint32_t under;  // 1 while queued underconsistent (g < rhs), else 0
  static void Init(IncrementalNode& n) {
    n.g = std::numeric_limits<double>::infinity();
    n.rhs = std::numeric_limits<double>::infinity();
    n.heap = -1;
    n.bp = kInvalidVertex;
    n.under = 0;
  }
};
static_assert(sizeof(IncrementalNode) == 32);

}  // namespace internal

// kHeapArity: the d of U's d-ary heap (4 by default; the repair benchmark compares 2).
template <class Graph, int kHeapArity = 4>
class DStarLite {
 public:
  using Heuristic =
      decltype(std::declval<const Graph&>().MakeHeuristic(Cell{}, HeuristicOptions{}, true));

  explicit DStarLite(const Graph& graph) : graph_(&graph), heap_(Positions{&records_}) {}
  DStarLite(const DStarLite&) = delete;
  DStarLite& operator=(const DStarLite&) = delete;

  // Setup: a new query (goal, start) and options. The search itself runs in Solve(); invalid
  // options or endpoints are reported there, through the Summary's status.
  void Initialize(const SearchQuery& query, const DStarLiteOptions& options) {
    options_ = options;
    query_ = query;
    initialized_ = true;
    RequestReinitialization("");
  }

  // Computes (first call) or repairs (later calls) the shortest path from the current start to the
  // goal cell. Never restarts unless the state had to be re-initialised (Summary::reinitialized).
  SearchSummary Solve() {
    StopWatch watch;
    SearchSummary s;
    counters_.MoveInto(&s);
    const double pending_seconds = s.time_in_seconds;
    if (!initialized_) {
      s.status = SearchStatus::kInvalidOptions;
      s.message = "Solve() called before Initialize()";
      return s;
    }
    std::string error;
    if (!options_.IsValid(&error)) {
      s.status = SearchStatus::kInvalidOptions;
      s.message = error;
      return s;
    }
    if (records_.size() != static_cast<std::size_t>(graph_->NumVertices()) && !reinit_pending_) {
      RequestReinitialization("the graph changed size (" + std::to_string(records_.size()) +
                              " -> " + std::to_string(graph_->NumVertices()) +
                              " vertices): vertex ids changed meaning");
    }
    if (!internal::ValidateQuery(*graph_, query_, &s)) {
      s.time_in_seconds = pending_seconds + watch.Seconds();
      return s;
    }
    if (reinit_pending_) {
      s.reinitialized = true;
      s.note = reinit_reason_.empty() ? "first search" : reinit_reason_;
      Seed(&s);
    }
    ComputeShortestPath(&s, watch);
    if (s.status == SearchStatus::kSolved) {
      if (std::isinf(rhs_start_)) {
        s.status = SearchStatus::kNoPath;
        s.message = "the goal is not reachable from the start";
      } else {
        ExtractPath(&s);
      }
    }
    s.time_in_seconds = pending_seconds + watch.Seconds();
    return s;
  }

  // The robot moved (or the caller wants a path from elsewhere). Keys stay valid through k_m:
  // k_m += h(s_last, s_start) ({38''}-{39''}); no vertex is touched.
  void MoveStart(const Cell& cell, int heading = kAnyHeading) {
    StopWatch watch;
    query_.start = cell;
    query_.start_heading = heading;
    if (!initialized_ || reinit_pending_) return;
    if (graph_->ContainsCell(cell)) {
      if (!(cell == last_start_) && options_.use_heuristic) {
        k_m_ += internal::StartMoveStep(*graph_, last_start_, cell);
        heuristic_.emplace(graph_->MakeHeuristic(cell, HeuristicOptions{}, true));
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
  // allowed). Re-examines every vertex whose outgoing edges depend on them ({40''}-{47''}, with
  // rhs recomputed from the successors since the old costs are not known).
  void NotifyCellsChanged(std::span<const CellId> cells) {
    if (!initialized_ || reinit_pending_ || cells.empty()) return;
    StopWatch watch;
    changes_.Process(*graph_, cells, records_, goal_cell_, counters_,
                     [&](VertexId u, Node& n) { UpdateVertex(u, n, counters_); });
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
    counters_ = internal::RepairCounters{};
  }
  // Releases the memory; the next Solve re-initialises.
  void Clear() {
    records_.Release();
    heap_.Release();
    changes_.Release();
    path_cache_.Release();
    RequestReinitialization("state released by Clear()");
  }

  const SearchQuery& query() const { return query_; }
  const Graph& graph() const { return *graph_; }
  double G(VertexId v) const {
    const internal::IncrementalNode* n = records_.Find(v);
    return n ? n->g : kInf;
  }
  double Rhs(VertexId v) const {
    if (IsGoal(v)) return 0.0;
    const internal::IncrementalNode* n = records_.Find(v);
    return n ? n->rhs : kInf;
  }
  double k_m() const { return k_m_; }
  std::size_t QueueSize() const { return heap_.Size(); }

  // Verifies the invariants of the file comment over every vertex; O(V * degree), for tests.
  bool CheckInvariants(std::string* error) const {
    if (reinit_pending_) return true;
    for (VertexId v = 0; v < graph_->NumVertices(); ++v) {
      const internal::IncrementalNode* n = records_.Find(v);
      const double g = n ? n->g : kInf;
      const double rhs = n ? n->rhs : kInf;
      const bool queued = n != nullptr && n->heap >= 0;
      if (!IsGoal(v) && graph_->IsEnterable(graph_->CellIdOf(v))) {
        const double want = ComputeRhs(v).rhs;
        // A lookahead may stay a relative kImprovementTolerance above the exact minimum
        // (internal/improvement.h), plus the rounding of differently ordered sums.
        const double tol =
            internal::SupportTolerance(want) + internal::kImprovementTolerance * std::abs(want);
        if (!(want == rhs || std::abs(want - rhs) <= tol)) {
          *error = "rhs(" + std::to_string(v) + ") = " + std::to_string(rhs) +
                   " but the successors give " + std::to_string(want);
          return false;
        }
      }
      if (queued != (g != rhs)) {
        *error = "vertex " + std::to_string(v) +
                 (queued ? " is queued but consistent" : " is inconsistent but not queued");
        return false;
      }
    }
    return true;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  using Node = internal::IncrementalNode;
  struct Positions {
    internal::LazyRecords<Node>* records;
    std::int32_t& operator()(VertexId v) const { return records->Raw(v).heap; }
  };

  bool IsGoal(VertexId v) const { return graph_->CellIdOf(v) == goal_cell_; }
  double H(VertexId v) const { return heuristic_ ? (*heuristic_)(v) : 0.0; }
  // The second key component: min(g, rhs) for the paper's smaller-g order, its negation for
  // larger g first, 0 for none (see "Tie-breaking" in the file comment).
  double SecondKey(double m) const {
    switch (options_.tie_breaking) {
      case TieBreaking::kLargerG:
        return -m;
      case TieBreaking::kSmallerG:
        return m;
      case TieBreaking::kNone:
        break;
    }
    return 0.0;
  }
  internal::Key CalculateKey(VertexId v, const Node& n) const {  // {01''}
    const double m = std::min(n.g, n.rhs);
    return {m + H(v) + k_m_, SecondKey(m)};
  }
  internal::Key StartKey() const { return {rhs_start_ + k_m_, SecondKey(rhs_start_)}; }
  // {10''}'s "U.TopKey() < CalculateKey(s_start)" is false: the search may stop.
  bool ReachedStart(const internal::Key& top) const {
    if (start_underconsistent_) return false;
    const internal::Key start = StartKey();
    const double tol = internal::KeyTieTolerance(rhs_start_ + k_m_);
    if (top.k1 > start.k1 + tol) return true;
    // Only overconsistent vertices queued: ties are decided by the second component.
    return underconsistent_ == 0 && !std::isinf(rhs_start_) && top.k1 >= start.k1 - tol &&
           top.k2 >= start.k2;
  }

  internal::Lookahead ComputeRhs(VertexId u) const {
    return internal::MinLookahead(*graph_, u, [this](VertexId v) { return G(v); });
  }
  // rhs(s*) and whether a start vertex supporting it is underconsistent (see the file comment).
  void UpdateStartRhs() {
    rhs_start_ = kInf;
    for (VertexId v : start_vertices_) rhs_start_ = std::min(rhs_start_, G(v));
    start_underconsistent_ = false;
    for (VertexId v : start_vertices_) {
      if (G(v) == rhs_start_ && G(v) < Rhs(v)) start_underconsistent_ = true;
    }
    start_dirty_ = false;
  }
  void SetStartVertices() {
    start_vertices_.clear();
    graph_->ForEachVertexAt(query_.start, query_.start_heading,
                            [&](VertexId v) { start_vertices_.push_back(v); });
    start_cell_ = graph_->map().geometry().Id(query_.start);
  }

  // {07''}-{09''}.
  template <class Counters>
  void UpdateVertex(VertexId v, Node& n, Counters& c) {
    if (graph_->CellIdOf(v) == start_cell_) start_dirty_ = true;
    const std::uint32_t under = n.g < n.rhs ? 1u : 0u;
    underconsistent_ += static_cast<std::int64_t>(under) - static_cast<std::int64_t>(n.under);
    n.under = under;
    if (n.g != n.rhs) {
      const internal::Key k = CalculateKey(v, n);
      if (n.heap >= 0) {
        if (heap_.KeyOf(v) == k) return;
        heap_.Update(v, k);
        ++c.heap_updates;
      } else {
        heap_.Insert(v, k);
        ++c.heap_pushes;
      }
      ++c.key_updates;
    } else if (n.heap >= 0) {
      heap_.Remove(v);
      ++c.heap_updates;
    }
  }

  // Initialize() of the paper ({02''}-{06''}), with lazily reset records. Called by Solve once the
  // endpoints are known to be inside the graph.
  void Seed(SearchSummary* s) {
    records_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    heap_.Forget();
    k_m_ = 0.0;
    underconsistent_ = 0;
    last_start_ = query_.start;
    goal_cell_ = graph_->map().geometry().Id(query_.goal);
    if (options_.use_heuristic) {
      heuristic_.emplace(graph_->MakeHeuristic(query_.start, HeuristicOptions{}, true));
    } else {
      heuristic_.reset();
    }
    SetStartVertices();
    changes_.Snapshot(*graph_);
    path_cache_.Reset();
    graph_->ForEachVertexAt(query_.goal, kAnyHeading, [&](VertexId v) {
      Node& n = records_.Touch(v);
      n.rhs = 0.0;
      UpdateVertex(v, n, *s);
    });
    reinit_pending_ = false;
    reinit_reason_.clear();
  }

  // {10''}-{28''}. Sets s->status to kSolved when the loop ends by its own condition.
  void ComputeShortestPath(SearchSummary* s, const StopWatch& watch) {
    internal::StopChecker stop_checker(options_.stop, watch);
    UpdateStartRhs();
    if (stop_checker.CancelledAtStart(s)) return;
    const auto update = [this, s](VertexId p, Node& m) { UpdateVertex(p, m, *s); };
    while (!heap_.Empty()) {
      const typename Heap::Entry top = heap_.Top();
      if (start_dirty_) UpdateStartRhs();
      // {10''}, robust to ties: see "Floating point" in the file comment.
      if (ReachedStart(top.key)) break;
      if (stop_checker.ShouldStop(s->expansions, s)) return;
      const VertexId u = top.v;
      Node& n = records_.Raw(u);
      const internal::Key k_new = CalculateKey(u, n);  // {13''}
      if (top.key < k_new) {                           // {14''}-{15''}: k_m or h grew
        heap_.Update(u, k_new);
        ++s->heap_updates;
        ++s->key_updates;
        continue;
      }
      ++s->expansions;
      if (n.g > n.rhs) {  // {16''}-{21''}: overconsistent, becomes consistent
        n.g = n.rhs;
        heap_.Pop();
        ++s->heap_pops;
        const double gu = n.g;
        if (graph_->CellIdOf(u) == start_cell_) start_dirty_ = true;
        internal::LowerPredecessors(*graph_, u, gu, goal_cell_, records_, s, update);
      } else {  // {22''}-{28''}: underconsistent, g raised to infinity
        const double g_old = n.g;
        n.g = kInf;
        internal::RaisePredecessors(
            *graph_, u, g_old, goal_cell_, records_, s,
            [this](VertexId p) { return ComputeRhs(p); }, update);
        UpdateVertex(u, n, *s);  // {28''} for s = u: rhs(u) does not depend on g(u)
      }
    }
    if (start_dirty_) UpdateStartRhs();
    s->status = SearchStatus::kSolved;
  }

  // The path from the best start vertex: back-pointers, reusing the previous path's still valid
  // goal-side part and its breakdown (internal/path_cache.h); if their sum disagrees with rhs(s*)
  // (rounding ties can leave a back-pointer on an equally good but different successor, never on
  // a worse one), the paper's walk over argmin c(s, s') + g(s') (O(length x degree)).
  void ExtractPath(SearchSummary* s) {
    const auto g_of = [this](VertexId v) { return G(v); };
    const VertexId first = internal::BestStartVertex(start_vertices_, g_of);
    const std::size_t limit = static_cast<std::size_t>(graph_->NumVertices());
    auto bp_of = [&](VertexId v) {
      const internal::IncrementalNode* n = records_.Find(v);
      return n ? n->bp : kInvalidVertex;
    };
    if (path_cache_.Extract(*graph_, first, goal_cell_, bp_of, limit, s)) {
      if (std::abs(s->breakdown.total - rhs_start_) <= 1e-9 * std::max(1.0, rhs_start_)) {
        s->cost = s->breakdown.total;
        s->status = SearchStatus::kSolved;
        s->quality = ResultQuality::kExact;
        return;
      }
    }
    path_cache_.Reset();
    if (!internal::WalkLookaheadPath(*graph_, first, goal_cell_, g_of, limit, s)) {
      s->status = SearchStatus::kNoPath;
      s->message = "internal error: the g-values do not lead from the start to the goal";
      return;
    }
    s->quality = ResultQuality::kExact;
  }

  using Heap = internal::IndexedKeyHeap<Positions, kHeapArity>;

  const Graph* graph_;
  DStarLiteOptions options_;
  SearchQuery query_;
  bool initialized_ = false;
  bool reinit_pending_ = true;
  std::string reinit_reason_;

  internal::LazyRecords<Node> records_;
  Heap heap_;
  std::optional<Heuristic> heuristic_;
  double k_m_ = 0.0;
  Cell last_start_;
  CellId goal_cell_ = kInvalidCell;
  CellId start_cell_ = kInvalidCell;
  std::vector<VertexId> start_vertices_;
  double rhs_start_ = kInf;
  bool start_underconsistent_ = false;
  // How many queued vertices are underconsistent (see "Tie-breaking"), kept by UpdateVertex.
  std::int64_t underconsistent_ = 0;
  bool start_dirty_ = true;
  internal::ChangeProcessor<Graph> changes_;
  internal::PathCache<Graph> path_cache_;
  internal::RepairCounters counters_;
};

}  // namespace riskplan
