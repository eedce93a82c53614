// riskplan.Map: an occupancy grid of planning cells from numpy arrays or map files.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "bindings.h"
#include "riskplan/maps/planning_input.h"
#include "riskplan/planners/dense_risk_map.h"

namespace riskplan::python {
namespace {

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

GridGeometry GeometryOf(const py::buffer_info& info, double resolution,
                        const std::vector<double>& origin) {
  if (info.ndim != 2 && info.ndim != 3) {
    Raise("the array must be 2-D (x, y) or 3-D (x, y, z), not " + std::to_string(info.ndim) + "-D");
  }
  for (py::ssize_t d : info.shape) {
    if (d <= 0 || d > (1 << 30)) Raise("the array has an empty or oversized axis");
  }
  if (!(resolution > 0 && std::isfinite(resolution))) {
    Raise("resolution = " + Number(resolution) + " must be finite and > 0");
  }
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1]) ||
      !std::isfinite(origin[2])) {
    Raise("origin must be three finite numbers of metres (x, y, z)");
  }
  const int nz = info.ndim == 3 ? static_cast<int>(info.shape[2]) : 1;
  return GridGeometry(static_cast<int>(info.shape[0]), static_cast<int>(info.shape[1]), nz,
                      resolution, Point3{origin[0], origin[1], origin[2]});
}

std::string Index(const Cell& c, bool three_d) {
  return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) +
         (three_d ? ", " + std::to_string(c.z) : std::string()) + "]";
}

// `values` is a probability per cell (occupancy or risk); `known` (optional, same shape) marks
// observed cells, the others stay unknown.
std::shared_ptr<PyMap> FromArray(const py::array_t<double, py::array::forcecast>& values,
                                 double resolution, const std::vector<double>& origin,
                                 const py::object& known, const char* what, bool fixed_risk) {
  const py::buffer_info info = values.request();
  const GridGeometry g = GeometryOf(info, resolution, origin);
  py::array_t<bool, py::array::forcecast> known_array;
  if (!known.is_none()) {
    known_array = py::array_t<bool, py::array::forcecast>::ensure(known);
    if (!known_array || known_array.ndim() != values.ndim() ||
        !std::equal(values.shape(), values.shape() + values.ndim(), known_array.shape())) {
      Raise("known must be a boolean array of the same shape as the " + std::string(what));
    }
  }
  auto map = std::make_shared<PyMap>();
  map->grid = VoxelGrid(g);
  map->fixed_risk = fixed_risk;
  const bool three_d = values.ndim() == 3;
  for (CellId id = 0; id < g.NumCells(); ++id) {
    const Cell c = g.CellOf(id);
    const double v = three_d ? values.at(c.x, c.y, c.z) : values.at(c.x, c.y);
    if (!known.is_none() && !(three_d ? known_array.at(c.x, c.y, c.z) : known_array.at(c.x, c.y))) {
      continue;
    }
    if (!(v >= 0.0 && v <= 1.0)) {
      Raise(std::string(what) + Index(c, three_d) + " = " + Number(v) +
            " is not a probability in [0, 1]");
    }
    map->grid.SetKnown(id, static_cast<float>(v));
  }
  std::ostringstream d;
  d << "numpy " << what << " " << g.nx() << " x " << g.ny() << " x " << g.nz();
  map->description = d.str();
  return map;
}

std::shared_ptr<PyMap> Load(const std::string& path, double cell_size, const std::string& sensor,
                            const std::vector<std::vector<double>>& include_points) {
  maps::PlanningInputOptions options;
  options.cell_size_in_meters = cell_size;
  std::string error;
  if (!maps::SensorModelOptions::FromPresetName(sensor, &options.sensor, &error)) {
    Raise("sensor: " + error);
  }
  for (const auto& p : include_points) {
    if (p.size() != 3) Raise("include_points: each point is x, y, z in metres");
    options.include_points.push_back(Point3{p[0], p[1], p[2]});
  }
  maps::PlanningInput input;
  bool ok;
  {
    py::gil_scoped_release release;
    ok = maps::LoadPlanningInput(path, options, &input, &error);
  }
  if (!ok) Raise(error);
  auto map = std::make_shared<PyMap>();
  map->grid = std::move(input.grid);
  map->description = input.description;
  return map;
}

template <class T, class F>
py::array_t<T> PerCell(const GridGeometry& g, F value) {
  py::array_t<T> out({static_cast<py::ssize_t>(g.nx()), static_cast<py::ssize_t>(g.ny()),
                      static_cast<py::ssize_t>(g.nz())});
  auto a = out.template mutable_unchecked<3>();
  for (CellId id = 0; id < g.NumCells(); ++id) {
    const Cell c = g.CellOf(id);
    a(c.x, c.y, c.z) = value(id);
  }
  return out;
}

}  // namespace

