#include "riskplan/sim/obstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "riskplan/core/option_checks.h"

namespace riskplan::sim {
namespace {

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Distance of the 2-D or 3-D "box" SDF from per-axis excess q (q_i > 0: outside on axis i).
template <int N>
double BoxSdf(const Eigen::Matrix<double, N, 1>& q) {
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

}  // namespace

bool Obstacles::IsValid(std::string* error) const {
  std::ostringstream msg;
  for (std::size_t i = 0; i < boxes.size() && msg.str().empty(); ++i) {
    const BoxObstacle& b = boxes[i];
    if (!Finite(b.center_in_meters) || !std::isfinite(b.yaw_in_radians)) {
      msg << "boxes[" << i << "] ('" << b.name << "'): centre and yaw must be finite";
    } else if (!Finite(b.size_in_meters) || !(b.size_in_meters.minCoeff() > 0.0)) {
      msg << "boxes[" << i << "] ('" << b.name << "'): size_in_meters = ("
          << b.size_in_meters.transpose() << ") must be > 0 on every axis";
    }
  }
  for (std::size_t i = 0; i < cylinders.size() && msg.str().empty(); ++i) {
    const CylinderObstacle& c = cylinders[i];
    if (!Finite(c.base_center_in_meters)) {
      msg << "cylinders[" << i << "] ('" << c.name << "'): base centre must be finite";
    } else if (!(c.radius_in_meters > 0.0) || !std::isfinite(c.radius_in_meters)) {
      msg << "cylinders[" << i << "] ('" << c.name
          << "'): radius_in_meters = " << c.radius_in_meters << " must be > 0";
    } else if (!(c.height_in_meters > 0.0) || !std::isfinite(c.height_in_meters)) {
      msg << "cylinders[" << i << "] ('" << c.name
          << "'): height_in_meters = " << c.height_in_meters << " must be > 0";
    }
  }
  if (msg.str().empty() && !std::isfinite(ground_z_in_meters)) {
    msg << "ground_z_in_meters = " << ground_z_in_meters << " must be finite";
  }
  if (msg.str().empty() && (!Finite(bounds_min_in_meters) || !Finite(bounds_max_in_meters) ||
                            !(bounds_min_in_meters.array() < bounds_max_in_meters.array()).all())) {
    msg << "bounds: min (" << bounds_min_in_meters.transpose() << ") must be below max ("
        << bounds_max_in_meters.transpose() << ") on every axis";
  }
  return FinishOptionChecks(msg, error);
}

double SignedDistance(const BoxObstacle& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - box.center_in_meters;
  const double c = std::cos(box.yaw_in_radians);
  const double s = std::sin(box.yaw_in_radians);
  // R_z(-yaw) d: the point in the box's own frame.
  const Eigen::Vector3d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  const Eigen::Vector3d q = local.cwiseAbs() - 0.5 * box.size_in_meters;
  return BoxSdf<3>(q);
}

double SignedDistance(const CylinderObstacle& cyl, const Eigen::Vector3d& p) {
  const Eigen::Vector3d& b = cyl.base_center_in_meters;
  const double radial = std::hypot(p.x() - b.x(), p.y() - b.y()) - cyl.radius_in_meters;
  const double axial = std::max(b.z() - p.z(), p.z() - (b.z() + cyl.height_in_meters));
  return BoxSdf<2>(Eigen::Vector2d(radial, axial));
}

NearestObstacle Nearest(const Obstacles& obstacles, const Eigen::Vector3d& p) {
  NearestObstacle best;
  best.signed_distance_in_meters = std::numeric_limits<double>::infinity();
  int kind = -1;
  std::size_t index = 0;
  // Keeps the first solid at the smallest distance: kind 0 boxes, 1 cylinders, 2 the ground.
  auto consider = [&](double d, int solid_kind, std::size_t solid_index) {
    if (d < best.signed_distance_in_meters) {
      best.signed_distance_in_meters = d;
      kind = solid_kind;
      index = solid_index;
    }
  };
  for (std::size_t i = 0; i < obstacles.boxes.size(); ++i) {
    consider(SignedDistance(obstacles.boxes[i], p), 0, i);
  }
  for (std::size_t i = 0; i < obstacles.cylinders.size(); ++i) {
    consider(SignedDistance(obstacles.cylinders[i], p), 1, i);
  }
  if (obstacles.has_ground) consider(p.z() - obstacles.ground_z_in_meters, 2, index);
  std::ostringstream what;
  if (kind == 0) {
    what << "box #" << index << " '" << obstacles.boxes[index].name << "'";
  } else if (kind == 1) {
    what << "cylinder #" << index << " '" << obstacles.cylinders[index].name << "'";
  } else if (kind == 2) {
    what << "ground";
  }
  best.what = what.str();
  return best;
}

double SignedDistance(const Obstacles& obstacles, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const BoxObstacle& b : obstacles.boxes) best = std::min(best, SignedDistance(b, p));
  for (const CylinderObstacle& c : obstacles.cylinders) best = std::min(best, SignedDistance(c, p));
  if (obstacles.has_ground) best = std::min(best, p.z() - obstacles.ground_z_in_meters);
  return best;
}

void AppendBox(const BoxObstacle& box, TriangleMesh* mesh) {
  const int base = static_cast<int>(mesh->vertices.size());
  const double c = std::cos(box.yaw_in_radians);
  const double s = std::sin(box.yaw_in_radians);
  const Eigen::Vector3d h = 0.5 * box.size_in_meters;
  // Corner k has local coordinates (+-h_x, +-h_y, +-h_z), bit 0 -> x, bit 1 -> y, bit 2 -> z.
  for (int k = 0; k < 8; ++k) {
    const double lx = (k & 1) ? h.x() : -h.x();
    const double ly = (k & 2) ? h.y() : -h.y();
    const double lz = (k & 4) ? h.z() : -h.z();
    mesh->vertices.push_back(box.center_in_meters +
                             Eigen::Vector3d(c * lx - s * ly, s * lx + c * ly, lz));
  }
  // Two counter-clockwise (outward normal) triangles per face.
  static constexpr int kFaces[6][4] = {
      {0, 2, 3, 1},  // z-
      {4, 5, 7, 6},  // z+
      {0, 1, 5, 4},  // y-
      {2, 6, 7, 3},  // y+
      {0, 4, 6, 2},  // x-
      {1, 3, 7, 5},  // x+
  };
  for (const auto& f : kFaces) {
    for (int t : {f[0], f[1], f[2], f[0], f[2], f[3]}) mesh->indices.push_back(base + t);
  }
}

void AppendCylinder(const CylinderObstacle& cyl, int segments, TriangleMesh* mesh) {
  const int base = static_cast<int>(mesh->vertices.size());
  const Eigen::Vector3d& b = cyl.base_center_in_meters;
  const double top = b.z() + cyl.height_in_meters;
  // Vertices: 2 i (bottom ring), 2 i + 1 (top ring), then the two cap centres.
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    const double x = b.x() + cyl.radius_in_meters * std::cos(a);
    const double y = b.y() + cyl.radius_in_meters * std::sin(a);
    mesh->vertices.emplace_back(x, y, b.z());
    mesh->vertices.emplace_back(x, y, top);
  }
  const int bottom_centre = base + 2 * segments;
  const int top_centre = bottom_centre + 1;
  mesh->vertices.push_back(b);
  mesh->vertices.emplace_back(b.x(), b.y(), top);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = base + 2 * i, t0 = b0 + 1, b1 = base + 2 * j, t1 = b1 + 1;
    for (int v : {b0, b1, t1, b0, t1, t0}) mesh->indices.push_back(v);  // side
    for (int v : {bottom_centre, b1, b0}) mesh->indices.push_back(v);   // bottom cap
    for (int v : {top_centre, t0, t1}) mesh->indices.push_back(v);      // top cap
  }
}

}  // namespace riskplan::sim
