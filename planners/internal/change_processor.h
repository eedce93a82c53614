// Edge-cost changes for the incremental searches (D* Lite, Anytime D*): turns the map's changed
// cells into rhs updates, as the optimised D* Lite's {40''}-{47''} do (Koenig & Likhachev 2002,
// figure 4), without knowing the old edge costs.
//
// An edge u -> w depends on a cell c when w is at c (its cost is the risk term of c, and it exists
// only while c is enterable) or, through the no-corner-cutting rule, when c lies in the move's
// bounding box (existence only). The invariant before a change is rhs(u) = min over edges of
// c(u, w') + g(w'), with back-pointer bp(u) an argmin, so c_old(u, bp(u)) + g(bp(u)) = rhs(u) is
// known without the old cost. Per changed cell, by its enterability before and after:
//
//   enterable -> enterable (the risk of c changed, no edge appeared or vanished): for every
//     vertex w at c with finite g and every edge u -> w (ForEachPredecessor), t = c_new + g(w):
//       bp(u) == w:  t <= rhs(u) -> rhs(u) = t ({44''} for the argmin edge);  t > rhs(u) -> rhs(u)
//                    is recomputed from all successors (the old argmin got dearer, {46''})
//       otherwise:   rhs(u) = min(rhs(u), t)                                 ({44''})
//     A vertex w with g(w) = inf is nobody's back-pointer and offers nothing: skipped, so a change
//     the search never reached costs ten record reads.
//   enterable -> blocked: edges into c and across it vanished; a source whose back-pointer edge
//     depends on c is recomputed, every other keeps its rhs (a non-minimal edge disappeared).
//   blocked -> enterable: edges appeared, and c's own vertices (nobody's successor while c was
//     blocked, so their rhs was not maintained) count again: every source is recomputed.
//   blocked -> blocked: nothing (no edge into c before or after).
//   On the pose graph (HasCellArrivals) the sources in cells blocked now are left out of both
//   recomputations: they are nobody's successors, so their rhs is never read, and they are
//   recomputed when their own cell opens (blocked -> enterable counts c among its sources).
// Enterability before the change comes from a bit per cell taken when the search (re)starts
// (Snapshot) and kept current here. Differences below a relative 1e-12 count as no change (the
// pose graph sums the same terms in a different order for predecessors and successors): they
// would otherwise make consistent vertices inconsistent by one rounding step.
//
// The changes are processed one cell at a time against the final costs; as the paper's one edge
// at a time, each step keeps rhs(u) = the minimum over edges processed so far at their new cost
// and the others at their old cost, and a full recomputation (deferred to the end, batched per
// cell for graphs with HasCellLookahead) is correct whatever was done to u before.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/internal/lazy_records.h"
#include "riskplan/planners/internal/stamped_array.h"
#include "riskplan/planners/moves.h"

namespace riskplan::internal {

// rhs and the successor achieving it.
struct Lookahead {
  double rhs;
  VertexId bp;
};

// Counters accumulated by MoveStart / NotifyCellsChanged and reported by the next Solve, so a
// Summary covers the whole repair.
struct RepairCounters {
  std::int64_t heap_pushes = 0;
  std::int64_t heap_pops = 0;
  std::int64_t heap_updates = 0;
  std::int64_t key_updates = 0;
  std::int64_t rhs_updates = 0;
  std::int64_t changed_cells = 0;
  std::int64_t deferred_cells = 0;
  std::int64_t deferred_lookaheads = 0;
  double seconds = 0.0;

