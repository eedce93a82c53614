#include "riskplan/experiments/planning_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "riskplan/maps/voxelise.h"
#include "riskplan/maps/world_file.h"

namespace riskplan::experiments {

std::vector<ParameterSpec> ModelParameterSpecs() {
  using T = ParameterSpec::Type;
  return {
      {"lambda", T::kDouble, "500", "cost of one expected failure (risk weight)"},
      {"up-cost", T::kDouble, "5", "cost per metre climbed (c_u)"},
      {"down-cost", T::kDouble, "1", "cost per metre descended (c_d)"},
      {"p-n", T::kDouble, "0.1",
       "neighbourhood risk factor p_n (6-neighbourhood, ground occupied)"},
      {"max-cell-risk", T::kDouble, "0.2", "risk ceiling: cells above it are never entered"},
      {"prior", T::kString, "reference",
       "height prior of unknown space: zero, thesis, reference, decay (planning_setup.h)"},
      {"cell-size", T::kDouble, "1", "planning cell edge in metres"},
  };
}

HeightPrior DecayingHeightPrior() {
  HeightPrior p;
  p.min_altitude_in_meters = {0.0};
  p.probability = {1.0};
  constexpr double kBand = 0.1, kTop = 100.0;
  for (int i = 0; 1.0 + i * kBand < kTop - 1e-9; ++i) {
    const double low = 1.0 + i * kBand;
    p.min_altitude_in_meters.push_back(low);
    p.probability.push_back(0.2 * std::exp(-(low + kBand / 2.0 - 1.0) / 2.9));
  }
  return p;
}

std::string PlanningModel::Describe() const {
  std::ostringstream s;
  s << "c_h " << cost.horizontal_cost_per_meter << ", c_u " << cost.up_cost_per_meter << ", c_d "
    << cost.down_cost_per_meter << ", lambda " << cost.risk_weight << ", p_n "
    << risk.neighbour_risk << " (6-neighbourhood, ground occupied), risk ceiling "
    << cost.max_cell_risk << ", " << cell_size_in_meters << " m cells";
  return s.str();
}

PlanningModel ModelFromContext(const ExperimentContext& ctx) {
  PlanningModel m;
  m.cost.horizontal_cost_per_meter = 1.0;
  m.cost.up_cost_per_meter = ctx.Double("up-cost");
  m.cost.down_cost_per_meter = ctx.Double("down-cost");
  m.cost.risk_weight = ctx.Double("lambda");
  m.cost.max_cell_risk = ctx.Double("max-cell-risk");
  m.risk.neighbour_risk = ctx.Double("p-n");
  m.risk.neighbourhood = Neighbourhood::k6;
  m.risk.ground_is_occupied = true;
  m.cell_size_in_meters = ctx.Double("cell-size");
  std::string error;
  if (ctx.String("prior") == "decay") {
    m.risk.height_prior = DecayingHeightPrior();
  } else if (!HeightPrior::FromPresetName(ctx.String("prior"), &m.risk.height_prior, &error)) {
    throw ExperimentError("--prior: " + error + " (or decay)");
  }
  if (!m.cost.IsValid(&error))
    throw ExperimentError("cost model (--lambda, --up-cost, ...): " + error);
  if (!m.risk.IsValid(&error)) throw ExperimentError("risk model (--p-n, --prior): " + error);
  if (!(m.cell_size_in_meters > 0.0) || !std::isfinite(m.cell_size_in_meters)) {
    throw ExperimentError("--cell-size must be finite and > 0");
  }
  return m;
}

std::vector<double> ParseDoubleList(const std::string& parameter, const std::string& text) {
  std::vector<double> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    std::size_t used = 0;
    double v = std::numeric_limits<double>::quiet_NaN();
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (used == 0 || used != item.size() || !std::isfinite(v)) {
      throw ExperimentError("--" + parameter + ": '" + item + "' is not a finite number (in '" +
                            text + "')");
    }
    out.push_back(v);
  }
  if (out.empty()) throw ExperimentError("--" + parameter + ": empty list");
  return out;
}

maps::World LoadWorldOrThrow(const std::string& name_or_path) {
  maps::World world;
  std::string error;
  if (!maps::LoadWorld(name_or_path, &world, &error)) throw ExperimentError("--world: " + error);
  return world;
}

