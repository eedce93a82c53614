// The 3-D cell graph with 6, 10 (the thesis's: 8 horizontal + up/down), 18 or 26 connectivity.
// Vertex = cell id. An edge u -> v exists when u, v and every other cell of the move's bounding
// box are enterable (risk <= max_cell_risk); it costs the move's distance (cost_model.h) plus the
// objective's risk term of v.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/heuristics.h"
#include "riskplan/planners/internal/fast_divide.h"
#include "riskplan/planners/internal/neighbourhood_mask.h"
#include "riskplan/planners/planning_map.h"
#include "riskplan/planners/search_graph.h"

namespace riskplan {

template <PlanningMap Map>
class CellGraph3D {
 public:
  static constexpr const char* kName = "cell";
  static constexpr bool kHasHeadings = false;

  static std::int64_t VertexCount(const GridGeometry& g) { return g.NumCells(); }
  static bool Fits(const GridGeometry& g, std::string* error) {
    return VertexCountFits(VertexCount(g), "the cell graph", error);
  }

  // Precondition: Fits(map.geometry()) (checked in every build).
  CellGraph3D(const Map& map, const CostModelOptions& cost, Connectivity connectivity)
      : map_(&map), cost_(cost), connectivity_(connectivity) {
    {
      std::string error;
      RISKPLAN_CHECK(Fits(map.geometry(), &error), error);
    }
    const GridGeometry& g = map.geometry();
    nx_ = g.nx();
    ny_ = g.ny();
    nz_ = g.nz();
    div_nx_ = internal::FastDivider(static_cast<std::uint32_t>(nx_));
    div_ny_ = internal::FastDivider(static_cast<std::uint32_t>(ny_));
    const auto moves = MovesOf(connectivity);
    std::uint32_t needed = 0;
    for (const Move& m : moves) {
      MoveInfo info;
      info.move = m;
      info.offset = static_cast<VertexId>(m.dx + static_cast<CellId>(nx_) *
                                                     (m.dy + static_cast<CellId>(ny_) * m.dz));
      info.cost = cost.UsesDistance() ? cost.MoveDistanceCost(m, g.resolution()) : 0.0;
      info.reverse_cost = cost.UsesDistance()
                              ? cost.MoveDistanceCost(Move{-m.dx, -m.dy, -m.dz}, g.resolution())
                              : 0.0;
      info.required = internal::RequiredMask(m);
      needed |= info.required;
      moves_.push_back(info);
    }
    for (int b = 0; b < 27; ++b) {
      if (!(needed & (1u << b))) continue;
      const Move d{b % 3 - 1, (b / 3) % 3 - 1, b / 9 - 1};
      probes_.push_back(
          {b, d,
           static_cast<VertexId>(d.dx + static_cast<CellId>(nx_) *
                                            (d.dy + static_cast<CellId>(ny_) * d.dz))});
    }
    distance_ = DistanceBound(cost, connectivity, g.resolution());
  }

  const Map& map() const { return *map_; }
  const CostModelOptions& cost() const { return cost_; }
  Connectivity connectivity() const { return connectivity_; }
  // Exact: the constructor checked that the count fits a VertexId.
  VertexId NumVertices() const { return static_cast<VertexId>(VertexCount(map_->geometry())); }

  bool ContainsCell(const Cell& c) const { return map_->geometry().Contains(c); }
  CellId CellIdOf(VertexId v) const { return v; }
  Cell CellOf(VertexId v) const { return Decode(v); }
  bool IsEnterable(CellId c) const { return cost_.AllowsCellRisk(map_->Risk(c)); }
  template <class F>
  void ForEachVertexAt(const Cell& c, int /*heading*/, F&& f) const {
    f(static_cast<VertexId>(map_->geometry().Id(c)));
  }

  template <class F>
  void ForEachSuccessor(VertexId u, F&& f) const {
    const std::uint32_t mask = EnterableMask(u);
    for (const MoveInfo& m : moves_) {
      if ((mask & m.required) != m.required) continue;
      const VertexId v = u + m.offset;
      f(v, m.cost + cost_.RiskCost(map_->Risk(v)));
    }
  }
  template <class F>
  void ForEachPredecessor(VertexId v, F&& f) const {
    if (!IsEnterable(v)) return;
    const double risk = cost_.RiskCost(map_->Risk(v));
    const std::uint32_t mask = EnterableMask(v);
    // u = v + m is a predecessor when the move v -> u is legal (same bounding box); u -> v is the
    // reverse move, whose distance cost differs when c_u != c_d.
    for (const MoveInfo& m : moves_) {
      if ((mask & m.required) != m.required) continue;
      f(v + m.offset, m.reverse_cost + risk);
    }
  }

