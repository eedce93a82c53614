// World YAML files (maps/world_file.h), parsed from memory.
#include <string>

#include "fuzz/fuzz_input.h"
#include "riskplan/maps/world_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  riskplan::maps::World world;
  std::string error;
  riskplan::fuzz::CheckError(riskplan::maps::ParseWorld(text, "fuzz.yaml", &world, &error), error);
  return 0;
}
