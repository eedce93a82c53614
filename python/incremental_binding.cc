// riskplan.IncrementalPlanner: one replanning search (D* Lite and the others of
// navigation/navigation_2d.h) on its own copy of a map, fed with changed cells.
#include <pybind11/stl.h>

#include <memory>
#include <span>
#include <sstream>
#include <utility>
#include <vector>

#include "bindings.h"
#include "riskplan/navigation/navigation_2d.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/grid_graph_2d.h"
#include "riskplan/planners/planner_factory.h"
#include "riskplan/planners/planner_registry.h"
#include "riskplan/planners/pose_graph.h"

namespace riskplan::python {
namespace {

// The one place where Python's names of the replanning searches are looked up: the registry's
// planners with D* Lite's interface on the caller's graph.
PlannerKind ReplannerFromName(const std::string& name) {
  PlannerKind kind;
  std::string error;
  if (!PlannerFromString(name, PlannerUse::kReplanOnGraph, &kind, &error, "incremental planner")) {
    Raise(error);
  }
  return kind;
}

class IncrementalPlanner {
 public:
  IncrementalPlanner(const PyMap& pymap, const py::handle& start, const py::handle& goal,
                     bool metres, const std::string& planner, const std::string& graph,
                     int connectivity, const py::object& cost_spec, const py::object& risk_spec,
                     std::int64_t max_expansions, double max_time)
      : pymap_(pymap) {
    const PlannerKind kind = ReplannerFromName(planner);
    cost_ = CostFromPython(cost_spec);
    std::string error;
    if (!cost_.IsValid(&error)) Raise(error);
    if (!cost_.UsesDistance()) {
      Raise("the incremental planners need positive edge costs; the safest objective has none");
    }
    const RiskModelOptions risk = RiskFromPython(risk_spec, pymap_);
    Connectivity conn;
    if (!EnumFromString(std::to_string(connectivity), &conn, &error, "connectivity")) {
      Raise(error);
    }
    GraphKind g = GraphKind::kCell;
    const GridGeometry& geometry = pymap.grid.geometry();
    if (graph == "auto") {
      g = geometry.nz() == 1 ? GraphKind::k2D : GraphKind::kCell;
    } else if (!EnumFromString(graph, &g, &error, "graph")) {
      Raise(error);
    }
    query_.start = CellFromPython(start, pymap_, metres, "start");
    query_.goal = CellFromPython(goal, pymap_, metres, "goal");
    if (g == GraphKind::k2D && query_.start.z != query_.goal.z) {
      Raise("graph 2d plans in one layer, but start z = " + std::to_string(query_.start.z) +
            " and goal z = " + std::to_string(query_.goal.z) + " differ");
    }
    if (g == GraphKind::k2D && !geometry.Contains(query_.start)) {
      Raise("invalid-start: start " + ToString(query_.start) + " is outside the map (" +
            std::to_string(geometry.nx()) + " x " + std::to_string(geometry.ny()) + " x " +
            std::to_string(geometry.nz()) + " cells)");
    }
    map_ = std::make_unique<DenseRiskMap>(pymap_.grid, risk);
    ReplannerOptions options;
    options.stop.max_expansions = max_expansions;
    options.stop.max_time_in_seconds = max_time;
    if (!options.stop.IsValid(&error)) Raise(error);
    switch (g) {
      case GraphKind::k2D:
        g2_ = std::make_unique<GridGraph2D<DenseRiskMap>>(*map_, cost_, query_.start.z);
        planner_ = MakeReplanningPlanner(kind, *g2_, query_, options);
        break;
      case GraphKind::kCell:
        g3_ = std::make_unique<CellGraph3D<DenseRiskMap>>(*map_, cost_, conn);
        planner_ = MakeReplanningPlanner(kind, *g3_, query_, options);
        break;
      case GraphKind::kPose:
        gp_ = std::make_unique<PoseGraph<DenseRiskMap>>(*map_, cost_);
        planner_ = MakeReplanningPlanner(kind, *gp_, query_, options);
        break;
    }
  }

