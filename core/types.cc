#include "riskplan/core/types.h"

#include "riskplan/core/check.h"

namespace riskplan {

std::string ToString(const Cell& c) {
  // Appended piece by piece: GCC 12 reports a false -Wrestrict where a literal + std::string&&
  // prepends in place (its bug 105329).
  std::string s = "(";
  s += std::to_string(c.x);
  s += ", ";
  s += std::to_string(c.y);
  s += ", ";
  s += std::to_string(c.z);
  s += ')';
  return s;
}

GridGeometry::GridGeometry(int nx, int ny, int nz, double resolution_in_meters, Point3 origin)
    : nx_(nx), ny_(ny), nz_(nz), resolution_(resolution_in_meters), origin_(origin) {
  RISKPLAN_CHECK(nx > 0 && ny > 0 && nz > 0 && resolution_in_meters > 0.0,
                 "grid " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                     std::to_string(nz) + " cells of " + std::to_string(resolution_in_meters) +
                     " m");
}

bool GridGeometry::CellAt(const Point3& p, Cell* c) const {
  const double fx = std::floor((p.x - origin_.x) / resolution_);
  const double fy = std::floor((p.y - origin_.y) / resolution_);
  const double fz = std::floor((p.z - origin_.z) / resolution_);
  if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < nx_ && fy < ny_ && fz < nz_)) return false;
  *c = Cell{static_cast<int>(fx), static_cast<int>(fy), static_cast<int>(fz)};
  return true;
}

}  // namespace riskplan
