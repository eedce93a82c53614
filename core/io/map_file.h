// One entry point for every map file format the planners read: the MovingAI 2-D and 3-D maps
// (core/io/movingai.h) and the riskplan voxel map (core/io/voxel_map_file.h). The format
// is recognised by the file's first line, not its name, so a renamed file still loads.
#pragma once

#include <array>
#include <string>
#include <utility>

#include "riskplan/core/enum_names.h"
#include "riskplan/core/voxel_grid.h"

namespace riskplan {

enum class MapFormat {
  kMovingAi2D,  // "type octile" ... (.map)
  kMovingAi3D,  // "voxel X Y Z" ... (.3dmap)
  kVoxelMap,    // "riskplan-voxmap 1" ... (.voxmap)
};
template <>
struct EnumNames<MapFormat> {
  static constexpr std::array<std::pair<MapFormat, std::string_view>, 3> kNames{
      {{MapFormat::kMovingAi2D, "movingai-2d"},
       {MapFormat::kMovingAi3D, "movingai-3d"},
       {MapFormat::kVoxelMap, "voxmap"}}};
};

// Reads the first line of `path`. Errors: "path: cannot open: ..." or "path:1: not a map file
// ...: the first line ... (expected 'type octile', 'voxel X Y Z' or 'riskplan-voxmap 1')".
bool DetectMapFormat(const std::string& path, MapFormat* format, std::string* error);

// Detects the format and loads the map; `format` may be null.
bool LoadMap(const std::string& path, VoxelGrid* out, MapFormat* format, std::string* error);

}  // namespace riskplan
