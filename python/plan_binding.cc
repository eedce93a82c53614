// riskplan.plan: one static query, as `riskplan plan` runs it (cli/plan_command.cc),
// with the same checks and messages.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "bindings.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/presets.h"

namespace riskplan::python {
namespace {

// "preset" plus the listed fields of a dict spec; anything else is an error naming the valid keys.
template <class Options, class SetField>
Options FromSpec(const py::object& spec, const char* what,
                 bool (*preset)(const std::string&, Options*, std::string*),
                 const char* default_preset, const std::string& valid_keys, SetField set_field) {
  Options out;
  std::string error;
  if (py::isinstance<py::str>(spec)) {
    if (!preset(spec.cast<std::string>(), &out, &error)) Raise(error);
    return out;
  }
  if (!py::isinstance<py::dict>(spec)) {
    Raise(std::string(what) + " must be a preset name or a dict {\"preset\": name, field: value}");
  }
  const py::dict d = spec.cast<py::dict>();
  const std::string name =
      d.contains("preset") ? py::str(d["preset"]).cast<std::string>() : std::string(default_preset);
  if (!preset(name, &out, &error)) Raise(error);
  for (const auto& [key, value] : d) {
    const std::string k = py::str(key).cast<std::string>();
    if (k == "preset") continue;
    if (!set_field(k, py::reinterpret_borrow<py::object>(value), &out)) {
      Raise(std::string(what) + ": unknown field '" + k + "' (valid: preset, " + valid_keys + ")");
    }
  }
  return out;
}

void Check(bool ok, const std::string& error) {
  if (!ok) Raise(error);
}

}  // namespace

void Raise(const std::string& message) { throw py::value_error(message); }

PlannerKind PlannerFromName(const std::string& name) {
  PlannerKind kind;
  std::string error;
  if (!PlannerFromString(name, PlannerUse::kOneShot, &kind, &error)) Raise(error);
  return kind;
}

CostModelOptions CostFromPython(const py::object& spec) {
  return FromSpec<CostModelOptions>(
      spec, "cost", &CostModelFromPresetName, "distance",
      "horizontal_cost_per_meter, up_cost_per_meter, down_cost_per_meter, risk_weight, "
      "max_cell_risk, turn_deg45, turn_deg90, turn_deg135, turn_deg180, turn_vertical_switch, "
      "objective, exponential_base",
      [](const std::string& k, const py::object& v, CostModelOptions* o) {
        std::pair<const char*, double*> fields[] = {
            {"horizontal_cost_per_meter", &o->horizontal_cost_per_meter},
            {"up_cost_per_meter", &o->up_cost_per_meter},
            {"down_cost_per_meter", &o->down_cost_per_meter},
            {"risk_weight", &o->risk_weight},
            {"max_cell_risk", &o->max_cell_risk},
            {"turn_deg45", &o->turn.deg45},
            {"turn_deg90", &o->turn.deg90},
            {"turn_deg135", &o->turn.deg135},
            {"turn_deg180", &o->turn.deg180},
            {"turn_vertical_switch", &o->turn.vertical_switch},
            {"exponential_base", &o->exponential_base}};
        for (auto& [name, field] : fields) {
          if (k == name) {
            *field = v.cast<double>();
            return true;
          }
        }
        if (k == "objective") {
          std::string error;
          Check(EnumFromString(v.cast<std::string>(), &o->objective, &error, "objective"), error);
          return true;
        }
        return false;
      });
}

RiskModelOptions RiskFromPython(const py::object& spec, const PyMap& map) {
  RiskModelOptions risk = FromSpec<RiskModelOptions>(
      spec, "risk", &RiskModelFromPresetName, "occupancy",
      "neighbour_risk, neighbourhood, robot_radius_in_meters, height_prior, ground_is_occupied",
      [](const std::string& k, const py::object& v, RiskModelOptions* o) {
        std::string error;
        if (k == "neighbour_risk") {
          o->neighbour_risk = v.cast<double>();
        } else if (k == "robot_radius_in_meters") {
          o->robot_radius_in_meters = v.cast<double>();
        } else if (k == "ground_is_occupied") {
          o->ground_is_occupied = v.cast<bool>();
        } else if (k == "neighbourhood") {
          Check(EnumFromString(py::str(v).cast<std::string>(), &o->neighbourhood, &error,
                               "neighbourhood"),
                error);
        } else if (k == "height_prior") {
          Check(HeightPrior::FromPresetName(v.cast<std::string>(), &o->height_prior, &error),
                "height_prior: " + error);
        } else {
          return false;
        }
        return true;
      });
  std::string error;
  if (!risk.IsValid(&error)) Raise(error);
  if (map.fixed_risk) {
    RiskModelOptions plain;
    RiskModelFromPresetName("occupancy", &plain, nullptr);
    if (risk.neighbour_risk != plain.neighbour_risk ||
        risk.height_prior.probability != plain.height_prior.probability ||
        risk.height_prior.min_altitude_in_meters != plain.height_prior.min_altitude_in_meters) {
      Raise("this map was made from a risk array: its risk is fixed (risk=\"occupancy\")");
    }
  }
  return risk;
}

Cell CellFromPython(const py::handle& value, const PyMap& map, bool metres, const char* what) {
  const GridGeometry& g = map.grid.geometry();
  std::vector<double> v;
  try {
    v = value.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    Raise(std::string(what) + " must be a sequence of 2 or 3 numbers");
  }
  if (v.size() == 2) v.push_back(metres ? g.origin().z + 0.5 * g.resolution() : 0.0);
  if (v.size() != 3) Raise(std::string(what) + " must be a sequence of 2 or 3 numbers");
  std::ostringstream text;
  text << v[0] << "," << v[1] << "," << v[2];
  for (double x : v) {
    if (!std::isfinite(x)) {
      Raise(std::string(what) + " " + text.str() + " is not finite (" +
            (metres ? "metres" : "cells") + ")");
    }
  }
  if (metres) {
    Cell c;
    if (!g.CellAt(Point3{v[0], v[1], v[2]}, &c)) {
      const Point3& o = g.origin();
      const double r = g.resolution();
      std::ostringstream s;
      s << what << " " << text.str() << " m is outside the map (x " << o.x << " to "
        << o.x + g.nx() * r << ", y " << o.y << " to " << o.y + g.ny() * r << ", z " << o.z
        << " to " << o.z + g.nz() * r << " m)";
      Raise(s.str());
    }
    return c;
  }
  for (double x : v) {
    if (x != std::floor(x) || std::abs(x) > 1e9) {
      Raise(std::string(what) + " " + text.str() + ": a cell has integer coordinates");
    }
  }
  return Cell{static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2])};
}

