#include "riskplan/maps/world_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "riskplan/core/io/input_file.h"
#include "riskplan/maps/internal/builtin_worlds.h"

namespace riskplan::maps {
namespace {

class Parser {
 public:
  Parser(const std::string& source, std::string* error) : source_(source), error_(error) {}

  bool Fail(const YAML::Node& at, const std::string& field, const std::string& what) {
    std::ostringstream m;
    m << source_ << ":" << at.Mark().line + 1 << ": ";
    if (!field.empty()) m << field << ": ";
    m << what;
    *error_ = m.str();
    return false;
  }

  // A map whose keys are all in `allowed`.
  bool Map(const YAML::Node& n, const std::string& field, const std::set<std::string>& allowed) {
    if (!n.IsMap()) return Fail(n, field, "must be a mapping ({key: value, ...})");
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.as<std::string>();
      if (allowed.count(key) == 0) {
        std::string valid;
        for (const std::string& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
        return Fail(it->first, field, "unknown key '" + key + "' (valid: " + valid + ")");
      }
    }
    return true;
  }

  bool Number(const YAML::Node& parent, const YAML::Node& n, const std::string& field,
              double* out) {
    if (!n.IsDefined()) return Fail(parent, field, "missing");
    if (!n.IsScalar()) return Fail(n, field, "must be a number");
    try {
      *out = n.as<double>();
    } catch (const YAML::Exception&) {
      return Fail(n, field, "'" + n.Scalar() + "' is not a number");
    }
    if (!std::isfinite(*out)) return Fail(n, field, "'" + n.Scalar() + "' must be finite");
    return true;
  }
  bool Positive(const YAML::Node& parent, const YAML::Node& n, const std::string& field,
                double* out) {
    if (!Number(parent, n, field, out)) return false;
    if (!(*out > 0.0)) {
      std::ostringstream m;
      m << "= " << *out << ": must be > 0";
      return Fail(n, field, m.str());
    }
    return true;
  }
  // A sequence of `size` numbers; positive ones when `positive`.
  bool Vector(const YAML::Node& parent, const YAML::Node& n, const std::string& field,
              std::size_t size, bool positive, double* out) {
    if (!n.IsDefined()) return Fail(parent, field, "missing");
    if (!n.IsSequence() || n.size() != size) {
      return Fail(n, field, "must be a list of " + std::to_string(size) + " numbers");
    }
    for (std::size_t i = 0; i < size; ++i) {
      const std::string f = field + "[" + std::to_string(i) + "]";
      if (!(positive ? Positive(n, n[i], f, &out[i]) : Number(n, n[i], f, &out[i]))) return false;
    }
    return true;
  }
  bool Text(const YAML::Node& n, const std::string& field, std::string* out) {
    if (!n.IsDefined()) return true;
    if (!n.IsScalar()) return Fail(n, field, "must be a string");
    *out = n.Scalar();
    return true;
  }
  bool Yaw(const YAML::Node& parent, const YAML::Node& n, const std::string& field, double* out) {
    double degrees = 0.0;
    if (n.IsDefined() && !Number(parent, n, field, &degrees)) return false;
    // A yaw beyond a full turn is a typo (1e308 would lose every digit of the angle in
    // sin/cos and drop the solid); one turn either way covers every orientation.
    if (!(std::abs(degrees) <= 360.0)) {
      std::ostringstream m;
      m << "= " << degrees << ": must be within [-360, 360] degrees";
      return Fail(n, field, m.str());
    }
    *out = degrees * std::numbers::pi / 180.0;
    return true;
  }
  // `box` (of an obstacle or surface) inside the world's bounds.
  bool Inside(const YAML::Node& at, const std::string& field, const Bounds& box,
              const Bounds& world) {
    const double tol =
        1e-9 * (1.0 + std::abs(world.max.x) + std::abs(world.max.y) + std::abs(world.max.z));
    const double lo[3] = {box.min.x, box.min.y, box.min.z},
                 hi[3] = {box.max.x, box.max.y, box.max.z};
    const double wlo[3] = {world.min.x, world.min.y, world.min.z},
                 whi[3] = {world.max.x, world.max.y, world.max.z};
    for (int a = 0; a < 3; ++a) {
      std::ostringstream m;
      if (lo[a] < wlo[a] - tol) {
        m << "reaches outside the bounds: "
          << "xyz"[a] << " = " << lo[a] << " < " << wlo[a];
      } else if (hi[a] > whi[a] + tol) {
        m << "reaches outside the bounds: "
          << "xyz"[a] << " = " << hi[a] << " > " << whi[a];
      }
      if (!m.str().empty()) return Fail(at, field, m.str());
    }
    return true;
  }

