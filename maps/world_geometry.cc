// Distances, ray casts and block tests of the world's primitives.
#include <algorithm>
#include <cmath>
#include <limits>

#include "riskplan/maps/world.h"

namespace riskplan::maps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// p in the box's frame (origin at the centre, axes rotated by yaw).
Point3 ToBoxFrame(const Box& b, const Point3& p) {
  const double c = std::cos(b.yaw_in_radians), s = std::sin(b.yaw_in_radians);
  const double dx = p.x - b.center.x, dy = p.y - b.center.y;
  return {c * dx + s * dy, -s * dx + c * dy, p.z - b.center.z};
}

double BoxDistance(const Box& b, const Point3& p) {
  const Point3 q = ToBoxFrame(b, p);
  const double dx = std::abs(q.x) - 0.5 * b.size.x, dy = std::abs(q.y) - 0.5 * b.size.y,
               dz = std::abs(q.z) - 0.5 * b.size.z;
  const double ox = std::max(dx, 0.0), oy = std::max(dy, 0.0), oz = std::max(dz, 0.0);
  return std::sqrt(ox * ox + oy * oy + oz * oz) + std::min(std::max({dx, dy, dz}), 0.0);
}

double CylinderDistance(const Cylinder& c, const Point3& p) {
  const double dr = std::hypot(p.x - c.center.x, p.y - c.center.y) - c.radius;
  const double dz = std::abs(p.z - c.center.z) - 0.5 * c.height;
  const double or_ = std::max(dr, 0.0), oz = std::max(dz, 0.0);
  return std::sqrt(or_ * or_ + oz * oz) + std::min(std::max(dr, dz), 0.0);
}

// Slab test in one axis: narrows [t0, t1] to where o + t d is within [lo, hi].
bool Slab(double o, double d, double lo, double hi, double* t0, double* t1) {
  if (std::abs(d) < 1e-300) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::max(*t0, a);
  *t1 = std::min(*t1, b);
  return *t0 <= *t1;
}

double RayBox(const Box& b, const Point3& o, const Point3& d) {
  const Point3 q = ToBoxFrame(b, o);
  const double c = std::cos(b.yaw_in_radians), s = std::sin(b.yaw_in_radians);
  const Point3 e{c * d.x + s * d.y, -s * d.x + c * d.y, d.z};
  double t0 = 0.0, t1 = kInf;
  if (!Slab(q.x, e.x, -0.5 * b.size.x, 0.5 * b.size.x, &t0, &t1) ||
      !Slab(q.y, e.y, -0.5 * b.size.y, 0.5 * b.size.y, &t0, &t1) ||
      !Slab(q.z, e.z, -0.5 * b.size.z, 0.5 * b.size.z, &t0, &t1)) {
    return kInf;
  }
  return t0;
}

double RayCylinder(const Cylinder& c, const Point3& o, const Point3& d) {
  double t0 = 0.0, t1 = kInf;
  if (!Slab(o.z, d.z, c.center.z - 0.5 * c.height, c.center.z + 0.5 * c.height, &t0, &t1)) {
    return kInf;
  }
  // |(o - c) + t d|^2 <= r^2 in the plane.
  const double px = o.x - c.center.x, py = o.y - c.center.y;
  const double a = d.x * d.x + d.y * d.y, bb = 2.0 * (px * d.x + py * d.y),
               cc = px * px + py * py - c.radius * c.radius;
  if (a < 1e-300) {
    if (cc > 0.0) return kInf;
  } else {
    const double disc = bb * bb - 4.0 * a * cc;
    if (disc < 0.0) return kInf;
    const double sq = std::sqrt(disc);
    t0 = std::max(t0, (-bb - sq) / (2.0 * a));
    t1 = std::min(t1, (-bb + sq) / (2.0 * a));
  }
  return t0 <= t1 ? t0 : kInf;
}

// Overlap depth of intervals [a0, a1] and [b0, b1] (negative when apart).
double Overlap(double a0, double a1, double b0, double b1) {
  return std::min(a1, b1) - std::max(a0, b0);
}

}  // namespace

double World::SignedDistance(const Point3& p) const {
  double d = kInf;
  if (ground.present) d = p.z - ground.height_in_meters;
  for (const Box& b : boxes) d = std::min(d, BoxDistance(b, p));
  for (const Cylinder& c : cylinders) d = std::min(d, CylinderDistance(c, p));
  return d;
}

