#include "riskplan/maps/planning_input.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>

#include "riskplan/core/io/map_file.h"
#include "riskplan/maps/conversions.h"
#include "riskplan/maps/octree_io.h"
#include "riskplan/maps/voxelise.h"
#include "riskplan/maps/world_file.h"

namespace riskplan::maps {
namespace {

// More planning cells than this is almost certainly a wrong --cell-size (and would not fit the
// 32-bit vertex ids of the pose graph anyway).
constexpr double kMaxCells = 2e8;

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool EndsWith(const std::string& s, const char* suffix) {
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The first line of `path` (at most 4 KiB of it, so a device or a huge file is not read whole),
// or false when it cannot be opened.
bool FirstLine(const std::string& path, std::string* line) {
  std::ifstream in(path);
  if (!in) return false;
  line->clear();
  char c;
  while (line->size() < 4096 && in.get(c) && c != '\n') line->push_back(c);
  return true;
}

// Cells of `cell` metres covering the tree's known voxels and `include`, on the tree's voxel grid.
bool OcTreeGrid(const octomap::OcTree& tree, const std::string& path, double cell,
                const std::vector<Point3>& include, GridGeometry* out, std::string* error) {
  const double r = tree.getResolution();
  const double ratio = std::round(cell / r);
  if (ratio < 1 || std::abs(ratio * r - cell) > 1e-9 * cell) {
    *error = "cell_size_in_meters = " + Number(cell) + " is not an integer multiple of " + path +
             "'s resolution " + Number(r) + " m";
    return false;
  }
  // The range of cell indices along each axis: the tree's bounding box (its faces lie on the
  // voxel grid, so a face on a cell boundary adds no cell), then the points' cells.
  double first[3] = {std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
  double last[3] = {-first[0], -first[1], -first[2]};
  if (tree.size() > 0) {
    double lo[3], hi[3];
    tree.getMetricMin(lo[0], lo[1], lo[2]);
    tree.getMetricMax(hi[0], hi[1], hi[2]);
    for (int a = 0; a < 3; ++a) {
      first[a] = std::floor(lo[a] / cell + 1e-9);
      last[a] = std::max(first[a], std::ceil(hi[a] / cell - 1e-9) - 1);
    }
  }
  for (const Point3& p : include) {
    const double q[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) {
      first[a] = std::min(first[a], std::floor(q[a] / cell));
      last[a] = std::max(last[a], std::floor(q[a] / cell));
    }
  }
  if (!(first[0] <= last[0])) {
    *error = path + ": the map holds no known voxel";
    return false;
  }
  int n[3];
  double origin[3];
  double cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    // Origins are multiples of `cell`, so they lie on the voxel grid.
    origin[a] = first[a] * cell;
    const double count = last[a] - first[a] + 1;
    cells *= count;
    n[a] = static_cast<int>(std::min(count, kMaxCells));
  }
  if (cells > kMaxCells) {
    *error = path + ": " + Number(cells) + " planning cells of " + Number(cell) + " m (more than " +
             Number(kMaxCells) + "); choose a larger cell size";
    return false;
  }
  *out = GridGeometry(n[0], n[1], n[2], cell, Point3{origin[0], origin[1], origin[2]});
  return true;
}

bool LoadOcTree(const std::string& path, const std::string& first_line,
                const PlanningInputOptions& options, PlanningInput* out, std::string* error) {
  std::unique_ptr<octomap::OcTree> tree = ReadOcTree(path, options.sensor, error);
  if (tree == nullptr) return false;
  const double cell =
      options.cell_size_in_meters > 0 ? options.cell_size_in_meters : tree->getResolution();
  GridGeometry geometry;
  if (!OcTreeGrid(*tree, path, cell, options.include_points, &geometry, error)) return false;
  if (!VoxelGridFromOcTree(*tree, geometry, &out->grid, error)) {
    *error = path + ": " + *error;
    return false;
  }
  out->kind = PlanningInputKind::kOcTree;
  out->description = std::string("octomap ") +
                     (StartsWith(first_line, "# Octomap OcTree binary") ? ".bt" : ".ot") + ", " +
                     Number(tree->getResolution()) + " m voxels";
  return true;
}

bool LoadWorldInput(const std::string& name, const PlanningInputOptions& options,
                    PlanningInput* out, std::string* error) {
  World world;
  if (!LoadWorld(name, &world, error)) return false;
  VoxeliseOptions vo;
  vo.resolution_in_meters = options.cell_size_in_meters > 0 ? options.cell_size_in_meters : 1.0;
  vo.sensor = options.sensor;
  if (!vo.IsValid(error)) return false;
  const GridGeometry geometry = WorldGrid(world, vo.resolution_in_meters);
  if (static_cast<double>(geometry.NumCells()) > kMaxCells) {
    *error = "world " + world.name + ": " + std::to_string(geometry.NumCells()) +
             " planning cells of " + Number(vo.resolution_in_meters) +
             " m; choose a larger cell size";
    return false;
  }
  out->grid = VoxeliseWorldToGrid(world, geometry, vo);
  out->kind = PlanningInputKind::kWorld;
  out->description = "world " + world.name;
  return true;
}

}  // namespace

bool PlanningInputOptions::IsValid(std::string* error) const {
  if (!(cell_size_in_meters >= 0.0 && std::isfinite(cell_size_in_meters))) {
    if (error) {
      *error = "cell_size_in_meters = " + Number(cell_size_in_meters) +
               " must be finite and >= 0 (0: the map's own)";
    }
    return false;
  }
  for (const Point3& p : include_points) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) {
      if (error) {
        *error = "include_points: (" + Number(p.x) + " " + Number(p.y) + " " + Number(p.z) +
                 ") is not finite";
      }
      return false;
    }
  }
  return sensor.IsValid(error);
}

bool LoadPlanningInput(const std::string& name, const PlanningInputOptions& options,
                       PlanningInput* out, std::string* error) {
  if (!options.IsValid(error)) return false;
  std::string first_line;
  const bool is_file = FirstLine(name, &first_line);
  if (is_file && StartsWith(first_line, "# Octomap OcTree")) {
    return LoadOcTree(name, first_line, options, out, error);
  }
  if (EndsWith(name, ".yaml") || EndsWith(name, ".yml") ||
      (!is_file && name.find('/') == std::string::npos && name.find('.') == std::string::npos)) {
    if (LoadWorldInput(name, options, out, error)) return true;
    if (!is_file && !EndsWith(name, ".yaml") && !EndsWith(name, ".yml")) {
      *error = name + ": no such map file; " + *error;
    }
    return false;
  }
  MapFormat format;
  if (!LoadMap(name, &out->grid, &format, error)) {
    if (is_file && error->find("not a map file") != std::string::npos) {
      *error +=
          "; OctoMap files start with '# Octomap OcTree', and a world is a .yaml file or "
          "the name of a built-in world";
    }
    return false;
  }
  if (options.cell_size_in_meters > 0) {
    *error = name + ": cell_size_in_meters = " + Number(options.cell_size_in_meters) + ": a " +
             std::string(EnumToString(format)) +
             " map's cells are the planning cells; leave the cell size at 0";
    return false;
  }
  out->kind = PlanningInputKind::kMapFile;
  out->description = std::string(EnumToString(format));
  return true;
}

}  // namespace riskplan::maps
