#include "riskplan/cli/plan_octomap.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <utility>

#include "riskplan/cli/cli_support.h"
#include "riskplan/core/io/atomic_file.h"
#include "riskplan/planners/presets.h"

namespace riskplan::cli {
namespace {

// "x,y,z" in metres, finite.
bool ParsePointInMeters(const std::string& text, Point3* p, std::string* error) {
  double v[3];
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? text.find(',', pos) : text.size();
    if (end == std::string::npos) {
      *error = "'" + text + "' is not x,y,z in metres";
      return false;
    }
    const std::string part = text.substr(pos, end - pos);
    const char* first = part.data();
    const char* last = part.data() + part.size();
    const auto [ptr, ec] = std::from_chars(first, last, v[i]);
    if (ec != std::errc() || ptr != last || !std::isfinite(v[i])) {
      *error = "'" + text + "': '" + part + "' is not a finite number of metres";
      return false;
    }
    pos = end + 1;
  }
  *p = Point3{v[0], v[1], v[2]};
  return true;
}

std::string Bounds(const GridGeometry& g) {
  std::ostringstream s;
  const Point3& o = g.origin();
  const double r = g.resolution();
  s << "x " << o.x << " to " << o.x + g.nx() * r << ", y " << o.y << " to " << o.y + g.ny() * r
    << ", z " << o.z << " to " << o.z + g.nz() * r << " m";
  return s.str();
}

// Exactly one of the two forms must give an endpoint.
void CheckOneOf(const std::string& command, const char* what, const std::string& cell,
                const std::string& metres) {
  if (!cell.empty() && !metres.empty()) {
    Fail(command, kExitBadInput,
         std::string("--") + what + " and --" + what + "-m both give the " + what +
             "; give one of them");
  }
  if (cell.empty() && metres.empty()) {
    Fail(command, kExitBadInput,
         std::string("--") + what + " (a cell) or --" + what + "-m (metres) is required");
  }
}

Cell Resolve(const std::string& command, const char* what, const std::string& cell_text,
             const std::string& metres_text, const GridGeometry& geometry) {
  std::string error;
  if (!cell_text.empty()) {
    Cell c;
    ParseCell(cell_text, &c, nullptr);  // validated by CellValidator
    return c;
  }
  Point3 p;
  ParsePointInMeters(metres_text, &p, &error);  // checked before the map was loaded
  Cell c;
  if (!geometry.CellAt(p, &c)) {
    Fail(command, kExitBadInput,
         std::string("--") + what + "-m " + metres_text + " is outside the map (" +
             Bounds(geometry) + ")");
  }
  return c;
}

}  // namespace

void AddPlanInputOptions(CLI::App* sub, PlanInputArgs* a) {
  sub->add_option("--start", a->start_cell, "Start cell x,y,z (integers; x,y means z = 0)")
      ->check(CellValidator());
  sub->add_option("--goal", a->goal_cell, "Goal cell x,y,z")->check(CellValidator());
  sub->add_option("--start-m", a->start_m,
                  "Start x,y,z in metres in the map's frame (instead of --start)");
  sub->add_option("--goal-m", a->goal_m, "Goal x,y,z in metres (instead of --goal)");
  sub->add_option("--cell-size", a->cell_size,
                  "Planning cell edge in metres for OctoMap files (a multiple of their "
                  "resolution) and worlds; 0: the tree's resolution, 1 m for a world")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--sensor", a->sensor,
                  "Occupancy of an OctoMap's free / occupied leaves and a world's cells: "
                  "ground-truth (0.001 / 0.999), octomap or reference clamping values")
      ->check(CLI::IsMember({"ground-truth", "octomap", "reference"}));
  sub->add_option("--risk-preset", a->risk_preset,
                  std::string("Risk model preset (") + std::string(kRiskPresetNames) +
                      "; occupancy: a cell's risk is its occupancy probability); --p-n, "
                      "--neighbourhood, --robot-radius, --height-prior and --ground-occupied "
                      "override single values");
  sub->add_option("--waypoints", a->waypoints,
                  "CSV of the path's waypoints in metres (the turning points; written to a "
                  "temporary and renamed; only if a path is found)");
}

RiskModelOptions RiskPresetOrFail(const std::string& command, const PlanInputArgs& a) {
  RiskModelOptions risk;
  std::string error;
  if (!RiskModelFromPresetName(a.risk_preset, &risk, &error)) {
    Fail(command, kExitBadInput, "--risk-preset: " + error);
  }
  return risk;
}

maps::PlanningInput LoadPlanInput(const std::string& command, const std::string& map,
                                  const PlanInputArgs& a, PlanEndpoints* endpoints) {
  std::string error;
  maps::PlanningInputOptions options;
  options.cell_size_in_meters = a.cell_size;
  if (!maps::SensorModelOptions::FromPresetName(a.sensor, &options.sensor, &error)) {
    Fail(command, kExitBadInput, "--sensor: " + error);
  }
  CheckOneOf(command, "start", a.start_cell, a.start_m);
  CheckOneOf(command, "goal", a.goal_cell, a.goal_m);
  for (const auto& [flag, text] : {std::pair{"--start-m", a.start_m}, {"--goal-m", a.goal_m}}) {
    if (text.empty()) continue;
    Point3 p;
    if (!ParsePointInMeters(text, &p, &error)) Fail(command, kExitBadInput, flag + (" " + error));
    options.include_points.push_back(p);
  }
  maps::PlanningInput input;
  if (!maps::LoadPlanningInput(map, options, &input, &error)) {
    if (error.rfind("cell_size_in_meters", 0) == 0 ||
        error.find(": cell_size_in_meters") != std::string::npos) {
      error = "--cell-size: " + error;
    }
    Fail(command, kExitBadInput, error);
  }
  const GridGeometry& g = input.grid.geometry();
  endpoints->start = Resolve(command, "start", a.start_cell, a.start_m, g);
  endpoints->goal = Resolve(command, "goal", a.goal_cell, a.goal_m, g);
  return input;
}

std::vector<Point3> Waypoints(const GridGeometry& geometry, const std::vector<Cell>& path) {
  std::vector<Point3> out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const bool turn = i > 0 && i + 1 < path.size() &&
                      (path[i].x - path[i - 1].x != path[i + 1].x - path[i].x ||
                       path[i].y - path[i - 1].y != path[i + 1].y - path[i].y ||
                       path[i].z - path[i - 1].z != path[i + 1].z - path[i].z);
    if (i == 0 || i + 1 == path.size() || turn) out.push_back(geometry.Center(path[i]));
  }
  return out;
}

void WriteWaypoints(const std::string& command, const PlanInputArgs& a, const std::string& header,
                    const GridGeometry& geometry, const std::vector<Cell>& path) {
  if (a.waypoints.empty()) return;
  std::string error;
  AtomicFileWriter writer;
  if (!writer.Open(a.waypoints, &error)) Fail(command, kExitBadInput, error);
  std::ostream& out = writer.stream();
  out << header << "# cell_size_m " << FormatNumber(geometry.resolution()) << "\n"
      << "waypoint,x_m,y_m,z_m\n";
  const std::vector<Point3> points = Waypoints(geometry, path);
  for (std::size_t i = 0; i < points.size(); ++i) {
    out << i << ',' << FormatNumber(points[i].x) << ',' << FormatNumber(points[i].y) << ','
        << FormatNumber(points[i].z) << '\n';
  }
  if (!writer.Commit(&error)) Fail(command, kExitBadInput, error);
}

}  // namespace riskplan::cli
