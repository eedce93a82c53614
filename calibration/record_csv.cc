#include "riskplan/calibration/record_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/input_file.h"

namespace riskplan::calibration {
namespace {

// A line quoted for a message: at most 40 bytes, bytes outside printable ASCII as \xNN, so a
// binary file given as records never sends control codes to the terminal.
std::string QuoteForMessage(const std::string& line) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "'";
  for (std::size_t i = 0; i < line.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out + (line.size() > 40 ? "'..." : "'");
}

constexpr const char* kFormatName = "riskplan-records";
constexpr const char* kHeader = "flight,occupancy,neighbourhood,unknown,altitude_in_meters,crashed";
constexpr std::size_t kMaxMessages = 5;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool ParseDouble(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno == 0;
}

bool ParseInt(const std::string& s, std::int64_t* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0;
}

bool ParseFlag(const std::string& s, bool* v) {
  if (s == "0" || s == "1") {
    *v = s == "1";
    return true;
  }
  return false;
}

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

bool ReadRecordCsv(const std::string& path, std::vector<TraversalRecord>* records,
                   RecordFileReport* report, std::string* error) {
  *report = RecordFileReport{};
  report->path = path;
  // Bounded: a device is refused and a pipe read only up to a limit (core/io/input_file.h).
  std::string text;
  if (!ReadInputFile(path, &text, error)) return false;
  if (text.empty()) {
    if (error) *error = path + ": empty file (no format line '" + kFormatName + ",1')";
    return false;
  }
  std::vector<TraversalRecord> out;
  std::size_t pos = 0;
  std::int64_t line_number = 0;
  int stage = 0;  // 0: format line, 1: header, 2: records
  auto drop = [&](std::int64_t line, const std::string& why) {
    ++report->dropped_lines;
    if (report->messages.size() < kMaxMessages) {
      report->messages.push_back(path + ":" + std::to_string(line) + ": " + why);
    }
  };
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool complete = end != std::string::npos;
    if (!complete) end = text.size();
    const std::string line = Trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    if (stage == 0) {
      const std::vector<std::string> f = Split(line);
      std::int64_t version = 0;
      if (f.size() != 2 || f[0] != kFormatName || !ParseInt(f[1], &version)) {
        if (error) {
          *error = path + ":" + std::to_string(line_number) + ": expected the format line '" +
                   kFormatName + "," + std::to_string(kRecordCsvFormatVersion) + "', got " +
                   QuoteForMessage(line);
        }
        return false;
      }
      if (version != kRecordCsvFormatVersion) {
        if (error) {
          *error = path + ":" + std::to_string(line_number) + ": format version " +
                   std::to_string(version) + " is not supported (this build reads version " +
                   std::to_string(kRecordCsvFormatVersion) + ")";
        }
        return false;
      }
      report->format_version = static_cast<int>(version);
      stage = 1;
      continue;
    }
    if (stage == 1) {
      if (line != kHeader) {
        if (error) {
          *error = path + ":" + std::to_string(line_number) + ": expected the header '" + kHeader +
                   "', got " + QuoteForMessage(line);
        }
        return false;
      }
      stage = 2;
      continue;
    }
    if (!complete) {
      report->truncated = true;
      drop(line_number, "last line has no newline (truncated file): dropped");
      break;
    }
    const std::vector<std::string> f = Split(line);
    if (f.size() != 6) {
      drop(line_number, "expected 6 fields, got " + std::to_string(f.size()));
      continue;
    }
    TraversalRecord r;
    std::int64_t flight = 0;
    if (!ParseInt(f[0], &flight) || !ParseDouble(f[1], &r.occupancy) ||
        !ParseDouble(f[2], &r.neighbourhood) || !ParseFlag(f[3], &r.unknown) ||
        !ParseDouble(f[4], &r.altitude_in_meters) || !ParseFlag(f[5], &r.crashed)) {
      drop(line_number, "unparsable field in " + QuoteForMessage(line));
      continue;
    }
    r.flight = flight;
    std::string why;
    if (!ValidateRecords({r}, &why)) {
      drop(line_number, why.substr(why.find(':') + 2));
      continue;
    }
    out.push_back(r);
  }
  if (stage < 2) {
    if (error)
      *error =
          path + ": no column header (file ends after line " + std::to_string(line_number) + ")";
    return false;
  }
  report->records = static_cast<std::int64_t>(out.size());
  records->insert(records->end(), out.begin(), out.end());
  return true;
}

bool ReadRecordCsvFiles(const std::vector<std::string>& paths,
                        std::vector<TraversalRecord>* records,
                        std::vector<RecordFileReport>* reports, std::string* error) {
  std::vector<TraversalRecord> all;
  reports->clear();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::vector<TraversalRecord> one;
    RecordFileReport report;
    if (!ReadRecordCsv(paths[i], &one, &report, error)) return false;
    if (!reports->empty() && report.format_version != reports->front().format_version) {
      if (error) {
        *error = paths[i] + ": format version " + std::to_string(report.format_version) +
                 " differs from " + reports->front().path + "'s version " +
                 std::to_string(reports->front().format_version) + "; mixed versions are refused";
      }
      return false;
    }
    for (TraversalRecord& r : one) {
      r.flight = static_cast<std::int64_t>((static_cast<std::uint64_t>(i) << 32) |
                                           (static_cast<std::uint64_t>(r.flight) & 0xffffffffu));
    }
    all.insert(all.end(), one.begin(), one.end());
    reports->push_back(report);
  }
  records->insert(records->end(), all.begin(), all.end());
  return true;
}

bool WriteRecordCsv(const std::string& path, const std::vector<TraversalRecord>& records,
                    std::string* error) {
  std::ostringstream out;
  out.precision(17);
  out << "# riskplan traversal records (calibration/record_csv.h)\n";
  out << kFormatName << "," << kRecordCsvFormatVersion << "\n" << kHeader << "\n";
  for (const TraversalRecord& r : records) {
    out << r.flight << "," << r.occupancy << "," << r.neighbourhood << "," << (r.unknown ? 1 : 0)
        << "," << r.altitude_in_meters << "," << (r.crashed ? 1 : 0) << "\n";
  }
  return WriteFileAtomically(path, out.str(), error);
}

}  // namespace riskplan::calibration