py::dict SummaryToDict(const SearchSummary& s, const GridGeometry& g) {
  py::dict d;
  d["status"] = std::string(EnumToString(s.status));
  d["message"] = s.message;
  d["quality"] = std::string(EnumToString(s.quality));
  d["suboptimality_bound"] = s.suboptimality_bound;
  d["cost"] = s.cost;
  const CostBreakdown& b = s.breakdown;
  py::dict breakdown;
  breakdown["horizontal_meters"] = b.horizontal_meters;
  breakdown["up_meters"] = b.up_meters;
  breakdown["down_meters"] = b.down_meters;
  breakdown["distance_cost"] = b.distance_cost;
  breakdown["turn_cost"] = b.turn_cost;
  breakdown["expected_failures"] = b.expected_failures;
  breakdown["failure_probability"] = b.failure_probability;
  breakdown["risk_cost"] = b.risk_cost;
  breakdown["total"] = b.total;
  d["breakdown"] = breakdown;
  for (const auto& [name, value] : {std::pair{"expansions", s.expansions},
                                    {"generated", s.generated},
                                    {"heap_pushes", s.heap_pushes},
                                    {"heap_pops", s.heap_pops},
                                    {"reopened", s.reopened},
                                    {"heap_updates", s.heap_updates},
                                    {"key_updates", s.key_updates},
                                    {"rhs_updates", s.rhs_updates},
                                    {"changed_cells", s.changed_cells}}) {
    d[name] = value;
  }
  d["reinitialized"] = s.reinitialized;
  d["note"] = s.note;
  d["time_in_seconds"] = s.time_in_seconds;
  py::list stages;
  for (const StageSummary& st : s.stages) {
    py::dict x;
    x["graph"] = st.graph;
    x["heuristic_weight"] = st.heuristic_weight;
    x["status"] = std::string(EnumToString(st.status));
    x["cost"] = st.cost;
    x["expansions"] = st.expansions;
    x["time_in_seconds"] = st.time_in_seconds;
    stages.append(x);
  }
  d["stages"] = stages;
  py::array_t<int> path({static_cast<py::ssize_t>(s.path.size()), py::ssize_t{3}});
  py::array_t<double> path_m({static_cast<py::ssize_t>(s.path.size()), py::ssize_t{3}});
  auto p = path.mutable_unchecked<2>();
  auto q = path_m.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.path.size(); ++i) {
    const Cell& c = s.path[i];
    const Point3 m = g.Center(c);
    const auto r = static_cast<py::ssize_t>(i);
    p(r, 0) = c.x, p(r, 1) = c.y, p(r, 2) = c.z;
    q(r, 0) = m.x, q(r, 1) = m.y, q(r, 2) = m.z;
  }
  d["path"] = path;
  d["path_m"] = path_m;
  d["report"] = s.FullReport();
  return d;
}

