#include "riskplan/maps/map_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "riskplan/maps/conversions.h"

namespace riskplan::maps {

MapStatistics ComputeStatistics(const octomap::OcTree& tree, double band, double threshold) {
  MapStatistics s;
  s.resolution = tree.getResolution();
  s.occupancy_threshold = threshold;
  s.nodes = tree.size();
  s.memory_bytes = tree.memoryUsage();
  const double r = s.resolution;
  std::map<long long, AltitudeBand> bands;
  double lo[3] = {std::numeric_limits<double>::infinity(), 0, 0}, hi[3] = {0, 0, 0};
  lo[1] = lo[2] = lo[0];
  hi[0] = hi[1] = hi[2] = -lo[0];
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    ++s.leaves;
    const double size = it.getSize();
    const long long n = std::llround(size / r);  // voxels per edge
    const octomap::point3d c = it.getCoordinate();
    const double centre[3] = {c.x(), c.y(), c.z()};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], centre[a] - 0.5 * size);
      hi[a] = std::max(hi[a], centre[a] + 0.5 * size);
    }
    const bool occupied = it->getOccupancy() >= threshold;
    const double z0 = c.z() - 0.5 * size;
    for (long long j = 0; j < n; ++j) {
      const long long k = static_cast<long long>(std::floor((z0 + (j + 0.5) * r) / band));
      AltitudeBand& b = bands[k];
      b.known_voxels += n * n;
      if (occupied) b.occupied_voxels += n * n;
    }
    s.known_voxels += n * n * n;
    if (occupied) s.occupied_voxels += n * n * n;
  }
  if (s.leaves > 0) s.known_bounds = {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
  if (!bands.empty()) {
    for (long long k = bands.begin()->first; k <= bands.rbegin()->first; ++k) {
      AltitudeBand b = bands.count(k) ? bands[k] : AltitudeBand{};
      b.min_z = k * band;
      b.max_z = (k + 1) * band;
      s.bands.push_back(b);
    }
  }
  return s;
}

std::string MapStatistics::Report() const {
  std::ostringstream o;
  o << "resolution " << resolution << " m, " << nodes << " nodes, " << leaves << " leaves, "
    << memory_bytes / 1024 << " KiB\n";
  if (leaves == 0) {
    o << "no known voxels\n";
    return o.str();
  }
  const Bounds& b = known_bounds;
  o << "known box [" << b.min.x << ", " << b.max.x << "] x [" << b.min.y << ", " << b.max.y
    << "] x [" << b.min.z << ", " << b.max.z << "] m (" << b.max.x - b.min.x << " x "
    << b.max.y - b.min.y << " x " << b.max.z - b.min.z << " m)\n";
  o << "known voxels " << known_voxels << ", occupied (p >= " << occupancy_threshold << ") "
    << occupied_voxels << "\n";
  o << "altitude band (m)   known voxels   occupied   occupied fraction (empirical p_prior)\n";
  for (const AltitudeBand& a : bands) {
    char line[160];
    std::snprintf(line, sizeof line, "[%6.2f, %6.2f)  %13lld  %9lld   %.4f\n", a.min_z, a.max_z,
                  static_cast<long long>(a.known_voxels), static_cast<long long>(a.occupied_voxels),
                  a.OccupiedFraction());
    o << line;
  }
  return o.str();
}

HeightPrior MapStatistics::EmpiricalHeightPrior() const {
  HeightPrior p;
  p.min_altitude_in_meters.clear();
  p.probability.clear();
  for (const AltitudeBand& b : bands) {
    if (b.known_voxels == 0) continue;
    p.min_altitude_in_meters.push_back(b.min_z);
    p.probability.push_back(b.OccupiedFraction());
  }
  if (p.probability.empty()) return HeightPrior::Zero();
  return p;
}

bool ComputeProjections(const octomap::OcTree& tree, double cell, double threshold,
                        MapProjections* out, std::string* error) {
  const MapStatistics s = ComputeStatistics(tree, 1e9, threshold);
  if (s.leaves == 0) {
    if (error) *error = "the map has no known voxels";
    return false;
  }
  const double r = tree.getResolution();
  const long long m = std::llround(cell / r);
  if (!(cell > 0.0) || m < 1 || std::abs(m * r - cell) > 1e-6 * cell) {
    if (error) {
      std::ostringstream msg;
      msg << "render cell " << cell << " m is not a multiple of the map resolution " << r << " m";
      *error = msg.str();
    }
    return false;
  }
  const Bounds& b = s.known_bounds;
  auto count = [&](double lo, double hi) {
    return std::max(1, static_cast<int>(std::ceil((hi - lo) / cell - 1e-9)));
  };
  const GridGeometry g(count(b.min.x, b.max.x), count(b.min.y, b.max.y), count(b.min.z, b.max.z),
                       cell, b.min);
  VoxelGrid grid;
  if (!VoxelGridFromOcTree(tree, g, &grid, error)) return false;
  MapProjections p;
  p.grid = g;
  const std::size_t columns = static_cast<std::size_t>(g.nx()) * g.ny();
  const std::size_t rows = static_cast<std::size_t>(g.nx()) * g.nz();
  p.top_height.assign(columns, std::numeric_limits<float>::quiet_NaN());
  p.top_known_fraction.assign(columns, 0.0f);
  p.side_occupied_fraction.assign(rows, 0.0f);
  p.side_known_fraction.assign(rows, 0.0f);
  for (int z = 0; z < g.nz(); ++z)
    for (int y = 0; y < g.ny(); ++y)
      for (int x = 0; x < g.nx(); ++x) {
        const CellId id = g.Id(x, y, z);
        if (!grid.IsKnown(id)) continue;
        const std::size_t col = static_cast<std::size_t>(x + g.nx() * y);
        const std::size_t row = static_cast<std::size_t>(x + g.nx() * z);
        p.top_known_fraction[col] += 1.0f / g.nz();
        p.side_known_fraction[row] += 1.0f / g.ny();
        if (grid.Occupancy(id) >= threshold) {
          p.top_height[col] = static_cast<float>(g.origin().z + (z + 1) * cell);
          p.side_occupied_fraction[row] += 1.0f / g.ny();
        }
      }
  *out = std::move(p);
  return true;
}

}  // namespace riskplan::maps
