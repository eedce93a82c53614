// Shared parts of the Python bindings (module riskplan._core): the map object, and the conversions
// from Python arguments to the library's Options, whose IsValid messages become ValueErrors with
// the same text as the CLI's.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/planner.h"
#include "riskplan/planners/risk_model.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::python {

namespace py = pybind11;

// A map as Python holds it: the occupancy grid of planning cells. A map made from a risk array
// keeps the risk model fixed at "occupancy" (its cells' occupancy is their risk).
struct PyMap {
  VoxelGrid grid;
  bool fixed_risk = false;
  std::string description;
};

// Raises ValueError(message).
[[noreturn]] void Raise(const std::string& message);

// The planner kind of a name, "unknown planner 'x' (valid: ...)" otherwise. The one place where
// Python's planner names are looked up.
PlannerKind PlannerFromName(const std::string& name);

// `spec` is a preset name, or a dict {"preset": name, field: value, ...}; fields are the
// Options' own names (risk_weight, max_cell_risk, horizontal_cost_per_meter, turn_deg90, ...).
CostModelOptions CostFromPython(const py::object& spec);
RiskModelOptions RiskFromPython(const py::object& spec, const PyMap& map);

// A cell of `map` from a Python sequence of 2 or 3 numbers: integers in cells, or metres when
// `metres` (then it must lie inside the map). `what` names it in messages ("start", "goal").
Cell CellFromPython(const py::handle& value, const PyMap& map, bool metres, const char* what);

// The summary as a dict (the riskplan.Summary dataclass is built from it in Python).
py::dict SummaryToDict(const SearchSummary& s, const GridGeometry& geometry);

void BindMap(py::module_& m);
void BindPlan(py::module_& m);
void BindIncremental(py::module_& m);

}  // namespace riskplan::python