bool World::Raycast(const Point3& o, const Point3& d, double max_range, double* distance) const {
  double best = kInf;
  if (ground.present) {
    if (o.z <= ground.height_in_meters) {
      best = 0.0;
    } else if (d.z < 0.0) {
      best = (ground.height_in_meters - o.z) / d.z;
    }
  }
  for (const Box& b : boxes) best = std::min(best, RayBox(b, o, d));
  for (const Cylinder& c : cylinders) best = std::min(best, RayCylinder(c, o, d));
  if (!(best <= max_range)) return false;
  *distance = best;
  return true;
}

Bounds BoundingBox(const Box& b) {
  const double c = std::abs(std::cos(b.yaw_in_radians)), s = std::abs(std::sin(b.yaw_in_radians));
  const double hx = 0.5 * (c * b.size.x + s * b.size.y), hy = 0.5 * (s * b.size.x + c * b.size.y);
  const double hz = 0.5 * b.size.z;
  return {{b.center.x - hx, b.center.y - hy, b.center.z - hz},
          {b.center.x + hx, b.center.y + hy, b.center.z + hz}};
}

Bounds BoundingBox(const Cylinder& c) {
  return {{c.center.x - c.radius, c.center.y - c.radius, c.center.z - 0.5 * c.height},
          {c.center.x + c.radius, c.center.y + c.radius, c.center.z + 0.5 * c.height}};
}

BlockTest TestBlock(const Box& b, const Bounds& k, double eps) {
  BlockTest t;
  const double z0 = b.center.z - 0.5 * b.size.z, z1 = b.center.z + 0.5 * b.size.z;
  if (Overlap(z0, z1, k.min.z, k.max.z) <= eps) return t;
  // 2-D separating axes: the world's x and y, the box's u and v.
  const double c = std::cos(b.yaw_in_radians), s = std::sin(b.yaw_in_radians);
  const double hx = 0.5 * b.size.x, hy = 0.5 * b.size.y;
  const Bounds bb = BoundingBox(b);
  if (Overlap(bb.min.x, bb.max.x, k.min.x, k.max.x) <= eps ||
      Overlap(bb.min.y, bb.max.y, k.min.y, k.max.y) <= eps) {
    return t;
  }
  const double corners[4][2] = {
      {k.min.x, k.min.y}, {k.max.x, k.min.y}, {k.min.x, k.max.y}, {k.max.x, k.max.y}};
  double umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf;
  bool all_inside = true;
  for (const auto& p : corners) {
    const double dx = p[0] - b.center.x, dy = p[1] - b.center.y;
    const double u = c * dx + s * dy, v = -s * dx + c * dy;
    umin = std::min(umin, u), umax = std::max(umax, u);
    vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    all_inside = all_inside && std::abs(u) <= hx && std::abs(v) <= hy;
  }
  if (Overlap(-hx, hx, umin, umax) <= eps || Overlap(-hy, hy, vmin, vmax) <= eps) return t;
  t.overlaps = true;
  t.contains = all_inside && k.min.z >= z0 && k.max.z <= z1;
  return t;
}

BlockTest TestBlock(const Cylinder& cy, const Bounds& k, double eps) {
  BlockTest t;
  const double z0 = cy.center.z - 0.5 * cy.height, z1 = cy.center.z + 0.5 * cy.height;
  if (Overlap(z0, z1, k.min.z, k.max.z) <= eps) return t;
  // The disc meets the rectangle's interior iff the rectangle's closest point is within r.
  const double qx = std::clamp(cy.center.x, k.min.x, k.max.x);
  const double qy = std::clamp(cy.center.y, k.min.y, k.max.y);
  if (!(std::hypot(qx - cy.center.x, qy - cy.center.y) < cy.radius - eps)) return t;
  t.overlaps = true;
  // Farthest corner within r: the disc contains the rectangle.
  const double fx = std::max(std::abs(k.min.x - cy.center.x), std::abs(k.max.x - cy.center.x));
  const double fy = std::max(std::abs(k.min.y - cy.center.y), std::abs(k.max.y - cy.center.y));
  t.contains = std::hypot(fx, fy) <= cy.radius && k.min.z >= z0 && k.max.z <= z1;
  return t;
}

BlockTest TestBlock(const GroundPlane& g, const Bounds& k, double eps) {
  BlockTest t;
  if (!g.present) return t;
  t.overlaps = k.min.z < g.height_in_meters - eps;
  t.contains = k.max.z <= g.height_in_meters;
  return t;
}

}  // namespace riskplan::maps