void BindMap(py::module_& m) {
  py::class_<PyMap, std::shared_ptr<PyMap>>(m, "Map",
                                            "An occupancy grid of planning cells, indexed "
                                            "[x, y, z] (a 2-D map has one layer, z = 0).")
      .def_static(
          "from_occupancy",
          [](const py::array_t<double, py::array::forcecast>& occupancy, double resolution,
             const std::vector<double>& origin, const py::object& known) {
            return FromArray(occupancy, resolution, origin, known, "occupancy", false);
          },
          py::arg("occupancy"), py::arg("resolution") = 1.0,
          py::arg("origin") = std::vector<double>{0, 0, 0}, py::arg("known") = py::none(),
          "A map from occupancy probabilities in [0, 1] (bool arrays: True = occupied), shape "
          "(nx, ny) or (nx, ny, nz). Cells where `known` is False are unknown.")
      .def_static(
          "from_risk",
          [](const py::array_t<double, py::array::forcecast>& risk, double resolution,
             const std::vector<double>& origin) {
            return FromArray(risk, resolution, origin, py::none(), "risk", true);
          },
          py::arg("risk"), py::arg("resolution") = 1.0,
          py::arg("origin") = std::vector<double>{0, 0, 0},
          "A map whose cells carry the given risk in [0, 1]; the risk model is fixed.")
      .def_static("load", &Load, py::arg("path"), py::arg("cell_size") = 0.0,
                  py::arg("sensor") = "ground-truth",
                  py::arg("include_points") = std::vector<std::vector<double>>{},
                  "A MovingAI .map / .3dmap, riskplan .voxmap, OctoMap .bt / .ot file or a "
                  "world (a .yaml file or a built-in name), as `riskplan plan --map` reads it.")
      .def_property_readonly("shape",
                             [](const PyMap& p) {
                               const GridGeometry& g = p.grid.geometry();
                               return py::make_tuple(g.nx(), g.ny(), g.nz());
                             })
      .def_property_readonly("resolution",
                             [](const PyMap& p) { return p.grid.geometry().resolution(); })
      .def_property_readonly("origin",
                             [](const PyMap& p) {
                               const Point3& o = p.grid.geometry().origin();
                               return py::make_tuple(o.x, o.y, o.z);
                             })
      .def_property_readonly("description", [](const PyMap& p) { return p.description; })
      .def_property_readonly("fixed_risk", [](const PyMap& p) { return p.fixed_risk; })
      .def_property_readonly(
          "occupancy",
          [](const PyMap& p) {
            return PerCell<float>(p.grid.geometry(), [&](CellId id) {
              return p.grid.IsKnown(id) ? p.grid.Occupancy(id) : NAN;
            });
          },
          "Occupancy per cell, NaN where unknown (a copy)")
      .def_property_readonly(
          "known",
          [](const PyMap& p) {
            return PerCell<bool>(p.grid.geometry(), [&](CellId id) { return p.grid.IsKnown(id); });
          },
          "True where the cell is observed (a copy)")
      .def(
          "risk",
          [](const PyMap& p, const py::object& risk) {
            const DenseRiskMap map(p.grid, RiskFromPython(risk, p));
            return PerCell<float>(p.grid.geometry(), [&](CellId id) { return map.Risk(id); });
          },
          py::arg("risk") = "occupancy", "The risk of every cell under a risk model")
      .def(
          "cell_of",
          [](const PyMap& p, const py::handle& point) {
            const Cell c = CellFromPython(point, p, true, "point");
            return py::make_tuple(c.x, c.y, c.z);
          },
          py::arg("point"), "The cell (x, y, z) containing a point in metres")
      .def(
          "center",
          [](const PyMap& p, const py::handle& cell) {
            const Point3 c = p.grid.geometry().Center(CellFromPython(cell, p, false, "cell"));
            return py::make_tuple(c.x, c.y, c.z);
          },
          py::arg("cell"), "The centre of a cell in metres")
      .def("__repr__", [](const PyMap& p) {
        const GridGeometry& g = p.grid.geometry();
        std::ostringstream s;
        s << "riskplan.Map(" << p.description << ", " << g.nx() << " x " << g.ny() << " x "
          << g.nz() << " cells of " << g.resolution() << " m)";
        return s.str();
      });
}

}  // namespace riskplan::python
