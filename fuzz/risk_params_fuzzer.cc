// Fitted risk-parameter YAML files (calibration/risk_params_io.h), as `riskplan fly
// --risk-params` reads them.
#include "fuzz/fuzz_input.h"
#include "riskplan/calibration/risk_params_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = riskplan::fuzz::WriteInput(data, size, ".yaml");
  riskplan::RiskModelOptions options;
  std::string error;
  const bool ok = riskplan::calibration::LoadRiskParams(path, &options, &error);
  riskplan::fuzz::CheckError(ok, error);
  return 0;
}
