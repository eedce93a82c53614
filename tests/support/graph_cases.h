// The graph x cost-model combinations every planner's contract test runs on.
#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/grid_graph_2d.h"
#include "riskplan/planners/pose_graph.h"
#include "tests/support/random_maps.h"

namespace riskplan::testing {

// A cost model exercising every term: asymmetric vertical costs, risk, turns.
inline CostModelOptions FullCostModel() {
  CostModelOptions c;
  c.horizontal_cost_per_meter = 1.0;
  c.up_cost_per_meter = 3.0;
  c.down_cost_per_meter = 0.7;
  c.risk_weight = 20.0;
  c.max_cell_risk = 0.5;
  c.turn = TurnCosts{0.3, 1.1, 2.5, 4.0, 0.8};
  return c;
}

inline RandomMapOptions RiskyMapOptions(int nx, int ny, int nz) {
  RandomMapOptions o;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.blocked_fraction = 0.2;
  o.max_free_occupancy = 0.1;
  o.unknown_fraction = 0.1;
  o.risk.neighbour_risk = 0.02;
  o.risk.height_prior = HeightPrior{{0.0, 2.0}, {0.2, 0.05}};
  return o;
}

struct Case2D {
  using Graph = GridGraph2D<DenseRiskMap>;
  static constexpr const char* kName = "2d";
  static RandomMapOptions MapOptions() { return RiskyMapOptions(24, 24, 1); }
  static std::unique_ptr<Graph> Make(const DenseRiskMap& m, const CostModelOptions& c) {
    return std::make_unique<Graph>(m, c, 0);
  }
  static std::unique_ptr<Graph> Make(const DenseRiskMap& m) { return Make(m, FullCostModel()); }
};

template <Connectivity kConn>
struct Case3D {
  using Graph = CellGraph3D<DenseRiskMap>;
  static RandomMapOptions MapOptions() { return RiskyMapOptions(9, 9, 6); }
  static std::unique_ptr<Graph> Make(const DenseRiskMap& m, const CostModelOptions& c) {
    return std::make_unique<Graph>(m, c, kConn);
  }
  static std::unique_ptr<Graph> Make(const DenseRiskMap& m) { return Make(m, FullCostModel()); }
};

struct CasePose {
  using Graph = PoseGraph<DenseRiskMap>;
  static RandomMapOptions MapOptions() { return RiskyMapOptions(9, 9, 5); }
  static std::unique_ptr<Graph> Make(const DenseRiskMap& m, const CostModelOptions& c) {
    return std::make_unique<Graph>(m, c);
  }
  static std::unique_ptr<Graph> Make(const DenseRiskMap& m) { return Make(m, FullCostModel()); }
};

// A random enterable cell of the graph's domain.
template <class Graph>
Cell RandomEnterableCell(const Graph& g, std::mt19937_64& rng) {
  const GridGeometry& geo = g.map().geometry();
  for (;;) {
    Cell c{static_cast<int>(rng() % geo.nx()), static_cast<int>(rng() % geo.ny()),
           static_cast<int>(rng() % geo.nz())};
    if (!g.ContainsCell(c)) c.z = g.ContainsCell(Cell{c.x, c.y, 0}) ? 0 : c.z;
    if (g.ContainsCell(c) && g.IsEnterable(geo.Id(c))) return c;
  }
}

}  // namespace riskplan::testing
