// The world files of maps/worlds/, compiled into the library (maps/CMakeLists.txt generates the
// definition from the YAML files at configure time), so built-in worlds load by name anywhere.
#pragma once

#include <string_view>
#include <vector>

namespace riskplan::maps::internal {

struct BuiltinWorld {
  std::string_view name;    // the file name without .yaml
  std::string_view source;  // "maps/worlds/<name>.yaml", for messages
  std::string_view text;
};

const std::vector<BuiltinWorld>& BuiltinWorlds();

}  // namespace riskplan::maps::internal
