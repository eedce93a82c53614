// Small pieces the mission's files share: numbers as the messages and log headers print them, the
// conversion of a grid point to Eigen, and the random-stream numbers of the mission's seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "riskplan/core/types.h"

namespace riskplan::sim::internal {

// Random-stream numbers of Rng::DeriveSeed.
inline constexpr std::uint64_t kCameraStream = 1;
inline constexpr std::uint64_t kWindStream = 2;
inline constexpr std::uint64_t kGoalStream = 3;

// `v` with 10 significant digits.
std::string Num(double v);
// "x y z", each as Num.
std::string Vec(const Eigen::Vector3d& v);

inline Eigen::Vector3d E(const Point3& p) { return {p.x, p.y, p.z}; }

}  // namespace riskplan::sim::internal
