// A world: static obstacles in metres (x east, y north, z up), the single source for the planner's
// ground-truth map (maps/voxelise.h), the simulator's collision scene and the renderings.
// Solids are boxes (yaw about +z), vertical cylinders and the ground half-space; surfaces are flat
// ground markings (a street) with no collision, for renderings.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/core/enum_names.h"
#include "riskplan/core/types.h"

namespace riskplan::maps {

// An axis-aligned box [min, max] in metres.
struct Bounds {
  Point3 min;
  Point3 max;
  bool Contains(const Point3& p) const {
    return p.x >= min.x && p.y >= min.y && p.z >= min.z && p.x <= max.x && p.y <= max.y &&
           p.z <= max.z;
  }
};

enum class ShapeKind { kBox, kCylinder };

}  // namespace riskplan::maps

template <>
struct riskplan::EnumNames<riskplan::maps::ShapeKind> {
  using ShapeKind = riskplan::maps::ShapeKind;
  static constexpr std::array<std::pair<ShapeKind, std::string_view>, 2> kNames{
      {{ShapeKind::kBox, "box"}, {ShapeKind::kCylinder, "cylinder"}}};
};

namespace riskplan::maps {

// A box of full extents `size` along its own axes, which are the world's rotated by
// `yaw_in_radians` about +z through `center`.
struct Box {
  std::string label;  // what it is ("office", "house", "roof", ...), for renderings
  Point3 center;
  Point3 size;
  double yaw_in_radians = 0.0;
};

// A cylinder with a vertical axis; `center` is the middle of the axis.
struct Cylinder {
  std::string label;
  Point3 center;
  double radius = 0.0;
  double height = 0.0;
};

// A flat, non-colliding rectangle on the ground (a street), for renderings.
struct Surface {
  std::string label;
  double center_x = 0.0;
  double center_y = 0.0;
  double size_x = 0.0;
  double size_y = 0.0;
  double yaw_in_radians = 0.0;
};

// Everything below `height_in_meters` is solid.
struct GroundPlane {
  bool present = false;
  double height_in_meters = 0.0;
};

// Invariant (checked by the loader, world_file.h): every primitive's bounding box lies inside
// `bounds`, sizes are positive and finite.
struct World {
  std::string name;
  std::string source;  // where it was loaded from, for messages
  Bounds bounds;
  GroundPlane ground;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Surface> surfaces;

  // Distance in metres from p to the nearest solid (boxes, cylinders, ground), negative inside
  // one. Exact outside the solids; inside, minus the depth into the solid that is entered least
  // deep (the union's distance is not needed there).
  double SignedDistance(const Point3& p) const;
  bool IsInsideSolid(const Point3& p) const { return SignedDistance(p) < 0.0; }
  // First hit of the ray origin + t * direction (direction of unit length), 0 <= t <= max_range;
  // t = 0 when the origin is inside a solid. False when nothing is hit within max_range.
  bool Raycast(const Point3& origin, const Point3& direction, double max_range,
               double* distance) const;
  std::size_t NumObstacles() const { return boxes.size() + cylinders.size(); }
};

// Axis-aligned bounding boxes of the primitives.
Bounds BoundingBox(const Box& b);
Bounds BoundingBox(const Cylinder& c);

// Positive-volume overlap of a solid with the axis-aligned block [lo, hi] (a voxel), and whether
// the solid contains the whole block. `epsilon_in_meters` is the overlap depth below which faces
// that only touch a block do not count (boxes flush with voxel faces occupy exactly the voxels
// inside them).
struct BlockTest {
  bool overlaps = false;
  bool contains = false;
};
BlockTest TestBlock(const Box& b, const Bounds& block, double epsilon_in_meters);
BlockTest TestBlock(const Cylinder& c, const Bounds& block, double epsilon_in_meters);
BlockTest TestBlock(const GroundPlane& g, const Bounds& block, double epsilon_in_meters);

}  // namespace riskplan::maps
