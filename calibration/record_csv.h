// A documented CSV of traversal records, the calibration's own input format until the simulator's
// flight-log reader (flightlog/flight_log.h) is used directly. Format version 1:
//
//   riskplan-records,1
//   flight,occupancy,neighbourhood,unknown,altitude_in_meters,crashed
//   0,0.01,0.97,0,2.5,0
//   ...
//
// Lines starting with '#' and empty lines are ignored anywhere. The first other line names the
// format and its version; the second is the column header, exactly as above. Then one record per
// line: flight id (integer), occupancy in [0, 1], neighbourhood sum >= 0, unknown 0/1, altitude of
// the cell centre in metres, crashed 0/1 (calibration/records.h).
//
// Reading is lenient where the rest stays valid: a last line without its newline (a truncated
// file) is dropped, and so is a line with the wrong number of fields or a NaN / out-of-range
// feature; every drop is counted and the first few are named by file and line. Truncation is
// censoring (records.h), so the complete records before it are kept. Fatal (no records from the
// file): cannot open, missing or unknown format line, wrong column header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "riskplan/calibration/records.h"

namespace riskplan::calibration {

inline constexpr int kRecordCsvFormatVersion = 1;

struct RecordFileReport {
  std::string path;
  int format_version = 0;
  std::int64_t records = 0;  // kept
  std::int64_t dropped_lines = 0;
  bool truncated = false;             // last line without newline (dropped)
  std::vector<std::string> messages;  // "path:line: why", the first few drops
};

// Appends the file's records to *records (flight ids as in the file). False on a fatal error
// (*error names the file and line), with nothing appended.
bool ReadRecordCsv(const std::string& path, std::vector<TraversalRecord>* records,
                   RecordFileReport* report, std::string* error);

// Reads several files; flight ids are made distinct across files (file index in the high 32
// bits). All files must have the same format version. False if any file is fatal.
bool ReadRecordCsvFiles(const std::vector<std::string>& paths,
                        std::vector<TraversalRecord>* records,
                        std::vector<RecordFileReport>* reports, std::string* error);

// Writes records in format 1 (atomically: temporary file + rename).
bool WriteRecordCsv(const std::string& path, const std::vector<TraversalRecord>& records,
                    std::string* error);

}  // namespace riskplan::calibration
