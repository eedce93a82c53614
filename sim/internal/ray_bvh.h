// A bounding-volume hierarchy over the scene's triangles for closest-hit ray casts, traversed
// front to back and cut off at the closest hit found so far.
//
// It decides only which triangles a ray is tested against; the test itself is the caller's
// (CollisionScene's is Bullet's btTriangleRaycastCallback::processTriangle). Every triangle the
// closest hit could come from is offered:
// - a triangle's box is its bounds grown by kPaddingInMeters plus kEdgeTolerance times its
//   longest edge: more than the reach of the triangle test's edge tolerance (a hit may lie up to
//   1e-4 of the triangle's height outside it), with a millimetre to spare for float rounding;
// - a node is skipped only when the segment enters its box beyond the closest hit so far; every
//   possible hit point of a triangle lies a millimetre inside its box, so the entry is at least
//   1 mm / |to - from| (in fractions of the segment) ahead of the triangle's hits, far more than
//   the rounding of the triangle test's fraction (about 1e-6 of the segment).
// Bullet's quantized BVH walk tests every triangle along the whole segment instead, which costs
// several times more for rays that hit something near.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace riskplan::sim::internal {

class RayBvh {
 public:
  static constexpr float kPaddingInMeters = 1e-3f;
  static constexpr float kEdgeTolerance = 1e-3f;

  // `vertices`: x, y, z per vertex; `indices`: three vertex indices per triangle.
  void Build(const std::vector<float>& vertices, const std::vector<int>& indices);
  bool empty() const { return nodes_.empty(); }

  // Calls test(triangle_index) for every triangle the segment from + s (to - from), s in
  // [0, limit()], may hit, nearest boxes first; `limit` returns the fraction of the closest hit
  // so far (1 at the start), which prunes boxes entered beyond it.
  template <class Test, class Limit>
  void Visit(const float from[3], const float to[3], Test&& test, Limit&& limit) const;

 private:
  struct Node {
    float lo[3], hi[3];
    // Leaf: count > 0 triangles from first in order_. Inner: children first and first + 1.
    std::int32_t first = 0;
    std::int32_t count = 0;
  };
  // Entry fraction of the segment into node n's box; false when it misses the box within
  // [0, t_max].
  bool Enter(const Node& n, const float from[3], const float inv[3], const bool flat[3],
             float t_max, float* t_enter) const;
  void BuildRange(int node, int first, int count, const std::vector<float>& centroids);

  std::vector<Node> nodes_;
  std::vector<std::int32_t> order_;     // triangle indices, grouped by leaf
  std::vector<float> tri_lo_, tri_hi_;  // padded bounds per triangle, 3 floats each (build only)
};

inline bool RayBvh::Enter(const Node& n, const float from[3], const float inv[3],
                          const bool flat[3], float t_max, float* t_enter) const {
  float t0 = 0.0f, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (flat[a]) {
      // Parallel to the slab: inside it or never.
      if (from[a] < n.lo[a] || from[a] > n.hi[a]) return false;
      continue;
    }
    float ta = (n.lo[a] - from[a]) * inv[a];
    float tb = (n.hi[a] - from[a]) * inv[a];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  *t_enter = t0;
  return true;
}

template <class Test, class Limit>
void RayBvh::Visit(const float from[3], const float to[3], Test&& test, Limit&& limit) const {
  if (nodes_.empty()) return;
  float inv[3];
  bool flat[3];
  for (int a = 0; a < 3; ++a) {
    const float d = to[a] - from[a];
    flat[a] = d == 0.0f;
    inv[a] = flat[a] ? 0.0f : 1.0f / d;
  }
  struct Pending {
    std::int32_t node;
    float t_enter;
  };
  Pending stack[64];
  int top = 0;
  float t = 0.0f;
  if (!Enter(nodes_[0], from, inv, flat, limit(), &t)) return;
  stack[top++] = {0, t};
  while (top > 0) {
    const Pending p = stack[--top];
    if (p.t_enter > limit()) continue;
    const Node& n = nodes_[static_cast<std::size_t>(p.node)];
    if (n.count > 0) {
      for (std::int32_t i = n.first; i < n.first + n.count; ++i) {
        test(order_[static_cast<std::size_t>(i)]);
      }
      continue;
    }
    float ta = 0.0f, tb = 0.0f;
    const float t_max = limit();
    const bool a = Enter(nodes_[static_cast<std::size_t>(n.first)], from, inv, flat, t_max, &ta);
    const bool b =
        Enter(nodes_[static_cast<std::size_t>(n.first + 1)], from, inv, flat, t_max, &tb);
    // Push the farther child first, so the nearer one is visited first.
    if (a && b) {
      if (ta <= tb) {
        stack[top++] = {n.first + 1, tb};
        stack[top++] = {n.first, ta};
      } else {
        stack[top++] = {n.first, ta};
        stack[top++] = {n.first + 1, tb};
      }
    } else if (a) {
      stack[top++] = {n.first, ta};
    } else if (b) {
      stack[top++] = {n.first + 1, tb};
    }
  }
}

}  // namespace riskplan::sim::internal
