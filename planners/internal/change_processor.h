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
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/internal/lazy_records.h"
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
  double seconds = 0.0;

  template <class Summary>
  void MoveInto(Summary* s) {
    s->heap_pushes += heap_pushes;
    s->heap_pops += heap_pops;
    s->heap_updates += heap_updates;
    s->key_updates += key_updates;
    s->rhs_updates += rhs_updates;
    s->changed_cells += changed_cells;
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

inline double SupportTolerance(double value) { return 1e-12 * std::max(1.0, std::abs(value)); }
// Relative noise below which two first key components count as tied (see dstar_lite.h).
inline double KeyTieTolerance(double k1) { return 1e-10 * std::max(1.0, std::abs(k1)); }
// a and b equal up to SupportTolerance (infinities equal only to themselves).
inline bool NearlyEqual(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= SupportTolerance(b);
}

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
  }
  void Release() {
    enterable_ = {};
    recompute_ = {};
    cells_seen_.Release();
    recompute_seen_.Release();
  }

  // Processes `cells` (any order, duplicates allowed) as described above. `records` holds the
  // search's nodes (g, rhs, bp, heap, stamp); `update(u, node)` is the search's UpdateVertex,
  // called whenever rhs(u) changed. Vertices at `goal_cell` keep rhs = 0.
  template <class Node, class Update>
  void Process(const Graph& graph, std::span<const CellId> cells, LazyRecords<Node>& records,
               CellId goal_cell, RepairCounters& counters, Update&& update) {
    const GridGeometry& geo = graph.map().geometry();
    const CellId num_cells = geo.NumCells();
    // A graph that changed size since the snapshot: the search re-initialises on its next Solve
    // (ids changed meaning), so there is nothing to repair.
    if (static_cast<CellId>(enterable_.size()) != (num_cells + 63) / 64 ||
        records.size() != static_cast<std::size_t>(graph.NumVertices())) {
      return;
    }
    cells_seen_.Clear(static_cast<std::size_t>(num_cells));
    if constexpr (HasCellLookahead<Graph>) {
      recompute_seen_.Clear(static_cast<std::size_t>(num_cells));
    } else {
      recompute_seen_.Clear(static_cast<std::size_t>(graph.NumVertices()));
    }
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
    auto mark = [&](VertexId u) {
      const VertexId k = key_of(u);
      if (recompute_seen_.Insert(k)) recompute_.push_back(k);
    };
    // An edge u -> w whose cost changed; through = c_new(u, w) + g(w), finite.
    auto edge = [&](VertexId u, VertexId w, double through) {
      if (graph.CellIdOf(u) == goal_cell || recompute_seen_.Contains(key_of(u))) return;
      if (!records.Touched(u)) {  // rhs(u) = inf so far
        Node& n = records.Touch(u);
        n.rhs = through;
        n.bp = w;
        update(u, n);
        return;
      }
      Node& n = records.Raw(u);
      if (NearlyEqual(through, n.rhs)) return;
      if (n.bp == w) {
        if (through > n.rhs) {
          mark(u);
          return;
        }
      } else if (!(through < n.rhs)) {
        return;
      }
      n.rhs = through;
      n.bp = w;
      update(u, n);
    };
    for (CellId c : cells) {
      if (c < 0 || c >= num_cells || !cells_seen_.Insert(static_cast<VertexId>(c))) continue;
      const Cell cell = geo.CellOf(c);
      if (!graph.ContainsCell(cell)) continue;  // e.g. off the 2-D graph's layer
      const bool before = (enterable_[Word(c)] & Bit(c)) != 0;
      const bool now = graph.IsEnterable(c);
      if (now) {
        enterable_[Word(c)] |= Bit(c);
      } else {
        enterable_[Word(c)] &= ~Bit(c);
      }
      if (!before && !now) continue;
      if (!before) {  // blocked -> enterable
        graph.ForEachSourceAffectedByCell(c, mark);
        continue;
      }
      if (!now) {  // enterable -> blocked
        MarkSourcesDependingOn(graph, c, cell, records, recompute_seen_, mark);
        continue;
      }
      graph.ForEachVertexAt(cell, kAnyHeading, [&](VertexId w) {
        const double gw = g_of(w);
        if (std::isinf(gw)) return;
        graph.ForEachPredecessor(w, [&](VertexId u, double cost) { edge(u, w, cost + gw); });
      });
    }
    auto apply = [&](VertexId u, double rhs, VertexId bp) {
      if (graph.CellIdOf(u) == goal_cell) return;
      ++counters.rhs_updates;
      if (!records.Touched(u) && std::isinf(rhs)) return;  // never reached, still unreachable
      Node& n = records.Touch(u);
      n.bp = bp;  // even if rhs is unchanged: the old back-pointer's edge may be gone
      if (NearlyEqual(rhs, n.rhs)) return;
      n.rhs = rhs;
      update(u, n);
    };
    if constexpr (HasCellLookahead<Graph>) {
      for (VertexId a : recompute_) graph.ForEachLookaheadAtCell(a, g_of, apply);
    } else {
      for (VertexId u : recompute_) {
        Lookahead best{kInf, kInvalidVertex};
        graph.ForEachSuccessor(u, [&](VertexId v, double cost) {
          const double t = cost + g_of(v);
          if (t < best.rhs) best = {t, v};
        });
        apply(u, best.rhs, best.bp);
      }
    }
    counters.changed_cells += static_cast<std::int64_t>(cells.size());
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static std::size_t Word(CellId c) { return static_cast<std::size_t>(c) >> 6; }
  static std::uint64_t Bit(CellId c) { return std::uint64_t{1} << (c & 63); }

  // Whether a move by `m` from a cell depends on the cell at displacement `p` from it (p != 0):
  // p is the move itself or lies in its bounding box.
  static constexpr bool MoveDependsOn(const Move& m, const Cell& p) {
    auto within = [](int x, int d) { return d >= 0 ? (0 <= x && x <= d) : (d <= x && x <= 0); };
    return within(p.x, m.dx) && within(p.y, m.dy) && within(p.z, m.dz);
  }
  static Cell Minus(const Cell& a, const Cell& b) { return Cell{a.x - b.x, a.y - b.y, a.z - b.z}; }

  // Bit h of entry (p.x + 1) + 3 (p.y + 1) + 9 (p.z + 1): MoveDependsOn(kHeadingMoves[h], p).
  static constexpr std::array<std::uint32_t, 27> kHeadingsDependingOn = [] {
    std::array<std::uint32_t, 27> r{};
    for (int i = 0; i < 27; ++i) {
      const Cell p{i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1};
      for (std::size_t h = 0; h < kHeadingMoves.size(); ++h) {
        if (MoveDependsOn(kHeadingMoves[h], p)) r[static_cast<std::size_t>(i)] |= 1u << h;
      }
    }
    return r;
  }();

  // Marks the sources of cell c (now blocked) whose back-pointer edge depends on c. A source's
  // own cell is skipped: no outgoing edge depends on it. With arrival headings (vertex = cell x
  // heading, heading = the move that arrived: the pose graph) the back-pointer's heading is the
  // move, so one displacement per source cell serves its ten vertices, a cell already marked
  // (`marked`, by an earlier changed cell) is skipped, and the test is one bit of a mask.
  template <class Node, class Mark>
  static void MarkSourcesDependingOn(const Graph& graph, CellId c, const Cell& cell,
                                     const LazyRecords<Node>& records, const EpochSet& marked,
                                     Mark& mark) {
    const GridGeometry& geo = graph.map().geometry();
    if constexpr (HasCellLookahead<Graph> && Graph::kHasHeadings) {
      static_assert(kHeadingMoves.size() <= 32);
      graph.ForEachSourceCellAffectedByCell(c, [&](CellId s) {
        if (s == c || marked.Contains(static_cast<VertexId>(s))) return;
        const Cell source = geo.CellOf(s);
        const Cell p = Minus(cell, source);
        const std::uint32_t depending = kHeadingsDependingOn[static_cast<std::size_t>(
            (p.x + 1) + 3 * (p.y + 1) + 9 * (p.z + 1))];
        VertexId hit = kInvalidVertex;
        graph.ForEachVertexAt(source, kAnyHeading, [&](VertexId u) {
          if (hit != kInvalidVertex) return;
          const Node* n = records.Find(u);
          if (n != nullptr && n->bp != kInvalidVertex &&
              ((depending >> Graph::HeadingOf(n->bp)) & 1u) != 0) {
            hit = u;
          }
        });
        if (hit != kInvalidVertex) mark(hit);  // marks the whole cell for the batched lookahead
      });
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

  std::vector<std::uint64_t> enterable_;
  std::vector<VertexId> recompute_;  // cells (HasCellLookahead) or vertices to recompute
  EpochSet cells_seen_;
  EpochSet recompute_seen_;
};

}  // namespace riskplan::internal
