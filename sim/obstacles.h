// The simulator's ground-truth geometry: boxes with a yaw, upright cylinders and a ground plane,
// in the world frame (ENU, z up, metres). It is what the Bullet scene is built from
// (sim/collision_scene.h), what the distance sensor measures against exactly, and what the
// ground-truth reachability of mission goals is computed on. maps/ worlds convert to it
// (sim/world_adapter.h).
//
// Signed distances are exact Euclidean distances to the solid primitives (negative inside):
//   box (centre c, size s, yaw psi): q = |R_z(-psi) (p - c)| - s / 2 per axis,
//       d = |max(q, 0)| + min(max(q_x, q_y, q_z), 0)
//   cylinder (axis vertical, base centre b, radius r, height h): the same 2-D box distance over
//       (radial, axial) = (|p_xy - b_xy| - r, max(b_z - p_z, p_z - (b_z + h)))
//   ground: p_z - ground_z.
// The triangulated cylinder of the Bullet scene is a prism inscribed in the true cylinder
// (sim/collision_scene.h), so ray casts against it are up to r (1 - cos(pi / segments)) long.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace riskplan::sim {

struct BoxObstacle {
  Eigen::Vector3d center_in_meters = Eigen::Vector3d::Zero();
  Eigen::Vector3d size_in_meters = Eigen::Vector3d::Ones();  // full edge lengths, > 0
  double yaw_in_radians = 0.0;  // rotation about +z, counter-clockwise seen from above
  std::string name;
};

struct CylinderObstacle {
  Eigen::Vector3d base_center_in_meters = Eigen::Vector3d::Zero();  // centre of the bottom disc
  double radius_in_meters = 0.5;
  double height_in_meters = 1.0;
  std::string name;
};

struct Obstacles {
  std::vector<BoxObstacle> boxes;
  std::vector<CylinderObstacle> cylinders;
  bool has_ground = true;
  double ground_z_in_meters = 0.0;
  // The flyable region (axis-aligned); missions keep goals and the planning grid inside it.
  Eigen::Vector3d bounds_min_in_meters{0.0, 0.0, 0.0};
  Eigen::Vector3d bounds_max_in_meters{10.0, 10.0, 10.0};
  std::string name;

  // Sizes > 0, radii > 0, finite values, bounds_min < bounds_max. Names the offending field.
  bool IsValid(std::string* error) const;
};

double SignedDistance(const BoxObstacle& box, const Eigen::Vector3d& p);
double SignedDistance(const CylinderObstacle& cylinder, const Eigen::Vector3d& p);

// The nearest obstacle to a point.
struct NearestObstacle {
  double signed_distance_in_meters = 0.0;  // +infinity when there are no obstacles at all
  std::string what;                        // "box 'name' #i", "cylinder ...", "ground"
};
NearestObstacle Nearest(const Obstacles& obstacles, const Eigen::Vector3d& p);
// Signed distance to the nearest obstacle (ground included), metres; +infinity if none.
double SignedDistance(const Obstacles& obstacles, const Eigen::Vector3d& p);

// An indexed triangle soup (world frame, metres); triangles wind counter-clockwise seen from
// outside the solid.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> indices;  // 3 per triangle
  int NumTriangles() const { return static_cast<int>(indices.size() / 3); }
};
void AppendBox(const BoxObstacle& box, TriangleMesh* mesh);
// A prism with `segments` sides inscribed in the cylinder, with both caps.
void AppendCylinder(const CylinderObstacle& cylinder, int segments, TriangleMesh* mesh);

}  // namespace riskplan::sim
