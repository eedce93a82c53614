#include "riskplan/sim/internal/ray_bvh.h"

#include <algorithm>
#include <cmath>

namespace riskplan::sim::internal {
namespace {

constexpr int kLeafSize = 1;  // below this many triangles a node is a leaf

}  // namespace

void RayBvh::Build(const std::vector<float>& vertices, const std::vector<int>& indices) {
  nodes_.clear();
  order_.clear();
  const int n = static_cast<int>(indices.size() / 3);
  if (n == 0) return;
  tri_lo_.assign(3 * static_cast<std::size_t>(n), 0.0f);
  tri_hi_.assign(3 * static_cast<std::size_t>(n), 0.0f);
  std::vector<float> centroids(3 * static_cast<std::size_t>(n), 0.0f);
  for (int t = 0; t < n; ++t) {
    float longest = 0.0f;
    for (int k = 0; k < 3; ++k) {
      const float* p = &vertices[3 * static_cast<std::size_t>(indices[3 * t + k])];
      const float* q = &vertices[3 * static_cast<std::size_t>(indices[3 * t + (k + 1) % 3])];
      const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
      longest = std::max(longest, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    const float pad = kPaddingInMeters + kEdgeTolerance * longest;
    for (int a = 0; a < 3; ++a) {
      float lo = vertices[3 * static_cast<std::size_t>(indices[3 * t]) + a], hi = lo, sum = 0.0f;
      for (int k = 0; k < 3; ++k) {
        const float v = vertices[3 * static_cast<std::size_t>(indices[3 * t + k]) + a];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
      }
      tri_lo_[3 * t + a] = lo - pad;
      tri_hi_[3 * t + a] = hi + pad;
      centroids[3 * t + a] = sum / 3.0f;
    }
    order_.push_back(t);
  }
  nodes_.reserve(2 * static_cast<std::size_t>(n));
  nodes_.emplace_back();
  BuildRange(0, 0, n, centroids);
  tri_lo_.clear();
  tri_hi_.clear();
}

void RayBvh::BuildRange(int node, int first, int count, const std::vector<float>& centroids) {
  Node box;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = tri_lo_[3 * static_cast<std::size_t>(order_[first]) + a];
    box.hi[a] = tri_hi_[3 * static_cast<std::size_t>(order_[first]) + a];
  }
  for (int i = first; i < first + count; ++i) {
    const std::size_t t = static_cast<std::size_t>(order_[static_cast<std::size_t>(i)]);
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = std::min(box.lo[a], tri_lo_[3 * t + a]);
      box.hi[a] = std::max(box.hi[a], tri_hi_[3 * t + a]);
    }
  }
  if (count <= kLeafSize) {
    box.first = first;
    box.count = count;
    nodes_[static_cast<std::size_t>(node)] = box;
    return;
  }
  // The split of the centroid order along one axis with the least surface area heuristic cost
  // (the expected number of triangles a ray through the box tests).
  auto area = [](const float lo[3], const float hi[3]) {
    const float x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
    return x * y + y * z + z * x;
  };
  int best_axis = -1, best_half = 0;
  float best_cost = static_cast<float>(count) * area(box.lo, box.hi);
  std::vector<std::int32_t> sorted(order_.begin() + first, order_.begin() + first + count);
  std::vector<float> right_area(static_cast<std::size_t>(count));
  for (int axis = 0; axis < 3; ++axis) {
    std::sort(sorted.begin(), sorted.end(), [&](std::int32_t x, std::int32_t y) {
      const float cx = centroids[3 * static_cast<std::size_t>(x) + axis];
      const float cy = centroids[3 * static_cast<std::size_t>(y) + axis];
      return cx < cy || (cx == cy && x < y);
    });
    float lo[3], hi[3];
    for (int i = count - 1; i >= 1; --i) {
      const std::size_t t = static_cast<std::size_t>(sorted[static_cast<std::size_t>(i)]);
      for (int a = 0; a < 3; ++a) {
        lo[a] = i == count - 1 ? tri_lo_[3 * t + a] : std::min(lo[a], tri_lo_[3 * t + a]);
        hi[a] = i == count - 1 ? tri_hi_[3 * t + a] : std::max(hi[a], tri_hi_[3 * t + a]);
      }
      right_area[static_cast<std::size_t>(i)] = area(lo, hi);
    }
    for (int i = 0; i < count - 1; ++i) {
      const std::size_t t = static_cast<std::size_t>(sorted[static_cast<std::size_t>(i)]);
      for (int a = 0; a < 3; ++a) {
        lo[a] = i == 0 ? tri_lo_[3 * t + a] : std::min(lo[a], tri_lo_[3 * t + a]);
        hi[a] = i == 0 ? tri_hi_[3 * t + a] : std::max(hi[a], tri_hi_[3 * t + a]);
      }
      const float cost =
          static_cast<float>(i + 1) * area(lo, hi) +
          static_cast<float>(count - i - 1) * right_area[static_cast<std::size_t>(i + 1)];
      if (cost < best_cost) {
        best_cost = cost;
        best_axis = axis;
        best_half = i + 1;
      }
    }
  }
  if (best_axis < 0) {  // no split pays: one leaf
    box.first = first;
    box.count = count;
    nodes_[static_cast<std::size_t>(node)] = box;
    return;
  }
  std::sort(order_.begin() + first, order_.begin() + first + count,
            [&](std::int32_t x, std::int32_t y) {
              const float cx = centroids[3 * static_cast<std::size_t>(x) + best_axis];
              const float cy = centroids[3 * static_cast<std::size_t>(y) + best_axis];
              return cx < cy || (cx == cy && x < y);
            });
  const int half = best_half;
  const int children = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  box.first = children;
  box.count = 0;
  nodes_[static_cast<std::size_t>(node)] = box;
  BuildRange(children, first, half, centroids);
  BuildRange(children + 1, first + half, count - half, centroids);
}

}  // namespace riskplan::sim::internal
