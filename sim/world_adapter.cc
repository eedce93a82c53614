#include "riskplan/sim/world_adapter.h"

namespace riskplan::sim {
namespace {
Eigen::Vector3d V(const Point3& p) { return {p.x, p.y, p.z}; }
}  // namespace

Obstacles ObstaclesFromWorld(const maps::World& world) {
  Obstacles o;
  o.name = world.name;
  o.bounds_min_in_meters = V(world.bounds.min);
  o.bounds_max_in_meters = V(world.bounds.max);
  o.has_ground = world.ground.present;
  o.ground_z_in_meters = world.ground.height_in_meters;
  for (const maps::Box& b : world.boxes) {
    BoxObstacle box;
    box.center_in_meters = V(b.center);
    box.size_in_meters = V(b.size);
    box.yaw_in_radians = b.yaw_in_radians;
    box.name = b.label;
    o.boxes.push_back(box);
  }
  for (const maps::Cylinder& c : world.cylinders) {
    CylinderObstacle cyl;
    cyl.base_center_in_meters = V(c.center) - Eigen::Vector3d(0, 0, 0.5 * c.height);
    cyl.radius_in_meters = c.radius;
    cyl.height_in_meters = c.height;
    cyl.name = c.label;
    o.cylinders.push_back(cyl);
  }
  return o;
}

}  // namespace riskplan::sim