  bool Obstacle(const YAML::Node& n, const std::string& field, World* w) {
    if (!n.IsMap()) return Fail(n, field, "must be a mapping");
    const YAML::Node shape_node = n["shape"];
    if (!shape_node.IsDefined())
      return Fail(n, field + ".shape", "missing (valid: " + EnumValidValues<ShapeKind>() + ")");
    ShapeKind shape;
    std::string msg;
    if (!shape_node.IsScalar() || !EnumFromString(shape_node.Scalar(), &shape, &msg, "shape")) {
      return Fail(shape_node, field + ".shape",
                  shape_node.IsScalar() ? msg : "must be one of " + EnumValidValues<ShapeKind>());
    }
    if (shape == ShapeKind::kBox) {
      if (!Map(n, field, {"shape", "label", "center", "size", "yaw_degrees"})) return false;
      Box b;
      double c[3], s[3];
      if (!Text(n["label"], field + ".label", &b.label) ||
          !Vector(n, n["center"], field + ".center", 3, false, c) ||
          !Vector(n, n["size"], field + ".size", 3, true, s) ||
          !Yaw(n, n["yaw_degrees"], field + ".yaw_degrees", &b.yaw_in_radians)) {
        return false;
      }
      b.center = {c[0], c[1], c[2]};
      b.size = {s[0], s[1], s[2]};
      if (!Inside(n, field, BoundingBox(b), w->bounds)) return false;
      w->boxes.push_back(b);
    } else {
      if (!Map(n, field, {"shape", "label", "center", "radius", "height"})) return false;
      Cylinder cy;
      double c[3];
      if (!Text(n["label"], field + ".label", &cy.label) ||
          !Vector(n, n["center"], field + ".center", 3, false, c) ||
          !Positive(n, n["radius"], field + ".radius", &cy.radius) ||
          !Positive(n, n["height"], field + ".height", &cy.height)) {
        return false;
      }
      cy.center = {c[0], c[1], c[2]};
      if (!Inside(n, field, BoundingBox(cy), w->bounds)) return false;
      w->cylinders.push_back(cy);
    }
    return true;
  }

  bool SurfaceEntry(const YAML::Node& n, const std::string& field, World* w) {
    if (!Map(n, field, {"label", "center", "size", "yaw_degrees"})) return false;
    Surface s;
    double c[2], sz[2];
    if (!Text(n["label"], field + ".label", &s.label) ||
        !Vector(n, n["center"], field + ".center", 2, false, c) ||
        !Vector(n, n["size"], field + ".size", 2, true, sz) ||
        !Yaw(n, n["yaw_degrees"], field + ".yaw_degrees", &s.yaw_in_radians)) {
      return false;
    }
    s.center_x = c[0], s.center_y = c[1], s.size_x = sz[0], s.size_y = sz[1];
    // Its footprint as a zero-height box at the bottom of the bounds.
    Box footprint{"", {c[0], c[1], w->bounds.min.z}, {sz[0], sz[1], 0.0}, s.yaw_in_radians};
    if (!Inside(n, field, BoundingBox(footprint), w->bounds)) return false;
    w->surfaces.push_back(s);
    return true;
  }

