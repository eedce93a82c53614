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

#include "riskplan/planners/internal/incremental_core.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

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
  // Let a changed cell that stays enterable wait until the search reaches the least key its change
  // can give, and on the pose graph the lookaheads of a source cell that a change raises
  // (internal/incremental_core.h, "Deferred changes" and "Waiting lookaheads"); false processes
  // every change when it is notified. Either way the result is exact.
  bool defer_distant_changes = true;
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
  std::uint16_t under;  // 1 while queued underconsistent (g < rhs), else 0
  // The graph's LegalMoveSet of this vertex, or kMovesUnknown (internal/backward_repair.h).
  std::uint16_t moves;
  static void Init(IncrementalNode& n) {
    n.g = std::numeric_limits<double>::infinity();
    n.rhs = std::numeric_limits<double>::infinity();
    n.heap = -1;
    n.bp = kInvalidVertex;
    n.under = 0;
    n.moves = kMovesUnknown;
  }
};
static_assert(sizeof(IncrementalNode) == 32);

}  // namespace internal

// kHeapArity: the d of U's d-ary heap (4 by default; the repair benchmark compares 2). The
// lifecycle is internal::IncrementalCore's; this class supplies D* Lite's keys, termination test
// and UpdateVertex.
template <class Graph, int kHeapArity = 4>
class DStarLite
    : public internal::IncrementalCore<DStarLite<Graph, kHeapArity>, Graph,
                                       internal::IncrementalNode, DStarLiteOptions, kHeapArity> {
  using Core = internal::IncrementalCore<DStarLite<Graph, kHeapArity>, Graph,
                                         internal::IncrementalNode, DStarLiteOptions, kHeapArity>;
  friend Core;

 public:
  explicit DStarLite(const Graph& graph) : Core(graph) {}

  // Verifies the invariants of the file comment over every vertex; O(V * degree), for tests.
  bool CheckInvariants(std::string* error) const {
    if (reinit_pending_) return true;
    for (VertexId v = 0; v < graph_->NumVertices(); ++v) {
      const Node* n = records_.Find(v);
      const double g = n ? n->g : kInf;
      const double rhs = n ? n->rhs : kInf;
      const bool queued = n != nullptr && n->heap != Core::Heap::kAbsent;
      // rhs(v) may lag a change still waiting at one of its successors' cells (deferred changes).
      if (!this->IsGoal(v) && graph_->IsEnterable(graph_->CellIdOf(v)) &&
          !this->LagsDeferredChange(v)) {
        const double want = this->ComputeRhs(v).rhs;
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
  using Node = internal::IncrementalNode;
  using Core::graph_, Core::options_, Core::reinit_pending_, Core::records_, Core::heap_,
      Core::k_m_, Core::rhs_start_, Core::start_underconsistent_, Core::start_cell_, Core::kInf;

  // Policy members of internal::IncrementalCore.
  // Solve's body: repairs, then reads the path off the g-values.
  void Search(const StopWatch& watch, bool /*seeded*/, SearchSummary* s) {
    this->ComputeShortestPath(s, watch);
    if (s->status != SearchStatus::kSolved) return;
    if (std::isinf(rhs_start_)) {
      s->status = SearchStatus::kNoPath;
      s->message = "the goal is not reachable from the start";
    } else if (!this->ExtractPathAlong(s)) {
      s->status = SearchStatus::kNoPath;
      s->message = "internal error: the g-values do not lead from the start to the goal";
    } else {
      s->quality = ResultQuality::kExact;
    }
  }
  static constexpr bool kPopUnderconsistent = false;  // UpdateVertex re-keys or removes it
  static constexpr bool kCachedPathMayBeCheaper = false;
  bool UsesHeuristic() const { return options_.use_heuristic; }
  double StartMoveWeight() const { return 1.0; }
  void OnChange() {}
  void ResetPolicyState() { underconsistent_ = 0; }
  void OnExpandedOverconsistent(Node&) {}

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
  internal::Key KeyOf(VertexId v, const Node& n) const {  // {01''}
    const double m = std::min(n.g, n.rhs);
    return {m + this->H(v) + k_m_, SecondKey(m)};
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

  // {07''}-{09''}.
  template <class Counters>
  void UpdateVertex(VertexId v, Node& n, Counters& c) {
    if (graph_->CellIdOf(v) == start_cell_) this->start_dirty_ = true;
    const std::uint32_t under = n.g < n.rhs ? 1u : 0u;
    underconsistent_ += static_cast<std::int64_t>(under) - static_cast<std::int64_t>(n.under);
    n.under = under;
    if (n.g != n.rhs) {
      this->Requeue(v, n, KeyOf(v, n), c);
    } else {
      this->Dequeue(v, n, c);
    }
  }

  // How many queued vertices are underconsistent (see "Tie-breaking"), kept by UpdateVertex.
  std::int64_t underconsistent_ = 0;
};

}  // namespace riskplan
