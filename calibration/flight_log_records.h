// Flight logs (flightlog/flight_log.h, "riskplan-flight-log" version 1) -> traversal records.
//
// One log is one mission, and a crash ends it (sim/mission.h). Every `cell` record (entering a
// planning cell, with the map's belief then: known, occupancy, neighbourhood sum, centre
// altitude) becomes a TraversalRecord; the cell the vehicle was in at the `crash` record's time
// (the last cell entered at or before it) is marked crashed, and cells logged after the crash are
// dropped. A log without crash is censored: all its cells survived. A log without its `end` record
// (a killed run) or with a truncated last line keeps its complete records — censoring at the cut
// (records.h) — and says so. A cell with a NaN or out-of-range feature is dropped and reported
// (with the crash, if it is the crash cell: the flight is then censored there).
//
// Available when the build has the simulator's reader (RISKPLAN_CALIBRATION_HAVE_SIM, set by
// calibration/CMakeLists.txt); otherwise the functions report that they are not built in.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "riskplan/calibration/records.h"

namespace riskplan::calibration {

struct FlightLogFileReport {
  std::string path;
  int format_version = 0;
  std::int64_t records = 0;  // cell traversals kept
  std::int64_t crashes = 0;  // crash records matched to a cell
  std::int64_t dropped_after_crash = 0;
  std::int64_t dropped_invalid = 0;  // cells with a NaN or out-of-range feature
  bool truncated = false;
  bool complete = false;  // `end` record present
  // The first crash record, as logged (empty attribution and NaN numbers without one): why it
  // crashed (sim/crash_attribution.h), what it hit, at what altitude and how far from the plan.
  std::string crash_attribution;
  std::string crash_nearest;
  double crash_altitude_in_meters = std::numeric_limits<double>::quiet_NaN();
  double crash_cross_track_in_meters = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> messages;  // integrity report, reader warnings, drops
};

// True if the file starts with the flight-log magic line (cheap probe, no parse).
bool LooksLikeFlightLog(const std::string& path);

// Reads one flight log; the flight id of its records is `flight`. False on a fatal reader error
// (*error names the file and line), or when the simulator reader is not built in.
bool ReadFlightLogRecords(const std::string& path, std::int64_t flight,
                          std::vector<TraversalRecord>* records, FlightLogFileReport* report,
                          std::string* error);

}  // namespace riskplan::calibration
