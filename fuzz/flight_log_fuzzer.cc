// Simulator flight logs (flightlog/flight_log.h), parsed from memory.
#include <string_view>

#include "fuzz/fuzz_input.h"
#include "riskplan/flightlog/flight_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  riskplan::sim::FlightLog log;
  std::string error;
  riskplan::fuzz::CheckError(riskplan::sim::ParseFlightLog(text, "fuzz.log", &log, &error), error);
  return 0;
}
