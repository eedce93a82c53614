// Worlds: the built-in worlds' properties (thesis ch. 6.1, fig. 6.4), the loader's errors, and
// the geometry queries (signed distance, ray casts, block tests) against sampled oracles.
#include "riskplan/maps/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "riskplan/maps/world_file.h"

namespace riskplan::maps {
namespace {

World MustLoad(const std::string& name) {
  World w;
  std::string error;
  EXPECT_TRUE(LoadBuiltinWorld(name, &w, &error)) << error;
  return w;
}

TEST(BuiltinWorlds, AreListedAndLoadByNameOrPath) {
  EXPECT_EQ(BuiltinWorldNames(), (std::vector<std::string>{"default", "two-houses"}));
  World w;
  std::string error;
  ASSERT_TRUE(LoadWorld("two-houses", &w, &error)) << error;
  EXPECT_EQ(w.name, "two-houses");
  ASSERT_TRUE(LoadWorld(std::string(RISKPLAN_SOURCE_DIR) + "/maps/worlds/default.yaml", &w, &error))
      << error;
  EXPECT_EQ(w.name, "default");
  EXPECT_FALSE(LoadWorld("moon", &w, &error));
  EXPECT_NE(error.find("valid: default, two-houses"), std::string::npos) << error;
}

// Thesis ch. 6.1: 80 m x 80 m, three office buildings of the same size with one facade of about
// 200 m^2, two of them close together; houses, trees and a street.
TEST(BuiltinWorlds, DefaultWorldFollowsThesisChapter61) {
  const World w = MustLoad("default");
  EXPECT_DOUBLE_EQ(w.bounds.max.x - w.bounds.min.x, 80.0);
  EXPECT_DOUBLE_EQ(w.bounds.max.y - w.bounds.min.y, 80.0);
  EXPECT_TRUE(w.ground.present);
  std::vector<Box> offices;
  int houses = 0;
  for (const Box& b : w.boxes) {
    if (b.label == "office") offices.push_back(b);
    if (b.label == "house") ++houses;
  }
  ASSERT_EQ(offices.size(), 3u);
  for (const Box& o : offices) {
    EXPECT_DOUBLE_EQ(o.size.x, offices[0].size.x);
    EXPECT_DOUBLE_EQ(o.size.y, offices[0].size.y);
    EXPECT_DOUBLE_EQ(o.size.z, offices[0].size.z);
  }
  const double facade = std::max(offices[0].size.x, offices[0].size.y) * offices[0].size.z;
  EXPECT_NEAR(facade, 200.0, 20.0);
  // Two offices with a gap of a few metres: the short risky path.
  const double gap = std::abs(offices[0].center.y - offices[1].center.y) - offices[0].size.y;
  EXPECT_GT(gap, 2.0);
  EXPECT_LT(gap, 6.0);
  EXPECT_GE(houses, 6);
  int trees = 0;
  for (const Cylinder& c : w.cylinders) trees += c.label == "trunk";
  EXPECT_GE(trees, 6);
  ASSERT_EQ(w.surfaces.size(), 1u);
  EXPECT_EQ(w.surfaces[0].label, "street");
  // Flying low is harder than flying high: more solid columns at 4 m than at 9 m, none at 12 m.
  auto solid_fraction = [&](double z) {
    int solid = 0, total = 0;
    for (double x = 0.5; x < 80.0; x += 1.0)
      for (double y = 0.5; y < 80.0; y += 1.0, ++total) solid += w.IsInsideSolid({x, y, z});
    return static_cast<double>(solid) / total;
  };
  EXPECT_GT(solid_fraction(4.0), 2.0 * solid_fraction(9.0));
  EXPECT_GT(solid_fraction(9.0), 0.0);
  EXPECT_EQ(solid_fraction(12.0), 0.0);
}

TEST(BuiltinWorlds, TwoHousesStandInARowAlongAStreet) {
  const World w = MustLoad("two-houses");
  std::vector<Box> houses;
  for (const Box& b : w.boxes) {
    if (b.label == "house") houses.push_back(b);
  }
  ASSERT_EQ(houses.size(), 2u);
  EXPECT_DOUBLE_EQ(houses[0].center.y, houses[1].center.y);  // in a row along x
  ASSERT_EQ(w.surfaces.size(), 1u);
  const Surface& street = w.surfaces[0];
  EXPECT_GT(street.size_x, street.size_y);  // the street runs along x too
  EXPECT_GT(std::abs(street.center_y - houses[0].center.y),
            0.5 * (street.size_y + houses[0].size.y));  // beside the houses, not under them
}

struct BadWorld {
  const char* what;
  const char* yaml;
  const char* expected;  // substring of the message, after "bad.yaml:"
};

class WorldFileErrors : public ::testing::TestWithParam<BadWorld> {};

TEST_P(WorldFileErrors, NameFileLineAndField) {
  World w;
  std::string error;
  ASSERT_FALSE(ParseWorld(GetParam().yaml, "bad.yaml", &w, &error));
  EXPECT_NE(error.find(std::string("bad.yaml:") + GetParam().expected), std::string::npos) << error;
}

constexpr const char* kHead = "bounds: {min: [0, 0, 0], max: [10, 10, 5]}\nobstacles:\n";

std::string WithObstacle(const std::string& obstacle) { return kHead + obstacle + "\n"; }

const std::string kUnknownShape = WithObstacle("  - {shape: sphere, center: [1, 1, 1]}");
const std::string kNegative = WithObstacle(
    "  - {shape: box, center: [5, 5, 1], size: [1, 1, 1]}\n"
    "  - {shape: box, center: [5, 5, 1], size: [1, -2, 1]}");
const std::string kNan =
    WithObstacle("  - {shape: cylinder, center: [5, .nan, 1], radius: 1, height: 1}");
const std::string kOutside = WithObstacle("  - {shape: box, center: [9.5, 5, 1], size: [2, 1, 1]}");
const std::string kYawOutside = WithObstacle(
    "  - {shape: box, center: [5, 9, 1], size: [1, 1, 1], yaw_degrees: 45}\n"
    "  - {shape: box, center: [5, 9.4, 1], size: [1, 1, 1], yaw_degrees: 45}");
const std::string kUnknownKey =
    WithObstacle("  - {shape: box, center: [5, 5, 1], size: [1, 1, 1], colour: red}");
const std::string kMissing = WithObstacle("  - {shape: cylinder, center: [5, 5, 1], radius: 1}");
const std::string kNotNumber =
    WithObstacle("  - {shape: cylinder, center: [5, 5, 1], radius: wide, height: 1}");
const std::string kShortVector = WithObstacle("  - {shape: box, center: [5, 5], size: [1, 1, 1]}");

INSTANTIATE_TEST_SUITE_P(
    Maps, WorldFileErrors,
    ::testing::Values(
        BadWorld{"unknown shape", kUnknownShape.c_str(),
                 "3: obstacles[0].shape: unknown shape 'sphere' (valid: box, cylinder)"},
        BadWorld{"negative size", kNegative.c_str(), "4: obstacles[1].size[1]: = -2: must be > 0"},
        BadWorld{"nan", kNan.c_str(), "3: obstacles[0].center[1]: '.nan' must be finite"},
        BadWorld{"outside", kOutside.c_str(),
                 "3: obstacles[0]: reaches outside the bounds: x = 10.5 > 10"},
        BadWorld{"outside by yaw", kYawOutside.c_str(), "4: obstacles[1]: reaches outside"},
        BadWorld{"unknown key", kUnknownKey.c_str(), "3: obstacles[0]: unknown key 'colour'"},
        BadWorld{"missing field", kMissing.c_str(), "3: obstacles[0].height: missing"},
        BadWorld{"not a number", kNotNumber.c_str(),
                 "3: obstacles[0].radius: 'wide' is not a number"},
        BadWorld{"short vector", kShortVector.c_str(),
                 "3: obstacles[0].center: must be a list of 3"},
        BadWorld{"no bounds", "name: x\n", "1: bounds: missing"},
        BadWorld{"empty bounds", "bounds: {min: [0, 0, 0], max: [10, 0, 5]}\n",
                 "1: bounds.max: max y = 0 must be > min 0"},
        BadWorld{"unknown top key", "bounds: {min: [0, 0, 0], max: [1, 1, 1]}\nwind: 3\n",
                 "2: unknown key 'wind'"},
        BadWorld{"ground outside",
                 "bounds: {min: [0, 0, 0], max: [1, 1, 1]}\nground: {height: 4}\n",
                 "2: ground.height: must lie within"},
        BadWorld{"syntax", "bounds: {min: [0, 0, 0], max: [1, 1, 1]\nobstacles: [\n",
                 "2: YAML syntax error"},
        BadWorld{"surface outside",
                 "bounds: {min: [0, 0, 0], max: [10, 10, 1]}\nsurfaces:\n  - {center: [5, 5], "
                 "size: [12, 1]}\n",
                 "3: surfaces[0]: reaches outside the bounds: x = -1 < 0"}),
    [](const ::testing::TestParamInfo<BadWorld>& info) {
      std::string n = info.param.what;
      for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return n;
    });

TEST(WorldFile, MissingFileIsNamed) {
  World w;
  std::string error;
  EXPECT_FALSE(LoadWorldFile("/nonexistent/w.yaml", &w, &error));
  EXPECT_NE(error.find("/nonexistent/w.yaml"), std::string::npos) << error;
}

World OneBoxWorld(double yaw_degrees) {
  World w;
  w.bounds = {{-10, -10, -10}, {10, 10, 10}};
  w.boxes.push_back({"b", {1.0, 2.0, 0.5}, {4.0, 2.0, 1.0}, yaw_degrees * std::numbers::pi / 180});
  w.cylinders.push_back({"c", {-5.0, -5.0, 0.0}, 1.0, 4.0});
  return w;
}

TEST(WorldGeometry, SignedDistanceOfKnownPoints) {
  const World w = OneBoxWorld(90.0);  // the box's 4 m side now runs along y
  EXPECT_NEAR(w.SignedDistance({1.0, 2.0, 0.5}), -0.5, 1e-12);   // centre: half the 1 m height
  EXPECT_NEAR(w.SignedDistance({3.0, 2.0, 0.5}), 1.0, 1e-12);    // 1 m beyond the x face
  EXPECT_NEAR(w.SignedDistance({1.0, 5.0, 0.5}), 1.0, 1e-12);    // 1 m beyond the y face
  EXPECT_NEAR(w.SignedDistance({-5.0, -3.0, 0.0}), 1.0, 1e-12);  // 1 m from the cylinder
  EXPECT_NEAR(w.SignedDistance({-5.0, -5.0, 3.0}), 1.0, 1e-12);  // 1 m above its cap
  World g = w;
  g.ground = {true, -1.0};
  EXPECT_NEAR(g.SignedDistance({8.0, 8.0, -0.5}), 0.5, 1e-12);
  EXPECT_TRUE(g.IsInsideSolid({8.0, 8.0, -1.5}));
}

TEST(WorldGeometry, RaycastHitsWhereTheSignedDistanceVanishes) {
  World w = OneBoxWorld(33.0);
  w.ground = {true, -2.0};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-8.0, 8.0), d(-1.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Point3 o{u(rng), u(rng), u(rng) * 0.2 + 1.0};
    if (w.IsInsideSolid(o)) continue;
    Point3 dir{d(rng), d(rng), d(rng)};
    const double n = std::sqrt(dir.x * dir.x + dir.y * dir.y + dir.z * dir.z);
    dir = {dir.x / n, dir.y / n, dir.z / n};
    double t = 0.0;
    const bool hit = w.Raycast(o, dir, 30.0, &t);
    // Sphere tracing with the signed distance is the oracle.
    double s = 0.0;
    bool traced = false;
    for (int k = 0; k < 2000 && s <= 30.0; ++k) {
      const double sd = w.SignedDistance({o.x + s * dir.x, o.y + s * dir.y, o.z + s * dir.z});
      if (sd < 1e-7) {
        traced = true;
        break;
      }
      s += sd;
    }
    if (traced && s > 30.0 - 1e-6) continue;  // grazing the range limit
    ASSERT_EQ(hit, traced) << "ray " << i;
    if (hit) {
      ++hits;
      EXPECT_NEAR(t, s, 1e-5) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 200);
}

TEST(WorldGeometry, BlockTestsAgreeWithSampling) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-3.0, 3.0), s(0.05, 1.5), yaw(0.0, 6.3);
  for (int i = 0; i < 3000; ++i) {
    World w;
    w.boxes.push_back(
        {"", {u(rng), u(rng), u(rng)}, {3 * s(rng), 3 * s(rng), 3 * s(rng)}, yaw(rng)});
    w.cylinders.push_back({"", {u(rng), u(rng), u(rng)}, 2 * s(rng), 3 * s(rng)});
    const Point3 lo{u(rng), u(rng), u(rng)};
    const double e = s(rng);
    const Bounds block{lo, {lo.x + e, lo.y + e, lo.z + e}};
    for (int which = 0; which < 2; ++which) {
      const BlockTest t =
          which == 0 ? TestBlock(w.boxes[0], block, 1e-9) : TestBlock(w.cylinders[0], block, 1e-9);
      World one;
      if (which == 0) {
        one.boxes = w.boxes;
      } else {
        one.cylinders = w.cylinders;
      }
      int inside = 0, samples = 0;
      double nearest = std::numeric_limits<double>::infinity();
      for (double fx = 0.05; fx < 1.0; fx += 0.1)
        for (double fy = 0.05; fy < 1.0; fy += 0.1)
          for (double fz = 0.05; fz < 1.0; fz += 0.1, ++samples) {
            const Point3 p{lo.x + fx * e, lo.y + fy * e, lo.z + fz * e};
            inside += one.IsInsideSolid(p);
            nearest = std::min(nearest, one.SignedDistance(p));
          }
      if (inside > 0) {
        EXPECT_TRUE(t.overlaps) << "case " << i << " shape " << which;
      }
      if (t.contains) {
        EXPECT_EQ(inside, samples) << "case " << i << " shape " << which;
      }
      // An overlap the samples miss is within one sample spacing of them.
      if (t.overlaps && inside == 0) {
        EXPECT_LT(nearest, 0.1 * e * std::sqrt(3.0)) << "case " << i << " shape " << which;
      }
    }
  }
}

