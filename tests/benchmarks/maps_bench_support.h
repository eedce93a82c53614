// Shared inputs of the maps benchmarks: the default world and seeded depth frames rendered from
// it by exact ray casts (World::Raycast), so every run sees the same data.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "riskplan/maps/risk_octree.h"
#include "riskplan/maps/world_file.h"

namespace riskplan::maps::bench {

inline const World& DefaultWorld() {
  static const World w = [] {
    World out;
    std::string error;
    if (!LoadBuiltinWorld("default", &out, &error)) std::abort();
    return out;
  }();
  return w;
}

// A 64 x 48 pinhole depth frame, 90 degrees horizontal field of view, looking along `yaw`
// (radians from +x) from `origin`; rays hitting nothing within max_range have no return.
inline Scan DepthFrame(const World& w, const Point3& origin, double yaw, double max_range) {
  constexpr int kWidth = 64, kHeight = 48;
  const double f = 0.5 * kWidth / std::tan(0.25 * std::numbers::pi);
  Scan s;
  s.origin = origin;
  s.max_range_in_meters = max_range;
  const double c = std::cos(yaw), sn = std::sin(yaw);
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      // Camera frame: x forward, y left, z up.
      const double cy = -(u + 0.5 - 0.5 * kWidth) / f, cz = -(v + 0.5 - 0.5 * kHeight) / f;
      const double n = std::sqrt(1.0 + cy * cy + cz * cz);
      const Point3 d{(c - sn * cy) / n, (sn + c * cy) / n, cz / n};
      double t = 0.0;
      if (w.Raycast(origin, d, max_range, &t)) {
        s.hits.push_back({origin.x + t * d.x, origin.y + t * d.y, origin.z + t * d.z});
      } else {
        s.no_return_directions.push_back(d);
      }
    }
  return s;
}

// 40 frames of a flight: along the street (y = 20) and then through the offices' gap line
// (y = 52), 2 m apart, 3 m above ground, looking ahead with a slow yaw sweep.
inline const std::vector<Scan>& FlightFrames() {
  static const std::vector<Scan> frames = [] {
    std::vector<Scan> out;
    for (int i = 0; i < 40; ++i) {
      const double x = 4.0 + 2.0 * (i % 20);
      const double y = i < 20 ? 20.0 : 52.0;
      const double yaw = 0.4 * std::sin(0.5 * i);
      out.push_back(DepthFrame(DefaultWorld(), {x, y, 3.0}, yaw, 10.0));
    }
    return out;
  }();
  return frames;
}

// The same frame as OctoMap input, no-return rays ended beyond the range as RiskOcTree does.
inline octomap::Pointcloud ToPointcloud(const Scan& s, double resolution) {
  octomap::Pointcloud cloud;
  for (const Point3& p : s.hits) cloud.push_back(p.x, p.y, p.z);
  const double beyond = s.max_range_in_meters * 1.01 + 2.0 * resolution;
  for (const Point3& d : s.no_return_directions) {
    cloud.push_back(s.origin.x + beyond * d.x, s.origin.y + beyond * d.y,
                    s.origin.z + beyond * d.z);
  }
  return cloud;
}

}  // namespace riskplan::maps::bench