  template <class Summary>
  void MoveInto(Summary* s) {
    s->heap_pushes += heap_pushes;
    s->heap_pops += heap_pops;
    s->heap_updates += heap_updates;
    s->key_updates += key_updates;
    s->rhs_updates += rhs_updates;
    s->changed_cells += changed_cells;
    s->deferred_cells += deferred_cells;
    s->deferred_lookaheads += deferred_lookaheads;
    s->time_in_seconds += seconds;
    *this = RepairCounters{};
  }
};

// Graphs that offer a batched lookahead over all vertices of a cell (the pose graph: its ten
// headings share successors, so one mask and one g lookup per target serve them all).
template <class G>
concept HasCellLookahead = requires(const G& g, CellId c) {
  g.ForEachSourceCellAffectedByCell(c, [](CellId) {});
  g.ForEachLookaheadAtCell(
      c, [](VertexId) { return 0.0; }, [](VertexId, double, VertexId) {});
};

// Graphs whose vertices are (cell, arrival heading) and that enumerate the edges into a cell's
// vertices per arrival heading (the pose graph), for the batched predecessor walk.
template <class G>
concept HasCellArrivals = HasCellLookahead<G> && G::kHasHeadings && requires(const G& g, CellId c) {
  g.ForEachArrivalAtCell(c, [](int, CellId, double) {});
  { g.TurnCost(0, 0) } -> std::convertible_to<double>;
  { G::VertexOf(c, 0) } -> std::convertible_to<VertexId>;
};

inline double SupportTolerance(double value) { return 1e-12 * std::max(1.0, std::abs(value)); }
// Relative noise below which two first key components count as tied (see dstar_lite.h).
inline double KeyTieTolerance(double k1) { return 1e-10 * std::max(1.0, std::abs(k1)); }
// a and b equal up to SupportTolerance (infinities equal only to themselves).
inline bool NearlyEqual(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= SupportTolerance(b);
}

// The default of ChangeProcessor::Process's `may_wait`: every lookahead is recomputed at once.
struct RecomputeNow {
  bool operator()(CellId) const { return false; }
};

template <class Graph>
class ChangeProcessor {
 public:
  // Records which cells are enterable now; called when a search starts over.
  void Snapshot(const Graph& graph) {
    const CellId n = graph.map().geometry().NumCells();
    enterable_.assign(static_cast<std::size_t>((n + 63) / 64), 0);
    for (CellId c = 0; c < n; ++c) {
      if (graph.IsEnterable(c)) enterable_[Word(c)] |= Bit(c);
    }
    // Sized here, with the search's own start-up, rather than in the first repair (whose
    // latency they would otherwise carry: 0.2-0.7 ms on a 48 x 48 x 10 pose graph).
    BeginScratch(graph);
  }
  void Release() {
    enterable_ = {};
    recompute_ = {};
    cells_seen_.Release();
    recompute_seen_.Release();
    waited_.Release();
    bp_headings_.Release();
  }