TEST(WorldGeometry, FacesOnVoxelFacesDoNotOccupyTheNeighbours) {
  const Box b{"", {2.0, 2.0, 1.0}, {2.0, 2.0, 2.0}, 0.0};  // [1, 3] x [1, 3] x [0, 2]
  EXPECT_TRUE(TestBlock(b, {{1.0, 1.0, 0.0}, {1.5, 1.5, 0.5}}, 1e-6).contains);
  EXPECT_FALSE(TestBlock(b, {{3.0, 1.0, 0.0}, {3.5, 1.5, 0.5}}, 1e-6).overlaps);
  EXPECT_FALSE(TestBlock(b, {{1.0, 1.0, 2.0}, {1.5, 1.5, 2.5}}, 1e-6).overlaps);
  const Cylinder thin{"", {0.25, 0.25, 1.0}, 0.15, 2.0};  // a lamp post inside one 0.5 m voxel
  EXPECT_TRUE(TestBlock(thin, {{0.0, 0.0, 0.0}, {0.5, 0.5, 0.5}}, 1e-6).overlaps);
  EXPECT_FALSE(TestBlock(thin, {{0.5, 0.0, 0.0}, {1.0, 0.5, 0.5}}, 1e-6).overlaps);
}

}  // namespace
}  // namespace riskplan::maps
