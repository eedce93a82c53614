// riskplan .voxmap files (core/io/voxel_map_file.h), through their own loader.
#include "fuzz/fuzz_input.h"
#include "riskplan/core/io/voxel_map_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = riskplan::fuzz::WriteInput(data, size, ".voxmap");
  riskplan::VoxelGrid grid;
  std::string error;
  riskplan::fuzz::CheckError(riskplan::LoadVoxelMap(path, &grid, &error), error);
  return 0;
}