  bool ParseRoot(const YAML::Node& root, World* w) {
    if (!root.IsDefined() || root.IsNull()) return Fail(root, "", "empty world file");
    if (!Map(root, "", {"name", "bounds", "ground", "obstacles", "surfaces"})) return false;
    if (!Text(root["name"], "name", &w->name)) return false;
    const YAML::Node b = root["bounds"];
    if (!b.IsDefined()) return Fail(root, "bounds", "missing ({min: [x, y, z], max: [x, y, z]})");
    if (!Map(b, "bounds", {"min", "max"})) return false;
    double lo[3], hi[3];
    if (!Vector(b, b["min"], "bounds.min", 3, false, lo) ||
        !Vector(b, b["max"], "bounds.max", 3, false, hi)) {
      return false;
    }
    for (int a = 0; a < 3; ++a) {
      if (!(hi[a] > lo[a])) {
        std::ostringstream m;
        m << "max "
          << "xyz"[a] << " = " << hi[a] << " must be > min " << lo[a];
        return Fail(b["max"], "bounds.max", m.str());
      }
    }
    w->bounds = {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
    const YAML::Node g = root["ground"];
    if (g.IsDefined()) {
      if (!Map(g, "ground", {"height"})) return false;
      w->ground.present = true;
      if (!Number(g, g["height"], "ground.height", &w->ground.height_in_meters)) return false;
      if (w->ground.height_in_meters < lo[2] || w->ground.height_in_meters > hi[2]) {
        return Fail(g["height"], "ground.height", "must lie within the bounds' z range");
      }
    }
    for (const char* list : {"obstacles", "surfaces"}) {
      const YAML::Node seq = root[list];
      if (!seq.IsDefined() || seq.IsNull()) continue;
      if (!seq.IsSequence()) return Fail(seq, list, "must be a list");
      for (std::size_t i = 0; i < seq.size(); ++i) {
        const std::string field = std::string(list) + "[" + std::to_string(i) + "]";
        const bool ok =
            list[0] == 'o' ? Obstacle(seq[i], field, w) : SurfaceEntry(seq[i], field, w);
        if (!ok) return false;
      }
    }
    return true;
  }

 private:
  std::string source_;
  std::string* error_;
};

}  // namespace

bool ParseWorld(const std::string& text, const std::string& source, World* out,
                std::string* error) {
  std::string scratch;
  if (error == nullptr) error = &scratch;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    *error = source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg;
    return false;
  }
  World w;
  w.source = source;
  Parser p(source, error);
  try {
    if (!p.ParseRoot(root, &w)) return false;
  } catch (const YAML::Exception& e) {
    *error = source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg;
    return false;
  }
  *out = std::move(w);
  return true;
}

bool LoadWorldFile(const std::string& path, World* out, std::string* error) {
  // Bounded: a device is refused and a pipe read only up to a limit (core/io/input_file.h).
  std::string text;
  if (!ReadInputFile(path, &text, error)) return false;
  return ParseWorld(text, path, out, error);
}

std::vector<std::string> BuiltinWorldNames() {
  std::vector<std::string> names;
  for (const internal::BuiltinWorld& w : internal::BuiltinWorlds()) names.emplace_back(w.name);
  return names;
}

bool LoadBuiltinWorld(const std::string& name, World* out, std::string* error) {
  for (const internal::BuiltinWorld& w : internal::BuiltinWorlds()) {
    if (w.name == name) return ParseWorld(std::string(w.text), std::string(w.source), out, error);
  }
  if (error) {
    std::string valid;
    for (const std::string& n : BuiltinWorldNames()) valid += (valid.empty() ? "" : ", ") + n;
    *error = "unknown built-in world '" + name + "' (valid: " + valid + ")";
  }
  return false;
}

bool LoadWorld(const std::string& name_or_path, World* out, std::string* error) {
  for (const internal::BuiltinWorld& w : internal::BuiltinWorlds()) {
    if (w.name == name_or_path) return LoadBuiltinWorld(name_or_path, out, error);
  }
  if (name_or_path.find('/') == std::string::npos && name_or_path.find('.') == std::string::npos) {
    return LoadBuiltinWorld(name_or_path, out, error);  // looks like a name: list the valid ones
  }
  return LoadWorldFile(name_or_path, out, error);
}

}  // namespace riskplan::maps
