#include "maps/risk_octree.h"

#include "maps/internal/octree_blocks.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

namespace riskplan::maps {
namespace {

using internal::kKeyOffset;
using internal::kNumKeys;

// True, with *n, when x = n * unit to within a relative 1e-6.
bool IntegerMultiple(double x, double unit, long long* n) {
  const double q = x / unit;
  const double r = std::round(q);
  if (!(std::abs(q - r) <= 1e-6 * std::max(1.0, std::abs(q)))) return false;
  *n = static_cast<long long>(r);
  return true;
}

}  // namespace

bool RiskOcTreeOptions::IsValid(double octomap_resolution, std::string* error) const {
  std::ostringstream msg;
  const GridGeometry& g = planning_grid;
  long long ratio = 0, ox = 0, oy = 0, oz = 0;
  if (!(octomap_resolution > 0.0 && std::isfinite(octomap_resolution))) {
    msg << "octomap resolution = " << octomap_resolution << " m must be finite and > 0";
  } else if (g.nx() <= 0 || g.ny() <= 0 || g.nz() <= 0) {
    msg << "planning_grid has " << g.nx() << " x " << g.ny() << " x " << g.nz()
        << " cells; need at least one on each axis";
  } else if (!IntegerMultiple(g.resolution(), octomap_resolution, &ratio) || ratio < 1) {
    msg << "planning_grid.resolution = " << g.resolution()
        << " m is not an integer multiple of the octomap resolution " << octomap_resolution
        << " m";
  } else if (!IntegerMultiple(g.origin().x, octomap_resolution, &ox) ||
             !IntegerMultiple(g.origin().y, octomap_resolution, &oy) ||
             !IntegerMultiple(g.origin().z, octomap_resolution, &oz)) {
    msg << "planning_grid.origin = (" << g.origin().x << ", " << g.origin().y << ", "
        << g.origin().z << ") m is not on the octomap voxel grid of " << octomap_resolution
        << " m";
  } else {
    const long long lo[3] = {ox, oy, oz};
    const long long n[3] = {g.nx(), g.ny(), g.nz()};
    for (int i = 0; i < 3; ++i) {
      if (lo[i] + kKeyOffset < 0 || lo[i] + kKeyOffset + n[i] * ratio > kNumKeys) {
        msg << "planning_grid axis " << "xyz"[i] << " reaches beyond the octree's extent of +-"
            << kKeyOffset * octomap_resolution << " m";
        break;
      }
    }
  }
  if (msg.str().empty() && !risk.IsValid(error)) return false;
  if (msg.str().empty() && !sensor.IsValid(error)) return false;
  if (msg.str().empty()) return true;
  if (error) *error = msg.str();
  return false;
}

bool Scan::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z)) {
    msg << "scan origin is not finite";
  } else if (!no_return_directions.empty() && !(max_range_in_meters > 0.0)) {
    msg << "max_range_in_meters = " << max_range_in_meters
        << " must be > 0 when the scan has rays without a return";
  }
  if (msg.str().empty()) return true;
  if (error) *error = msg.str();
  return false;
}

RiskOcTree::RiskOcTree(double octomap_resolution, const RiskOcTreeOptions& options)
    : octomap::OcTree(octomap_resolution), options_(options) {
  Init();
}

RiskOcTree::RiskOcTree(const octomap::OcTree& source, const RiskOcTreeOptions& options)
    : octomap::OcTree(source), options_(options) {
  Init();
  all_dirty_ = true;
  Finalize();
}

std::unique_ptr<RiskOcTree> RiskOcTree::Create(double octomap_resolution,
                                               const RiskOcTreeOptions& options,
                                               std::string* error) {
  if (!options.IsValid(octomap_resolution, error)) return nullptr;
  return std::make_unique<RiskOcTree>(octomap_resolution, options);
}

std::unique_ptr<RiskOcTree> RiskOcTree::Create(const octomap::OcTree& source,
                                               const RiskOcTreeOptions& options,
                                               std::string* error) {
  if (!options.IsValid(source.getResolution(), error)) return nullptr;
  return std::make_unique<RiskOcTree>(source, options);
}

void RiskOcTree::Init() {
  assert(options_.IsValid(getResolution(), nullptr));
  options_.sensor.ApplyTo(this);
  const GridGeometry& g = options_.planning_grid;
  const double res = getResolution();
  internal::GridKeyFrame(g, res, origin_key_, &ratio_);
  layer_ = DenseRiskMap(VoxelGrid(g), options_.risk);
  offsets_ = NeighbourhoodOffsets(options_.risk, g.resolution());
  dirty_flag_.assign(static_cast<std::size_t>(g.NumCells()), 0);
  dirty_.clear();
}

octomap::OcTreeKey RiskOcTree::CellKey(const Cell& c) const {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(origin_key_[0] + c.x * ratio_),
                            static_cast<octomap::key_type>(origin_key_[1] + c.y * ratio_),
                            static_cast<octomap::key_type>(origin_key_[2] + c.z * ratio_));
}

void RiskOcTree::MarkKeyBox(const int lo[3], const int hi[3]) {
  if (all_dirty_) return;
  const GridGeometry& g = geometry();
  const int n[3] = {g.nx(), g.ny(), g.nz()};
  int clo[3], chi[3];
  for (int i = 0; i < 3; ++i) {
    const int a = lo[i] - origin_key_[i], b = hi[i] - origin_key_[i];
    if (b < 0 || a >= n[i] * ratio_) return;  // outside the planning grid: no cell depends on it
    clo[i] = std::max(a, 0) / ratio_;
    chi[i] = std::min(b / ratio_, n[i] - 1);
  }
  for (int z = clo[2]; z <= chi[2]; ++z)
    for (int y = clo[1]; y <= chi[1]; ++y)
      for (int x = clo[0]; x <= chi[0]; ++x) {
        const CellId id = g.Id(x, y, z);
        std::uint8_t& flag = dirty_flag_[static_cast<std::size_t>(id)];
        if (!flag) {
          flag = 1;
          dirty_.push_back(id);
        }
      }
}

