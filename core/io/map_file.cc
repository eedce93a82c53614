#include "riskplan/core/io/map_file.h"

#include "riskplan/core/io/internal/text_file.h"
#include "riskplan/core/io/movingai.h"
#include "riskplan/core/io/voxel_map_file.h"

namespace riskplan {

bool DetectMapFormat(const std::string& path, MapFormat* format, std::string* error) {
  internal::TextFile file;
  if (!file.Open(path, error)) return false;
  std::string_view line;
  const bool any = file.NextLine(&line);
  const auto f = internal::SplitBlanks(any ? line : std::string_view());
  if (!f.empty() && f[0] == "type") {
    *format = MapFormat::kMovingAi2D;
  } else if (!f.empty() && f[0] == "voxel") {
    *format = MapFormat::kMovingAi3D;
  } else if (!f.empty() && f[0] == kVoxelMapMagic) {
    *format = MapFormat::kVoxelMap;
  } else {
    return file.FailAt(error, 1,
                       std::string("not a map file: the first line is ") +
                           (any ? internal::Quote(line) : std::string("missing (empty file)")) +
                           " (expected 'type octile', 'voxel X Y Z' or '" + kVoxelMapMagic +
                           " 1')");
  }
  return true;
}

bool LoadMap(const std::string& path, VoxelGrid* out, MapFormat* format, std::string* error) {
  MapFormat f;
  if (!DetectMapFormat(path, &f, error)) return false;
  if (format != nullptr) *format = f;
  switch (f) {
    case MapFormat::kMovingAi2D:
      return LoadMovingAiMap(path, out, error);
    case MapFormat::kMovingAi3D:
      return LoadMovingAi3DMap(path, out, error);
    case MapFormat::kVoxelMap:
      return LoadVoxelMap(path, out, error);
  }
  return false;
}

}  // namespace riskplan
