// MovingAI 2-D and 3-D maps and riskplan .voxmap files, as `riskplan plan --map` reads them
// (the format is told apart by the first line, core/io/map_file.h).
#include "fuzz/fuzz_input.h"
#include "riskplan/core/io/map_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = riskplan::fuzz::WriteInput(data, size, ".map");
  riskplan::VoxelGrid grid;
  riskplan::MapFormat format;
  std::string error;
  const bool ok = riskplan::LoadMap(path, &grid, &format, &error);
  riskplan::fuzz::CheckError(ok, error);
  if (ok && grid.geometry().NumCells() <= 0) __builtin_trap();
  return 0;
}
