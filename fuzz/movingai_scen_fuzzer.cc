// MovingAI 2-D (.map.scen) and 3-D (.3dscen) scenario files (core/io/movingai.h).
#include "fuzz/fuzz_input.h"
#include "riskplan/core/io/movingai.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = riskplan::fuzz::WriteInput(data, size, ".scen");
  riskplan::MovingAiScenarioFile scen;
  std::string error;
  const bool ok = riskplan::LoadMovingAiScenarios(path, &scen, &error);
  riskplan::fuzz::CheckError(ok, error);
  if (ok) {
    // The check against a small map must not crash either (it is what `scenarios` runs next).
    const riskplan::GridGeometry geometry(8, 8, scen.dimensions == 3 ? 8 : 1, 1.0);
    std::string fit_error;
    riskplan::fuzz::CheckError(riskplan::CheckScenariosFitMap(scen, path, geometry, &fit_error),
                               fit_error);
  }
  return 0;
}
