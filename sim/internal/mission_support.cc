#include "riskplan/sim/internal/mission_support.h"

#include <iomanip>
#include <sstream>

namespace riskplan::sim::internal {

std::string Num(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

}  // namespace riskplan::sim::internal