  // Processes `cells` (any order, duplicates allowed) as described above. `records` holds the
  // search's nodes (g, rhs, bp, heap, stamp); `update(u, node)` is the search's UpdateVertex,
  // called whenever rhs(u) changed. Vertices at `goal_cell` keep rhs = 0.
  //
  // With HasCellLookahead, `may_wait(s)` is asked once per call for each source cell s whose
  // lookahead a raise needs (an edge out of s vanished or got dearer; not for the new edges of a
  // cell that opened): true takes the recomputation over (the caller later calls Recompute for s,
  // internal/incremental_core.h, "Deferred changes"), and until then offers into s's vertices are
  // made as for any other source.
  template <class Node, class Update, class MayWait = RecomputeNow>
  void Process(const Graph& graph, std::span<const CellId> cells, LazyRecords<Node>& records,
               CellId goal_cell, RepairCounters& counters, Update&& update,
               MayWait&& may_wait = MayWait{}) {
    const GridGeometry& geo = graph.map().geometry();
    const CellId num_cells = geo.NumCells();
    // A graph that changed size since the snapshot: the search re-initialises on its next Solve
    // (ids changed meaning), so there is nothing to repair.
    if (static_cast<CellId>(enterable_.size()) != (num_cells + 63) / 64 ||
        records.size() != static_cast<std::size_t>(graph.NumVertices())) {
      return;
    }
    BeginScratch(graph);
    recompute_.clear();
    auto g_of = [&](VertexId v) {
      const Node* n = records.Find(v);
      return n ? n->g : kInf;
    };
    auto key_of = [&](VertexId u) {
      if constexpr (HasCellLookahead<Graph>) {
        return static_cast<VertexId>(graph.CellIdOf(u));
      } else {
        return u;
      }
    };
    auto mark_now = [&](VertexId u) {
      const VertexId k = key_of(u);
      if (recompute_seen_.Insert(k)) recompute_.push_back(k);
    };
    // Marks u's lookahead for recomputation, now or (may_wait) later; true when it is recomputed
    // at the end of this call.
    auto mark = [&](VertexId u) {
      if constexpr (HasCellLookahead<Graph>) {
        const VertexId k = key_of(u);
        if (recompute_seen_.Contains(k)) return true;
        if (waited_.Contains(k)) return false;
        if (may_wait(static_cast<CellId>(k))) {
          waited_.Insert(k);
          return false;
        }
      }
      mark_now(u);
      return true;
    };
    // An edge u -> w whose cost changed, u neither at the goal nor marked; through = c_new(u, w)
    // + g(w), finite. True when u's lookahead is recomputed at the end of this call (so the
    // caller may skip the other offers into u's cell); a lookahead that waits still takes them.
    auto offer = [&](VertexId u, VertexId w, double through) {
      if (!records.Touched(u)) {  // rhs(u) = inf so far
        Node& n = records.Touch(u);
        n.rhs = through;
        n.bp = w;
        update(u, n);
        return false;
      }
      Node& n = records.Raw(u);
      // The common case first (most offers neither improve rhs(u) nor touch its argmin edge):
      // the tests below would also return false for it, after the tolerance test.
      if (n.bp != w && !(through < n.rhs)) return false;
      if (NearlyEqual(through, n.rhs)) return false;
      if (n.bp == w) {
        if (through > n.rhs) return mark(u);
      } else if (!(through < n.rhs)) {
        return false;
      }
      n.rhs = through;
      n.bp = w;
      update(u, n);
      return false;
    };
    auto edge = [&](VertexId u, VertexId w, double through) {
      if (graph.CellIdOf(u) == goal_cell || recompute_seen_.Contains(key_of(u))) return;
      offer(u, w, through);
    };
    for (CellId c : cells) {
      if (c < 0 || c >= num_cells || !cells_seen_.Insert(static_cast<VertexId>(c))) continue;
      if constexpr (!HasCellArrivals<Graph>) {
        if (!graph.ContainsCell(geo.CellOf(c))) continue;  // e.g. off the 2-D graph's layer
      }
      const bool before = (enterable_[Word(c)] & Bit(c)) != 0;
      const bool now = graph.IsEnterable(c);
      if (now) {
        enterable_[Word(c)] |= Bit(c);
      } else {
        enterable_[Word(c)] &= ~Bit(c);
      }
      if (!before && !now) continue;
      if (!before) {  // blocked -> enterable
        if constexpr (HasCellArrivals<Graph>) {
          // Source cells blocked now are left alone (see BackPointerHeadings); c itself is one
          // of the sources and enterable.
          graph.ForEachSourceCellAffectedByCell(c, [&](CellId s) {
            if (graph.IsEnterable(s)) mark_now(Graph::VertexOf(s, 0));
          });
        } else {
          graph.ForEachSourceAffectedByCell(c, mark_now);
        }
        continue;
      }
      if (!now) {  // enterable -> blocked
        MarkSourcesDependingOn(graph, c, records, recompute_seen_, mark);
        continue;
      }
      if constexpr (HasCellArrivals<Graph>) {
        // The same edges in the same order as the per-vertex walk below, with the cell-level
        // work (legality mask, risk, goal and mark tests of the source cell) done once, and
        // none at all when no vertex of c has a finite g (ten record reads).
        std::array<double, kNumHeadings> gw;
        bool reached = false;
        for (int t = 0; t < kNumHeadings; ++t) {
          gw[static_cast<std::size_t>(t)] = g_of(Graph::VertexOf(c, t));
          reached |= !std::isinf(gw[static_cast<std::size_t>(t)]);
        }
        if (!reached) continue;
        graph.ForEachArrivalAtCell(c, [&](int t, CellId s, double base) {
          const double g = gw[static_cast<std::size_t>(t)];
          if (std::isinf(g) || s == goal_cell ||
              recompute_seen_.Contains(static_cast<VertexId>(s))) {
            return;
          }
          const VertexId w = Graph::VertexOf(c, t);
          for (int h = 0; h < kNumHeadings; ++h) {
            if (offer(Graph::VertexOf(s, h), w, (base + graph.TurnCost(h, t)) + g)) return;
          }
        });
      } else {
        graph.ForEachVertexAt(geo.CellOf(c), kAnyHeading, [&](VertexId w) {
          const double gw = g_of(w);
          if (std::isinf(gw)) return;
          graph.ForEachPredecessor(w, [&](VertexId u, double cost) { edge(u, w, cost + gw); });
        });
      }
    }
    if constexpr (HasCellLookahead<Graph>) {
      for (VertexId a : recompute_) {
        RecomputeCell(graph, static_cast<CellId>(a), records, goal_cell, counters, update);
      }
    } else {
      auto apply = [&](VertexId u, double rhs, VertexId bp) {
        Apply(graph, u, rhs, bp, records, goal_cell, counters, update);
      };
      for (VertexId u : recompute_) {
        Lookahead best{kInf, kInvalidVertex};
        graph.ForEachSuccessor(u, [&](VertexId v, double cost) {
          const double t = cost + g_of(v);
          if (t < best.rhs) best = {t, v};
        });
        apply(u, best.rhs, best.bp);
      }
    }
  }
  // Recomputes the lookaheads of source cells whose recomputation Process's `may_wait` took over
  // (HasCellLookahead). A cell blocked now is skipped: its vertices are nobody's successors, and
  // its lookahead is recomputed when it opens.
  template <class Node, class Update>
  void Recompute(const Graph& graph, std::span<const CellId> source_cells,
                 LazyRecords<Node>& records, CellId goal_cell, RepairCounters& counters,
                 Update&& update) {
    static_assert(HasCellLookahead<Graph>);
    for (CellId s : source_cells) {
      if (graph.IsEnterable(s)) RecomputeCell(graph, s, records, goal_cell, counters, update);
    }
  }
  // Whether c was enterable when the changes processed so far were applied.
  bool WasEnterable(CellId c) const { return (enterable_[Word(c)] & Bit(c)) != 0; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  // Empties the per-call sets (O(1) each once they have the graph's size).
  void BeginScratch(const Graph& graph) {
    const std::size_t cells = static_cast<std::size_t>(graph.map().geometry().NumCells());
    cells_seen_.Clear(cells);
    if constexpr (HasCellLookahead<Graph>) {
      recompute_seen_.Clear(cells);
      waited_.Clear(cells);
      if constexpr (HasCellArrivals<Graph>) bp_headings_.Begin(cells);
    } else {
      recompute_seen_.Clear(static_cast<std::size_t>(graph.NumVertices()));
    }
  }
  // rhs(u) and bp(u) from a full lookahead.
  template <class Node, class Update>
  static void Apply(const Graph& graph, VertexId u, double rhs, VertexId bp,
                    LazyRecords<Node>& records, CellId goal_cell, RepairCounters& counters,
                    Update& update) {
    if (graph.CellIdOf(u) == goal_cell) return;
    ++counters.rhs_updates;
    if (!records.Touched(u) && std::isinf(rhs)) return;  // never reached, still unreachable
    Node& n = records.Touch(u);
    n.bp = bp;  // even if rhs is unchanged: the old back-pointer's edge may be gone
    if (NearlyEqual(rhs, n.rhs)) return;
    n.rhs = rhs;
    update(u, n);
  }
  // The batched lookahead of every vertex at source cell s.
  template <class Node, class Update>
  static void RecomputeCell(const Graph& graph, CellId s, LazyRecords<Node>& records,
                            CellId goal_cell, RepairCounters& counters, Update& update) {
    graph.ForEachLookaheadAtCell(
        s,
        [&](VertexId v) {
          const Node* n = records.Find(v);
          return n ? n->g : kInf;
        },
        [&](VertexId u, double rhs, VertexId bp) {
          Apply(graph, u, rhs, bp, records, goal_cell, counters, update);
        });
  }
  static std::size_t Word(CellId c) { return static_cast<std::size_t>(c) >> 6; }
  static std::uint64_t Bit(CellId c) { return std::uint64_t{1} << (c & 63); }

  // Whether a move by `m` from a cell depends on the cell at displacement `p` from it (p != 0):
  // p is the move itself or lies in its bounding box.
  static constexpr bool MoveDependsOn(const Move& m, const Cell& p) {
    auto within = [](int x, int d) { return d >= 0 ? (0 <= x && x <= d) : (d <= x && x <= 0); };
    return within(p.x, m.dx) && within(p.y, m.dy) && within(p.z, m.dz);
  }
  static Cell Minus(const Cell& a, const Cell& b) { return Cell{a.x - b.x, a.y - b.y, a.z - b.z}; }

  // Bit h of entry k: MoveDependsOn(kHeadingMoves[h], kHeadingMoves[k]), i.e. a move with heading
  // h from a source cell depends on the cell one move k away.
  static constexpr std::array<std::uint32_t, kHeadingMoves.size()> kHeadingsDependingOnMove = [] {
    std::array<std::uint32_t, kHeadingMoves.size()> r{};
    for (std::size_t k = 0; k < kHeadingMoves.size(); ++k) {
      const Move& p = kHeadingMoves[k];
      for (std::size_t h = 0; h < kHeadingMoves.size(); ++h) {
        if (MoveDependsOn(kHeadingMoves[h], Cell{p.dx, p.dy, p.dz})) r[k] |= 1u << h;
      }
    }
    return r;
  }();

  // Marks the sources of cell c (now blocked) whose back-pointer edge depends on c. A source's
  // own cell is skipped: no outgoing edge depends on it. With arrival headings (vertex = cell x
  // heading, heading = the move that arrived: the pose graph) the back-pointer's heading is the
  // move, so one displacement per source cell serves its ten vertices, a cell already marked
  // (`marked`, by an earlier changed cell) is skipped, and the test is one bit of a mask: the
  // headings of the cell's back-pointers (BackPointerHeadings), read once per source cell and
  // call however many blocked neighbours share it. The source cells are the pose graph's
  // ForEachSourceCellAffectedByCell(c) without c: c - move(h) for the ten headings h, at
  // displacement p = move(h) from c.
  template <class Node, class Mark>
  void MarkSourcesDependingOn(const Graph& graph, CellId c, const LazyRecords<Node>& records,
                              const EpochSet& marked, Mark& mark) {
    const GridGeometry& geo = graph.map().geometry();
    const Cell cell = geo.CellOf(c);
    if constexpr (HasCellArrivals<Graph>) {
      static_assert(kHeadingMoves.size() <= 32);
      for (std::size_t h = 0; h < kHeadingMoves.size(); ++h) {
        const Move& m = kHeadingMoves[h];
        const Cell a{cell.x - m.dx, cell.y - m.dy, cell.z - m.dz};
        if (!geo.Contains(a)) continue;
        const CellId s = geo.Id(a);
        if (marked.Contains(static_cast<VertexId>(s))) continue;
        if ((BackPointerHeadings(graph, s, records) & kHeadingsDependingOnMove[h]) != 0) {
          mark(Graph::VertexOf(s, 0));  // marks the whole cell for the batched lookahead
        }
      }
    } else {
      graph.ForEachSourceAffectedByCell(c, [&](VertexId u) {
        if (graph.CellIdOf(u) == c) return;
        const Node* n = records.Find(u);
        if (n == nullptr || n->bp == kInvalidVertex) return;
        const Cell a = graph.CellOf(u), b = graph.CellOf(n->bp);
        const Cell m = Minus(b, a);
        if (MoveDependsOn(Move{m.x, m.y, m.z}, Minus(cell, a))) mark(u);
      });
    }
  }

  // Bit h set when some vertex at source cell s has a back-pointer arriving with heading h; 0 for
  // a cell blocked now, whose vertices are nobody's successors (their rhs is not maintained while
  // the cell stays blocked, and recomputed when it becomes enterable: blocked -> enterable marks
  // the cell's own vertices). Computed at the first request of a Process call and kept for the
  // rest of it. Back-pointers set later in the same call (by the enterable -> enterable walk) are
  // edges of the current graph, so no newly blocked cell lies in their move's box: a missing bit
  // never hides a dependency, and a stale bit only marks a cell whose lookahead is then
  // recomputed exactly.
  template <class Node>
  std::uint32_t BackPointerHeadings(const Graph& graph, CellId s,
                                    const LazyRecords<Node>& records) {
    HeadingBits& b = bp_headings_[static_cast<std::size_t>(s)];
    if (b.stamp == bp_headings_.generation()) return b.headings;
    b.stamp = bp_headings_.generation();
    b.headings = 0;
    if (!graph.IsEnterable(s)) return 0;
    for (int h = 0; h < kNumHeadings; ++h) {
      const Node* n = records.Find(Graph::VertexOf(s, h));
      if (n != nullptr && n->bp != kInvalidVertex) b.headings |= 1u << Graph::HeadingOf(n->bp);
    }
    return b.headings;
  }
  struct HeadingBits {
    std::uint32_t stamp;
    std::uint32_t headings;
  };

  std::vector<std::uint64_t> enterable_;
  StampedArray<HeadingBits> bp_headings_;  // per cell, for the pose graph's MarkSourcesDependingOn
  std::vector<VertexId> recompute_;        // cells (HasCellLookahead) or vertices to recompute
  EpochSet cells_seen_;
  EpochSet recompute_seen_;
  EpochSet waited_;  // source cells whose recomputation `may_wait` took over in this call
};

}  // namespace riskplan::internal
