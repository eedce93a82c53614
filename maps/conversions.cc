#include "riskplan/maps/conversions.h"

#include <algorithm>

#include "riskplan/maps/internal/octree_blocks.h"
#include "riskplan/maps/risk_octree.h"

namespace riskplan::maps {

std::unique_ptr<octomap::OcTree> OcTreeFromVoxelGrid(const VoxelGrid& grid,
                                                     const SensorModelOptions& sensor,
                                                     std::string* error) {
  const GridGeometry& g = grid.geometry();
  RiskOcTreeOptions frame;
  frame.planning_grid = g;
  frame.sensor = sensor;
  if (!frame.IsValid(g.resolution(), error)) return nullptr;
  auto tree = std::make_unique<octomap::OcTree>(g.resolution());
  sensor.ApplyTo(tree.get());
  int origin[3], ratio;
  internal::GridKeyFrame(g, g.resolution(), origin, &ratio);
  const int n[3] = {g.nx(), g.ny(), g.nz()};
  const float lo_lo = octomap::logodds(sensor.clamping_min);
  const float hi_lo = octomap::logodds(sensor.clamping_max);
  auto classify = [&](const int lo[3], int size) {
    internal::BlockClass b;
    for (int a = 0; a < 3; ++a) {
      if (lo[a] + size <= origin[a] || lo[a] >= origin[a] + n[a]) return b;  // outside: unknown
    }
    if (size > 1) {
      b.content = internal::BlockContent::kMixed;
      return b;
    }
    const CellId id = g.Id(lo[0] - origin[0], lo[1] - origin[1], lo[2] - origin[2]);
    if (!grid.IsKnown(id)) return b;
    b.content = internal::BlockContent::kUniform;
    b.log_odds =
        std::clamp(octomap::logodds(static_cast<double>(grid.Occupancy(id))), lo_lo, hi_lo);
    return b;
  };
  internal::BuildOcTree(tree.get(), classify);
  return tree;
}

bool VoxelGridFromOcTree(const octomap::OcTree& tree, const GridGeometry& geometry, VoxelGrid* out,
                         std::string* error) {
  RiskOcTreeOptions frame;
  frame.planning_grid = geometry;
  if (!frame.IsValid(tree.getResolution(), error)) return false;
  int origin[3], ratio;
  internal::GridKeyFrame(geometry, tree.getResolution(), origin, &ratio);
  VoxelGrid grid(geometry);
  for (CellId id = 0; id < geometry.NumCells(); ++id) {
    const Cell c = geometry.CellOf(id);
    const int lo[3] = {origin[0] + c.x * ratio, origin[1] + c.y * ratio, origin[2] + c.z * ratio};
    const int hi[3] = {lo[0] + ratio - 1, lo[1] + ratio - 1, lo[2] + ratio - 1};
    float log_odds = 0.0f;
    if (internal::MaxLogOddsInKeyBox(tree, lo, hi, &log_odds)) {
      grid.SetKnown(id, static_cast<float>(octomap::probability(log_odds)));
    }
  }
  *out = std::move(grid);
  return true;
}

}  // namespace riskplan::maps