void BindPlan(py::module_& m) {
  m.def(
      "_plan",
      [](const PyMap& pymap, const py::handle& start_in, const py::handle& goal_in, bool metres,
         const std::string& planner, const std::string& graph, int connectivity,
         const py::object& cost, const py::object& risk_spec, double alpha, bool risk_heuristic,
         std::int64_t max_expansions, double max_time) {
        std::string error;
        PlannerOptions po;
        po.planner = PlannerFromName(planner);
        po.cost = CostFromPython(cost);
        po.search.heuristic_weight = alpha;
        po.search.risk_heuristic = risk_heuristic;
        po.search.stop.max_expansions = max_expansions;
        po.search.stop.max_time_in_seconds = max_time;
        po.pipeline.max_total_expansions = max_expansions;
        po.pipeline.max_time_in_seconds = max_time;
        po.pipeline.risk_heuristic = risk_heuristic;
        Check(
            EnumFromString(std::to_string(connectivity), &po.connectivity, &error, "connectivity"),
            error);
        const RiskModelOptions risk = RiskFromPython(risk_spec, pymap);
        if (graph != "auto") {
          Check(EnumFromString(graph, &po.graph, &error, "graph"), error);
        }
        Check(po.IsValid(&error), error);

        const GridGeometry& geometry = pymap.grid.geometry();
        const Cell start = CellFromPython(start_in, pymap, metres, "start");
        const Cell goal = CellFromPython(goal_in, pymap, metres, "goal");
        if (graph == "auto") po.graph = geometry.nz() == 1 ? GraphKind::k2D : GraphKind::kCell;
        if (po.graph == GraphKind::k2D) {
          if (start.z != goal.z) {
            Raise("graph 2d plans in one layer, but start z = " + std::to_string(start.z) +
                  " and goal z = " + std::to_string(goal.z) + " differ");
          }
          po.layer = start.z;
          if (!geometry.Contains(start)) {
            Raise("invalid-start: start " + ToString(start) + " is outside the map (" +
                  std::to_string(geometry.nx()) + " x " + std::to_string(geometry.ny()) + " x " +
                  std::to_string(geometry.nz()) + " cells)");
          }
        }
        Check(po.IsValid(&error), error);
        const bool pose = po.graph == GraphKind::kPose || po.planner == PlannerKind::kStaged;
        if (pose && geometry.NumCells() * kNumHeadings > std::numeric_limits<VertexId>::max()) {
          Raise("the pose-lifted graph would have " +
                std::to_string(geometry.NumCells() * kNumHeadings) +
                " vertices (cells x 10 headings), more than the 2^31 - 1 a graph can index");
        }
        SearchSummary s;
        {
          // The map, the planner and the search touch no Python object.
          py::gil_scoped_release release;
          const DenseRiskMap map(pymap.grid, risk);
          Planner<DenseRiskMap> p(map, po);
          s = p.Solve(SearchQuery{start, kAnyHeading, goal});
        }
        if (s.status == SearchStatus::kInvalidStart || s.status == SearchStatus::kInvalidGoal ||
            s.status == SearchStatus::kInvalidOptions) {
          Raise(std::string(EnumToString(s.status)) + (s.message.empty() ? "" : ": " + s.message));
        }
        return SummaryToDict(s, geometry);
      },
      py::arg("map"), py::arg("start"), py::arg("goal"), py::arg("metres"), py::arg("planner"),
      py::arg("graph"), py::arg("connectivity"), py::arg("cost"), py::arg("risk"), py::arg("alpha"),
      py::arg("risk_heuristic"), py::arg("max_expansions"), py::arg("max_time"));
  m.def("_planner_names", [] {
    std::vector<std::string> names;
    for (const PlannerTraits& t : kPlanners) {
      if (Offers(t, PlannerUse::kOneShot)) names.emplace_back(t.name);
    }
    return names;
  });
}

}  // namespace riskplan::python
