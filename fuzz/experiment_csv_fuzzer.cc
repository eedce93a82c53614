// Experiment result CSVs (framework/experiment.h ReadCsvTable), as `riskplan experiment merge`
// reads each shard's tables; the typed accessors run over every column as a summary would.
#include <exception>

#include "fuzz/fuzz_input.h"
#include "riskplan/framework/experiment.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = riskplan::fuzz::WriteInput(data, size, ".csv");
  try {
    const riskplan::experiments::CsvTable table = riskplan::experiments::ReadCsvTable(path);
    for (const std::string& column : table.header) {
      try {
        (void)table.Numbers(column);
      } catch (const std::runtime_error&) {
      }
      (void)table.Strings(column);
    }
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
  }
  return 0;
}