octomap::OcTreeNode* RiskOcTree::updateNode(const octomap::OcTreeKey& key, float log_odds_update,
                                            bool lazy_eval) {
  MarkKey(key);
  lazy_pending_ = lazy_pending_ || lazy_eval;
  return octomap::OcTree::updateNode(key, log_odds_update, lazy_eval);
}

octomap::OcTreeNode* RiskOcTree::setNodeValue(const octomap::OcTreeKey& key, float log_odds_value,
                                              bool lazy_eval) {
  MarkKey(key);
  lazy_pending_ = lazy_pending_ || lazy_eval;
  return octomap::OcTree::setNodeValue(key, log_odds_value, lazy_eval);
}

void RiskOcTree::toMaxLikelihood() {
  all_dirty_ = true;
  octomap::OcTree::toMaxLikelihood();
}

void RiskOcTree::clear() {
  all_dirty_ = true;
  octomap::OcTree::clear();
}

void RiskOcTree::InsertScan(const Scan& scan) {
  assert(scan.IsValid(nullptr));
  octomap::Pointcloud cloud;
  cloud.reserve(scan.hits.size() + scan.no_return_directions.size());
  auto finite = [](const Point3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  for (const Point3& p : scan.hits) {
    if (finite(p)) cloud.push_back(static_cast<float>(p.x), static_cast<float>(p.y),
                                   static_cast<float>(p.z));
  }
  // OctoMap inserts a ray whose endpoint is at most max_range away as a hit, and truncates longer
  // ones to free rays of length max_range: put no-return endpoints safely beyond it.
  const double beyond = scan.max_range_in_meters * 1.01 + 2.0 * getResolution();
  for (const Point3& d : scan.no_return_directions) {
    const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (!finite(d) || !(n > 0.0)) continue;
    const double s = beyond / n;
    cloud.push_back(static_cast<float>(scan.origin.x + s * d.x),
                    static_cast<float>(scan.origin.y + s * d.y),
                    static_cast<float>(scan.origin.z + s * d.z));
  }
  insertPointCloud(cloud,
                   octomap::point3d(static_cast<float>(scan.origin.x),
                                    static_cast<float>(scan.origin.y),
                                    static_cast<float>(scan.origin.z)),
                   scan.max_range_in_meters);
}

bool RiskOcTree::ComputeCellOccupancy(CellId id, float* occupancy) const {
  const octomap::OcTreeKey k = CellKey(geometry().CellOf(id));
  const int lo[3] = {k[0], k[1], k[2]};
  const int hi[3] = {lo[0] + ratio_ - 1, lo[1] + ratio_ - 1, lo[2] + ratio_ - 1};
  float max_log_odds = 0.0f;
  if (!internal::MaxLogOddsInKeyBox(*this, lo, hi, &max_log_odds)) return false;
  *occupancy = static_cast<float>(octomap::probability(max_log_odds));
  return true;
}

float RiskOcTree::ComputeRisk(CellId id) const {
  // The formula of planners/risk_model.h, term for term in DenseRiskMap::ComputeRisk's order, so
  // that the result is bit-identical to the cached value after Finalize.
  const GridGeometry& g = geometry();
  const Cell c = g.CellOf(id);
  float occ = 0.0f;
  double r = ComputeCellOccupancy(id, &occ) ? occ : PriorRisk(c.z);
  if (options_.risk.neighbour_risk > 0.0) {
    double sum = 0.0;
    for (const Cell& d : offsets_) {
      const Cell n{c.x + d.x, c.y + d.y, c.z + d.z};
      if (n.z < 0 && options_.risk.ground_is_occupied && n.x >= 0 && n.y >= 0 && n.x < g.nx() &&
          n.y < g.ny()) {
        sum += 1.0;
      } else if (g.Contains(n)) {
        float o = 0.0f;
        if (ComputeCellOccupancy(g.Id(n), &o)) sum += o;
      }
    }
    r += options_.risk.neighbour_risk * sum;
  }
  return static_cast<float>(r);
}

std::vector<CellId> RiskOcTree::Finalize() {
  if (lazy_pending_) {
    updateInnerOccupancy();  // inner nodes must hold the maximum of their children
    lazy_pending_ = false;
  }
  const VoxelGrid& grid = layer_.grid();
  auto refresh = [&](CellId id) {
    float occ = 0.0f;
    const bool known = ComputeCellOccupancy(id, &occ);
    if (known) {
      if (!grid.IsKnown(id) || grid.Occupancy(id) != occ) layer_.SetKnown(id, occ);
    } else if (grid.IsKnown(id)) {
      layer_.SetUnknown(id);
    }
  };
  if (all_dirty_) {
    for (CellId id = 0; id < geometry().NumCells(); ++id) refresh(id);
  } else {
    for (CellId id : dirty_) refresh(id);
  }
  for (CellId id : dirty_) dirty_flag_[static_cast<std::size_t>(id)] = 0;
  dirty_.clear();
  all_dirty_ = false;
  return layer_.Finalize();
}

}  // namespace riskplan::maps