VoxelGrid GroundTruthGrid(const maps::World& world, double cell_in_meters,
                          double max_altitude_in_meters) {
  const GridGeometry full = maps::WorldGrid(world, cell_in_meters);
  const int layers = std::clamp(
      static_cast<int>(
          std::floor((max_altitude_in_meters - full.origin().z) / cell_in_meters + 1e-9)),
      1, full.nz());
  const GridGeometry g(full.nx(), full.ny(), layers, cell_in_meters, full.origin());
  maps::VoxeliseOptions options;
  options.resolution_in_meters = cell_in_meters;
  return maps::VoxeliseWorldToGrid(world, g, options);
}

void ForgetBeyond(VoxelGrid* grid, const Cell& centre, double radius_in_meters) {
  if (radius_in_meters < 0.0) return;
  const GridGeometry& g = grid->geometry();
  const double r_cells = radius_in_meters / g.resolution();
  for (CellId id = 0; id < g.NumCells(); ++id) {
    const Cell c = g.CellOf(id);
    const double dx = c.x - centre.x, dy = c.y - centre.y, dz = c.z - centre.z;
    if (dx * dx + dy * dy + dz * dz > r_cells * r_cells) grid->SetUnknown(id);
  }
}

Cell VertexCell(GraphKind graph, const GridGeometry& geometry, VertexId v) {
  const CellId id = graph == GraphKind::kPose ? v / kNumHeadings : v;
  return geometry.CellOf(id);
}

std::vector<Column> PictureColumns() {
  return {{"config"}, {"kind"}, {"x_m"}, {"y_m"}, {"z_m"}, {"count"}};
}

void AddPictureObstacles(Table& table, int run, const VoxelGrid& grid) {
  const GridGeometry& g = grid.geometry();
  for (int y = 0; y < g.ny(); ++y) {
    for (int x = 0; x < g.nx(); ++x) {
      int top = -1;
      for (int z = 0; z < g.nz(); ++z) {
        if (grid.IsOccupied(g.Id(x, y, z))) top = z;
      }
      if (top < 0) continue;
      const Point3 c = g.Center(Cell{x, y, top});
      AddRunRow(
          table, run,
          {Table::Cell(std::string("map")), Table::Cell(std::string("obstacle")), Table::Cell(c.x),
           Table::Cell(c.y), Table::Cell(c.z + 0.5 * g.resolution()), Table::Cell(1)});
    }
  }
}

void AddPictureExpanded(Table& table, int run, const std::string& config, GraphKind graph,
                        const GridGeometry& geometry, const std::vector<VertexId>& expanded) {
  const std::size_t columns = static_cast<std::size_t>(geometry.nx()) * geometry.ny();
  std::vector<int> count(columns, 0), top(columns, -1);
  for (VertexId v : expanded) {
    const Cell c = VertexCell(graph, geometry, v);
    const std::size_t k = static_cast<std::size_t>(c.y) * geometry.nx() + c.x;
    ++count[k];
    top[k] = std::max(top[k], c.z);
  }
  for (std::size_t k = 0; k < columns; ++k) {
    if (count[k] == 0) continue;
    const Point3 c = geometry.Center(
        Cell{static_cast<int>(k % geometry.nx()), static_cast<int>(k / geometry.nx()), top[k]});
    AddRunRow(table, run,
              {Table::Cell(config), Table::Cell(std::string("expanded")), Table::Cell(c.x),
               Table::Cell(c.y), Table::Cell(c.z), Table::Cell(count[k])});
  }
}

void AddPicturePath(Table& table, int run, const std::string& config, const GridGeometry& geometry,
                    const std::vector<Cell>& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Point3 c = geometry.Center(path[i]);
    AddRunRow(table, run,
              {Table::Cell(config), Table::Cell(std::string("path")), Table::Cell(c.x),
               Table::Cell(c.y), Table::Cell(c.z), Table::Cell(static_cast<int>(i))});
  }
}

std::string RecordedParameter(const SummaryInput& input, const std::string& name,
                              const std::string& fallback) {
  auto it = input.parameters.find(name);
  return it == input.parameters.end() ? fallback : it->second;
}

Interval GeometricMeanInterval(const std::vector<double>& values) {
  std::vector<double> logs;
  logs.reserve(values.size());
  for (double v : values) logs.push_back(std::log(v));
  const Interval l = MeanInterval(logs);
  return {std::exp(l.estimate), std::exp(l.low), std::exp(l.high)};
}

std::string Short(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", value);
  return buf;
}

}  // namespace riskplan::experiments
