// World files (YAML). Lengths in metres, angles in degrees, x east, y north, z up:
//
//   name: default                                  # optional
//   bounds: {min: [0, 0, 0], max: [80, 80, 25]}    # required, max > min on every axis
//   ground: {height: 0}                            # optional: everything below is solid
//   obstacles:                                     # optional
//     - {shape: box, label: office, center: [20, 60, 5], size: [20, 12, 10], yaw_degrees: 0}
//     - {shape: cylinder, label: tree, center: [44, 44, 1.5], radius: 0.25, height: 3}
//   surfaces:                                      # optional, flat and non-colliding
//     - {label: street, center: [40, 20], size: [80, 8], yaw_degrees: 0}
//
// `center` is the middle of the solid (a box's or cylinder's mid-height); `label` and
// `yaw_degrees` (within +-360) are optional. Every error names the source, the line and the field,
// e.g. "my_world.yaml:12: obstacles[3].size[1] = -2: must be > 0". Errors: YAML syntax,
// unknown keys, unknown shapes (listing the valid ones), missing fields, non-numbers, NaN or
// infinite values, non-positive sizes, and obstacles or surfaces reaching outside the bounds.
#pragma once

#include <string>
#include <vector>

#include "riskplan/maps/world.h"

namespace riskplan::maps {

// Parses `text`; `source` names it in messages (a path or "<built-in default>").
bool ParseWorld(const std::string& text, const std::string& source, World* out, std::string* error);
bool LoadWorldFile(const std::string& path, World* out, std::string* error);

// The worlds shipped in maps/worlds/*.yaml (compiled in): "default" (thesis ch. 6.1, fig. 6.1)
// and "two-houses" (fig. 6.4).
std::vector<std::string> BuiltinWorldNames();
bool LoadBuiltinWorld(const std::string& name, World* out, std::string* error);
// A built-in world by name, or else a world file by path.
bool LoadWorld(const std::string& name_or_path, World* out, std::string* error);

}  // namespace riskplan::maps