  // Every vertex with an outgoing edge whose cost or existence depends on cell `c` (edges into c,
  // out of c, and moves whose bounding box holds c): what an incremental search must re-examine
  // when c's risk changes. A superset is allowed.
  template <class F>
  void ForEachSourceAffectedByCell(CellId c, F&& f) const {
    const GridGeometry& g = map_->geometry();
    const Cell p = g.CellOf(c);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell a{p.x + dx, p.y + dy, p.z + dz};
          if (g.Contains(a)) f(static_cast<VertexId>(g.Id(a)));
        }
  }

  void AccumulateEdge(VertexId u, VertexId v, CostBreakdown* b) const {
    const Cell a = CellOf(u), c = CellOf(v);
    b->AddEdge(cost_, Move{c.x - a.x, c.y - a.y, c.z - a.z}, map_->geometry().resolution(),
               map_->Risk(v), 0.0);
  }

  class Heuristic {
   public:
    Heuristic(const CellGraph3D& g, const Cell& target, const HeuristicOptions& o, bool reverse)
        : graph_(&g), target_(target), weight_(o.distance_weight), reverse_(reverse) {
      risk_ =
          RiskHeuristicTerm(g.cost_, o, reverse,
                            o.risk && !reverse ? g.map_->Risk(g.map_->geometry().Id(target)) : 0.0);
      if (!g.cost_.UsesDistance()) weight_ = 0.0;
    }
    double operator()(VertexId v) const {
      const Cell c = graph_->CellOf(v);
      int dx = target_.x - c.x, dy = target_.y - c.y, dz = target_.z - c.z;
      if (reverse_) dx = -dx, dy = -dy, dz = -dz;
      double h = weight_ > 0.0 ? weight_ * graph_->distance_(dx, dy, dz) : 0.0;
      if (risk_.active()) {
        h += risk_(risk_.WeightedPrior(graph_->map_->PriorRisk(c.z)), OctileCells(dx, dy, dz));
      }
      return h;
    }

   private:
    const CellGraph3D* graph_;
    Cell target_;
    double weight_;
    bool reverse_;
    RiskHeuristicTerm risk_;
  };
  Heuristic MakeHeuristic(const Cell& target, const HeuristicOptions& o, bool reverse) const {
    return Heuristic(*this, target, o, reverse);
  }

 private:
  struct MoveInfo {
    Move move;
    VertexId offset;
    double cost;
    double reverse_cost;
    std::uint32_t required;
  };
  struct Probe {
    int bit;
    Move d;
    VertexId offset;
  };

  std::uint32_t EnterableMask(VertexId u) const {
    const Cell c = CellOf(u);
    const bool interior =
        c.x > 0 && c.y > 0 && c.z > 0 && c.x < nx_ - 1 && c.y < ny_ - 1 && c.z < nz_ - 1;
    std::uint32_t mask = 0;
    for (const Probe& p : probes_) {
      if (!interior) {
        const int x = c.x + p.d.dx, y = c.y + p.d.dy, z = c.z + p.d.dz;
        if (x < 0 || y < 0 || z < 0 || x >= nx_ || y >= ny_ || z >= nz_) continue;
      }
      if (IsEnterable(u + p.offset)) mask |= 1u << p.bit;
    }
    return mask;
  }

  const Map* map_;
  CostModelOptions cost_;
  Connectivity connectivity_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  internal::FastDivider div_nx_, div_ny_;
  std::vector<MoveInfo> moves_;
  std::vector<Probe> probes_;
  DistanceBound distance_;

  // Cell coordinates of a cell id without hardware division.
  Cell Decode(VertexId cell) const {
    const std::int32_t t = div_nx_.Div(cell);
    const std::int32_t z = div_ny_.Div(t);
    return Cell{cell - t * nx_, t - z * ny_, z};
  }
};

static_assert(SearchGraph<CellGraph3D<PlanningMapArchetype>>);

}  // namespace riskplan
