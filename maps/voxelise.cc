#include "riskplan/maps/voxelise.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "riskplan/core/memory_budget.h"
#include "riskplan/maps/internal/octree_blocks.h"

namespace riskplan::maps {
namespace {

constexpr double kEpsilon = 1e-6;  // m: overlaps shallower than this do not occupy a voxel

struct Solids {
  bool overlaps = false;
  bool contains = false;
};

// Whether any solid of `w` overlaps / contains the block.
Solids TestSolids(const World& w, const Bounds& block) {
  Solids s;
  auto add = [&](const BlockTest& t) {
    s.overlaps = s.overlaps || t.overlaps;
    s.contains = s.contains || t.contains;
  };
  add(TestBlock(w.ground, block, kEpsilon));
  for (const Box& b : w.boxes) {
    if (s.contains) break;
    add(TestBlock(b, block, kEpsilon));
  }
  for (const Cylinder& c : w.cylinders) {
    if (s.contains) break;
    add(TestBlock(c, block, kEpsilon));
  }
  return s;
}

// First and last index k with min <= (k + 0.5) r < max: the cells whose centre is inside.
void CentreRange(double min, double max, double r, long long* first, long long* last) {
  *first = static_cast<long long>(std::ceil(min / r - 0.5));
  *last = static_cast<long long>(std::ceil(max / r - 0.5)) - 1;
}

}  // namespace

bool VoxeliseOptions::IsValid(std::string* error) const {
  if (!(resolution_in_meters > 0.0 && std::isfinite(resolution_in_meters))) {
    if (error) {
      std::ostringstream m;
      m << "resolution_in_meters = " << resolution_in_meters << " must be finite and > 0";
      *error = m.str();
    }
    return false;
  }
  return sensor.IsValid(error);
}

std::unique_ptr<octomap::OcTree> VoxeliseWorld(const World& world, const VoxeliseOptions& options,
                                               std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  const double r = options.resolution_in_meters;
  long long first[3], last[3];
  const double lo[3] = {world.bounds.min.x, world.bounds.min.y, world.bounds.min.z};
  const double hi[3] = {world.bounds.max.x, world.bounds.max.y, world.bounds.max.z};
  for (int a = 0; a < 3; ++a) {
    CentreRange(lo[a], hi[a], r, &first[a], &last[a]);
    if (last[a] < first[a]) {
      if (error) {
        std::ostringstream m;
        m << world.source << ": resolution_in_meters = " << r << " leaves no voxel centre inside "
          << "the bounds' "
          << "xyz"[a] << " extent of " << hi[a] - lo[a] << " m";
        *error = m.str();
      }
      return nullptr;
    }
    if (first[a] + internal::kKeyOffset < 0 ||
        last[a] + internal::kKeyOffset >= internal::kNumKeys) {
      if (error)
        *error = world.source + ": the bounds reach beyond the octree's extent at this resolution";
      return nullptr;
    }
  }
  // The tree's size is set by the bounds' faces: blocks cut by a face are split down to the
  // face's alignment (the lowest set bit of its key), so a face of A voxels^2 aligned to g voxels
  // holds about A / g^2 nodes. Checked against the memory budget before anything is allocated
  // (an 8 km x 8 km world of 0.25 m voxels would need several GiB).
  double nodes = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double other = static_cast<double>(last[(a + 1) % 3] - first[(a + 1) % 3] + 1) *
                         static_cast<double>(last[(a + 2) % 3] - first[(a + 2) % 3] + 1);
    for (const long long key :
         {first[a] + internal::kKeyOffset, last[a] + 1 + internal::kKeyOffset}) {
      const double g = key == 0 ? internal::kNumKeys : static_cast<double>(key & -key);
      nodes += std::max(1.0, other / (g * g));
    }
  }
  std::ostringstream what;
  what << world.source << ": bounds " << hi[0] - lo[0] << " x " << hi[1] - lo[1] << " x "
       << hi[2] - lo[2] << " m at " << r << " m voxels (about " << nodes << " octree nodes)";
  // An OctoMap node: 16 bytes, plus its share of its parent's 8-pointer child array (64 bytes).
  if (const std::string over = CheckMemoryBudget(nodes * 80.0, what.str()); !over.empty()) {
    if (error) *error = over;
    return nullptr;
  }
  auto tree = std::make_unique<octomap::OcTree>(r);
  options.sensor.ApplyTo(tree.get());
  const float free_lo = octomap::logodds(options.sensor.clamping_min);
  const float occupied_lo = octomap::logodds(options.sensor.clamping_max);
  auto classify = [&](const int key[3], int size) {
    internal::BlockClass b;
    bool partial = false;
    for (int a = 0; a < 3; ++a) {
      const long long k0 = key[a] - internal::kKeyOffset, k1 = k0 + size - 1;
      if (k1 < first[a] || k0 > last[a]) return b;  // no voxel centre inside the bounds
      partial = partial || k0 < first[a] || k1 > last[a];
    }
    if (partial) {
      b.content = internal::BlockContent::kMixed;
      return b;
    }
    const Bounds block{
        {(key[0] - internal::kKeyOffset) * r, (key[1] - internal::kKeyOffset) * r,
         (key[2] - internal::kKeyOffset) * r},
        {(key[0] + size - internal::kKeyOffset) * r, (key[1] + size - internal::kKeyOffset) * r,
         (key[2] + size - internal::kKeyOffset) * r}};
    const Solids s = TestSolids(world, block);
    if (s.contains || (s.overlaps && size == 1)) {
      b.content = internal::BlockContent::kUniform;
      b.log_odds = occupied_lo;
    } else if (!s.overlaps) {
      b.content = internal::BlockContent::kUniform;
      b.log_odds = free_lo;
    } else {
      b.content = internal::BlockContent::kMixed;
    }
    return b;
  };
  internal::BuildOcTree(tree.get(), classify);
  return tree;
}

GridGeometry WorldGrid(const World& world, double r) {
  const Bounds& b = world.bounds;
  const Point3 origin{std::floor(b.min.x / r + 1e-9) * r, std::floor(b.min.y / r + 1e-9) * r,
                      std::floor(b.min.z / r + 1e-9) * r};
  auto count = [&](double lo, double hi) {
    return std::max(1, static_cast<int>(std::ceil((hi - lo) / r - 1e-9)));
  };
  return GridGeometry(count(origin.x, b.max.x), count(origin.y, b.max.y), count(origin.z, b.max.z),
                      r, origin);
}

VoxelGrid VoxeliseWorldToGrid(const World& world, const GridGeometry& g,
                              const VoxeliseOptions& options) {
  VoxelGrid grid(g);
  const double r = g.resolution();
  for (CellId id = 0; id < g.NumCells(); ++id) {
    const Cell c = g.CellOf(id);
    const Point3 centre = g.Center(c);
    if (!(centre.x >= world.bounds.min.x && centre.x < world.bounds.max.x &&
          centre.y >= world.bounds.min.y && centre.y < world.bounds.max.y &&
          centre.z >= world.bounds.min.z && centre.z < world.bounds.max.z)) {
      continue;
    }
    const Bounds block{{centre.x - 0.5 * r, centre.y - 0.5 * r, centre.z - 0.5 * r},
                       {centre.x + 0.5 * r, centre.y + 0.5 * r, centre.z + 0.5 * r}};
    const bool occupied = TestSolids(world, block).overlaps;
    grid.SetKnown(id, static_cast<float>(occupied ? options.sensor.clamping_max
                                                  : options.sensor.clamping_min));
  }
  return grid;
}

}  // namespace riskplan::maps
