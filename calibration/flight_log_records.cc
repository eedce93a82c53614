#include "riskplan/calibration/flight_log_records.h"

#include <cmath>
#include <fstream>
#include <string_view>

#ifdef RISKPLAN_CALIBRATION_HAVE_SIM
#include "riskplan/flightlog/flight_log.h"
#endif

namespace riskplan::calibration {

bool LooksLikeFlightLog(const std::string& path) {
  // Only the magic's length is read, so a device or a file without newlines is not read whole.
  constexpr std::string_view kMagic = "riskplan-flight-log";
  std::ifstream in(path, std::ios::binary);
  std::string first(kMagic.size(), '\0');
  if (!in.read(first.data(), static_cast<std::streamsize>(first.size()))) return false;
  return first == kMagic;
}

bool ReadFlightLogRecords(const std::string& path, std::int64_t flight,
                          std::vector<TraversalRecord>* records, FlightLogFileReport* report,
                          std::string* error) {
  *report = FlightLogFileReport{};
  report->path = path;
#ifndef RISKPLAN_CALIBRATION_HAVE_SIM
  (void)flight;
  (void)records;
  if (error) {
    *error = path +
             ": a simulator flight log, but this build has no flight-log reader "
             "(sim/flight_log.h); convert it to a record CSV (calibration/record_csv.h)";
  }
  return false;
#else
  sim::FlightLog log;
  if (!sim::ReadFlightLog(path, &log, error)) return false;
  report->format_version = log.version;
  report->truncated = log.truncated;
  report->complete = log.complete;
  const std::string integrity = log.IntegrityReport();
  if (!integrity.empty()) report->messages.push_back(path + ": " + integrity);
  for (const std::string& w : log.warnings) report->messages.push_back(w);

  const std::vector<sim::CellRecord> cells = log.Cells();
  const std::vector<sim::CrashRecord> crashes = log.Crashes();
  std::vector<TraversalRecord> out;
  out.reserve(cells.size());
  // The mission ends at its first crash; cells are in time order. A cell with a non-finite or
  // out-of-range feature is dropped and reported (as the record CSV drops such lines); when it is
  // the crash cell, the crash goes with it and the flight is censored there.
  const bool crashed = !crashes.empty();
  const double crash_time = crashed ? crashes.front().time_s : 0.0;
  if (crashed) {
    const sim::CrashRecord& first = crashes.front();
    report->crash_attribution = first.attribution;
    report->crash_nearest = first.nearest;
    report->crash_altitude_in_meters = first.z_m;
    report->crash_cross_track_in_meters = first.cross_track_m;
  }
  bool crash_cell_valid = false;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const sim::CellRecord& c = cells[i];
    if (crashed && c.time_s > crash_time) {
      ++report->dropped_after_crash;
      continue;
    }
    TraversalRecord r;
    r.flight = flight;
    r.unknown = !c.known;
    r.occupancy = c.known ? c.occupancy : 0.0;
    r.neighbourhood = c.neighbourhood;
    r.altitude_in_meters = c.altitude_m;
    std::string why;
    if (!ValidateRecords({r}, &why) || !std::isfinite(c.time_s)) {
      ++report->dropped_invalid;
      report->messages.push_back(path + ": cell record " + std::to_string(i + 1) +
                                 " (t = " + std::to_string(c.time_s) + " s) dropped: " +
                                 (std::isfinite(c.time_s) ? why.substr(why.find(':') + 1)
                                                          : std::string(" time is not finite")));
      crash_cell_valid = false;
      continue;
    }
    crash_cell_valid = true;
    out.push_back(r);
  }
  if (crashed) {
    if (out.empty()) {
      report->messages.push_back(path + ": crash at t = " + std::to_string(crash_time) +
                                 " s before any cell record: the crash is not used");
    } else if (!crash_cell_valid) {
      report->messages.push_back(path +
                                 ": the crash cell was dropped (invalid features): the "
                                 "crash is not used, the flight is censored there");
    } else {
      out.back().crashed = true;
      report->crashes = 1;
    }
    if (crashes.size() > 1) {
      report->messages.push_back(path + ": " + std::to_string(crashes.size()) +
                                 " crash records; only the first (which ends the mission) is used");
    }
  }
  if (report->dropped_after_crash > 0) {
    report->messages.push_back(path + ": " + std::to_string(report->dropped_after_crash) +
                               " cell record(s) after the crash dropped");
  }
  std::string why;
  if (!ValidateRecords(out, &why)) {
    if (error) *error = path + ": " + why;
    return false;
  }
  report->records = static_cast<std::int64_t>(out.size());
  records->insert(records->end(), out.begin(), out.end());
  return true;
#endif
}

}  // namespace riskplan::calibration
