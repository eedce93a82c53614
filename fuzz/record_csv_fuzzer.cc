// Traversal-record CSV files (calibration/record_csv.h), as `riskplan calibrate --logs` reads them.
#include <vector>

#include "fuzz/fuzz_input.h"
#include "riskplan/calibration/record_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = riskplan::fuzz::WriteInput(data, size, ".csv");
  std::vector<riskplan::calibration::TraversalRecord> records;
  riskplan::calibration::RecordFileReport report;
  std::string error;
  riskplan::fuzz::CheckError(riskplan::calibration::ReadRecordCsv(path, &records, &report, &error),
                             error);
  return 0;
}