  // Sets the occupancy of `cells` ((N, 3) or (N, 2) integers) to `occupancy` (one value or N),
  // recomputes the risk where it can have changed and hands the changed cells to the search.
  // Returns the number of cells whose risk changed.
  std::size_t Update(const py::array_t<long long, py::array::forcecast>& cells,
                     const py::array_t<double, py::array::forcecast>& occupancy) {
    if (cells.ndim() != 2 || (cells.shape(1) != 2 && cells.shape(1) != 3)) {
      Raise("changed_cells must be an (N, 3) or (N, 2) array of integer cells");
    }
    const py::ssize_t n = cells.shape(0);
    if (!(occupancy.size() == 1 || (occupancy.ndim() == 1 && occupancy.shape(0) == n))) {
      Raise("occupancy must be one value or one per changed cell");
    }
    const GridGeometry& g = map_->geometry();
    auto c = cells.unchecked<2>();
    const double* occ = occupancy.data();
    std::vector<std::pair<CellId, float>> changes;
    for (py::ssize_t i = 0; i < n; ++i) {
      const Cell cell{static_cast<int>(c(i, 0)), static_cast<int>(c(i, 1)),
                      cells.shape(1) == 3 ? static_cast<int>(c(i, 2)) : 0};
      const double v = occ[occupancy.size() == 1 ? 0 : i];
      if (!g.Contains(cell)) {
        Raise("changed_cells[" + std::to_string(i) + "] = " + ToString(cell) +
              " is outside the map");
      }
      if (!(v >= 0.0 && v <= 1.0)) {
        std::ostringstream s;
        s << "occupancy[" << i << "] = " << v << " is not a probability in [0, 1]";
        Raise(s.str());
      }
      changes.emplace_back(g.Id(cell), static_cast<float>(v));
    }
    py::gil_scoped_release release;
    for (const auto& [id, v] : changes) {
      map_->SetKnown(id, v);
      pymap_.grid.SetKnown(id, v);
    }
    const std::vector<CellId> changed = map_->Finalize();
    planner_->NotifyCellsChanged(std::span<const CellId>(changed));
    return changed.size();
  }

  py::dict Replan(const py::object& start, bool metres) {
    if (!start.is_none()) {
      const Cell c = CellFromPython(start, pymap_, metres, "start");
      planner_->MoveStart(c, kAnyHeading);
    }
    SearchSummary s;
    {
      py::gil_scoped_release release;
      s = planner_->Solve();
    }
    if (s.status == SearchStatus::kInvalidStart || s.status == SearchStatus::kInvalidGoal ||
        s.status == SearchStatus::kInvalidOptions) {
      Raise(std::string(EnumToString(s.status)) + (s.message.empty() ? "" : ": " + s.message));
    }
    return SummaryToDict(s, map_->geometry());
  }

  std::shared_ptr<PyMap> Map() const { return std::make_shared<PyMap>(pymap_); }

 private:
  PyMap pymap_;
  CostModelOptions cost_;
  SearchQuery query_;
  std::unique_ptr<DenseRiskMap> map_;
  std::unique_ptr<GridGraph2D<DenseRiskMap>> g2_;
  std::unique_ptr<CellGraph3D<DenseRiskMap>> g3_;
  std::unique_ptr<PoseGraph<DenseRiskMap>> gp_;
  std::unique_ptr<ReplanningPlanner> planner_;
};

}  // namespace

void BindIncremental(py::module_& m) {
  py::class_<IncrementalPlanner>(m, "_IncrementalPlanner")
      .def(py::init<const PyMap&, const py::handle&, const py::handle&, bool, const std::string&,
                    const std::string&, int, const py::object&, const py::object&, std::int64_t,
                    double>(),
           py::arg("map"), py::arg("start"), py::arg("goal"), py::arg("metres"), py::arg("planner"),
           py::arg("graph"), py::arg("connectivity"), py::arg("cost"), py::arg("risk"),
           py::arg("max_expansions"), py::arg("max_time"))
      .def("update", &IncrementalPlanner::Update, py::arg("changed_cells"), py::arg("occupancy"))
      .def("replan", &IncrementalPlanner::Replan, py::arg("start"), py::arg("metres"))
      .def_property_readonly("map", &IncrementalPlanner::Map);
  m.def("_incremental_planner_names", [] {
    std::vector<std::string> names;
    for (const PlannerTraits& t : kPlanners) {
      if (Offers(t, PlannerUse::kReplanOnGraph)) names.emplace_back(t.name);
    }
    return names;
  });
}

}  // namespace riskplan::python
