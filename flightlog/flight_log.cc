#include "riskplan/flightlog/flight_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <variant>

#include "riskplan/core/io/input_file.h"

namespace riskplan::sim {
namespace {

// One field of a record type: its name in the file, the struct member, and for doubles the
// number of decimals printed (the format's fixed precision, chosen per unit: 0.1 mm, 1e-5 rad...).
template <class R>
struct FieldDef {
  const char* name;
  std::variant<double R::*, int R::*, long long R::*, bool R::*, std::string R::*> member;
  int decimals = 0;
};

template <class R>
struct Schema;

#define RP_D(R, f, dec) \
  FieldDef<R> { #f, &R::f, dec }
#define RP_F(R, f) \
  FieldDef<R> { #f, &R::f, 0 }

template <>
struct Schema<BoxRecord> {
  static constexpr const char* kType = "box";
  static const std::vector<FieldDef<BoxRecord>>& Fields() {
    using R = BoxRecord;
    static const std::vector<FieldDef<R>> f{RP_F(R, label),   RP_D(R, cx_m, 4),   RP_D(R, cy_m, 4),
                                            RP_D(R, cz_m, 4), RP_D(R, sx_m, 4),   RP_D(R, sy_m, 4),
                                            RP_D(R, sz_m, 4), RP_D(R, yaw_rad, 6)};
    return f;
  }
};
template <>
struct Schema<CylinderRecord> {
  static constexpr const char* kType = "cylinder";
  static const std::vector<FieldDef<CylinderRecord>>& Fields() {
    using R = CylinderRecord;
    static const std::vector<FieldDef<R>> f{RP_F(R, label),       RP_D(R, base_x_m, 4),
                                            RP_D(R, base_y_m, 4), RP_D(R, base_z_m, 4),
                                            RP_D(R, radius_m, 4), RP_D(R, height_m, 4)};
    return f;
  }
};
template <>
struct Schema<SurfaceRecord> {
  static constexpr const char* kType = "surface";
  static const std::vector<FieldDef<SurfaceRecord>>& Fields() {
    using R = SurfaceRecord;
    static const std::vector<FieldDef<R>> f{RP_F(R, label),   RP_D(R, cx_m, 4),
                                            RP_D(R, cy_m, 4), RP_D(R, sx_m, 4),
                                            RP_D(R, sy_m, 4), RP_D(R, yaw_rad, 6)};
    return f;
  }
};
template <>
struct Schema<GoalRecord> {
  static constexpr const char* kType = "goal";
  static const std::vector<FieldDef<GoalRecord>>& Fields() {
    using R = GoalRecord;
    static const std::vector<FieldDef<R>> f{RP_F(R, goal), RP_D(R, x_m, 4), RP_D(R, y_m, 4),
                                            RP_D(R, z_m, 4)};
    return f;
  }
};
template <>
struct Schema<StateRecord> {
  static constexpr const char* kType = "state";
  static const std::vector<FieldDef<StateRecord>>& Fields() {
    using R = StateRecord;
    static const std::vector<FieldDef<R>> f{
        RP_D(R, time_s, 6),    RP_D(R, x_m, 4),        RP_D(R, y_m, 4),
        RP_D(R, z_m, 4),       RP_D(R, vx_mps, 4),     RP_D(R, vy_mps, 4),
        RP_D(R, vz_mps, 4),    RP_D(R, roll_rad, 5),   RP_D(R, pitch_rad, 5),
        RP_D(R, yaw_rad, 5),   RP_D(R, sp_x_m, 4),     RP_D(R, sp_y_m, 4),
        RP_D(R, sp_z_m, 4),    RP_D(R, sp_vx_mps, 4),  RP_D(R, sp_vy_mps, 4),
        RP_D(R, sp_vz_mps, 4), RP_D(R, sp_yaw_rad, 5), RP_F(R, goal),
        RP_F(R, cell_x),       RP_F(R, cell_y),        RP_F(R, cell_z),
        RP_F(R, known),        RP_D(R, occupancy, 6),  RP_D(R, neighbourhood, 6),
        RP_F(R, band),         RP_D(R, risk, 6),       RP_D(R, hull_distance_m, 4),
        RP_D(R, power_w, 3),   RP_D(R, energy_j, 3)};
    return f;
  }
};
template <>
struct Schema<CellRecord> {
  static constexpr const char* kType = "cell";
  static const std::vector<FieldDef<CellRecord>>& Fields() {
    using R = CellRecord;
    static const std::vector<FieldDef<R>> f{
        RP_D(R, time_s, 6),     RP_F(R, goal),  RP_F(R, cell_x),       RP_F(R, cell_y),
        RP_F(R, cell_z),        RP_F(R, known), RP_D(R, occupancy, 6), RP_D(R, neighbourhood, 6),
        RP_D(R, altitude_m, 4), RP_F(R, band),  RP_D(R, risk, 6),      RP_F(R, truth_occupied)};
    return f;
  }
};
template <>
struct Schema<PlanRecord> {
  static constexpr const char* kType = "plan";
  static const std::vector<FieldDef<PlanRecord>>& Fields() {
    using R = PlanRecord;
    static const std::vector<FieldDef<R>> f{RP_D(R, time_s, 6),        RP_F(R, goal),
                                            RP_F(R, trigger),          RP_F(R, status),
                                            RP_D(R, cost, 4),          RP_F(R, expansions),
                                            RP_F(R, path_cells),       RP_F(R, waypoints),
                                            RP_F(R, start_repaired),   RP_F(R, goal_repaired),
                                            RP_D(R, wall_latency_s, 6)};
    return f;
  }
};
template <>
struct Schema<GoalEventRecord> {
  static constexpr const char* kType = "goal_event";
  static const std::vector<FieldDef<GoalEventRecord>>& Fields() {
    using R = GoalEventRecord;
    static const std::vector<FieldDef<R>> f{
        RP_D(R, time_s, 6),     RP_F(R, goal),        RP_F(R, outcome),
        RP_D(R, duration_s, 6), RP_D(R, energy_j, 3), RP_D(R, distance_m, 4),
        RP_F(R, plans),         RP_F(R, expansions),  RP_D(R, first_plan_cost, 4)};
    return f;
  }
};
template <>
struct Schema<CrashRecord> {
  static constexpr const char* kType = "crash";
  static const std::vector<FieldDef<CrashRecord>>& Fields() {
    using R = CrashRecord;
    static const std::vector<FieldDef<R>> f{RP_D(R, time_s, 6),
                                            RP_F(R, goal),
                                            RP_F(R, cause),
                                            RP_D(R, x_m, 4),
                                            RP_D(R, y_m, 4),
                                            RP_D(R, z_m, 4),
                                            RP_D(R, hull_distance_m, 4),
                                            RP_F(R, nearest),
                                            RP_F(R, attribution),
                                            RP_F(R, obstacle_observed),
                                            RP_F(R, path_legal),
                                            RP_D(R, cross_track_m, 4)};
    return f;
  }
};
template <>
struct Schema<EndRecord> {
  static constexpr const char* kType = "end";
  static const std::vector<FieldDef<EndRecord>>& Fields() {
    using R = EndRecord;
    static const std::vector<FieldDef<R>> f{RP_D(R, time_s, 6),
                                            RP_F(R, status),
                                            RP_F(R, goals_reached),
                                            RP_F(R, goals_total),
                                            RP_F(R, crashes),
                                            RP_D(R, energy_j, 3),
                                            RP_D(R, distance_m, 4),
                                            RP_F(R, expansions),
                                            RP_F(R, plans),
                                            RP_D(R, wall_time_s, 3),
                                            RP_D(R, wall_real_time_factor, 2),
                                            RP_D(R, wall_cpu_time_s, 3),
                                            RP_D(R, wall_cpu_real_time_factor, 2)};
    return f;
  }
};

#undef RP_D
#undef RP_F

void AppendFixed(std::string* out, double v, int decimals) {
  if (!std::isfinite(v)) {
    *out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  // "-0.000" and "0.000" print the same value; keep one spelling.
  if (n > 1 && buf[0] == '-') {
    bool zero = true;
    for (int i = 1; i < n; ++i) zero &= buf[i] == '0' || buf[i] == '.';
    if (zero) {
      out->append(buf + 1, static_cast<std::size_t>(n - 1));
      return;
    }
  }
  out->append(buf, static_cast<std::size_t>(n));
}

template <class R>
std::string FormatRecord(const R& r) {
  std::string line = Schema<R>::kType;
  for (const FieldDef<R>& f : Schema<R>::Fields()) {
    line += '\t';
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(r.*member)>;
          if constexpr (std::is_same_v<T, double>) {
            AppendFixed(&line, r.*member, f.decimals);
          } else if constexpr (std::is_same_v<T, bool>) {
            line += (r.*member) ? '1' : '0';
          } else if constexpr (std::is_same_v<T, std::string>) {
            line += EscapeField(r.*member);
          } else {
            line += std::to_string(r.*member);
          }
        },
        f.member);
  }
  line += '\n';
  return line;
}

template <class R>
std::string ColumnsLine() {
  std::string line = "columns\t";
  line += Schema<R>::kType;
  for (const FieldDef<R>& f : Schema<R>::Fields()) {
    line += '\t';
    line += f.name;
  }
  line += '\n';
  return line;
}

double ParseDouble(const std::string& s) {
  if (s == "nan") return std::nan("");
  if (s == "inf") return HUGE_VAL;
  if (s == "-inf") return -HUGE_VAL;
  return std::strtod(s.c_str(), nullptr);
}

template <class R>
std::vector<R> Extract(const FlightLog& log) {
  std::vector<R> out;
  auto it = log.tables.find(Schema<R>::kType);
  if (it == log.tables.end()) return out;
  const FlightLogTable& t = it->second;
  std::vector<int> index;
  for (const FieldDef<R>& f : Schema<R>::Fields()) index.push_back(t.Column(f.name));
  out.reserve(t.rows.size());
  for (const std::vector<std::string>& row : t.rows) {
    R r;
    const auto& fields = Schema<R>::Fields();
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (index[k] < 0 || static_cast<std::size_t>(index[k]) >= row.size()) continue;
      const std::string& v = row[static_cast<std::size_t>(index[k])];
      std::visit(
          [&](auto member) {
            using T = std::remove_cvref_t<decltype(r.*member)>;
            if constexpr (std::is_same_v<T, double>) {
              r.*member = ParseDouble(v);
            } else if constexpr (std::is_same_v<T, bool>) {
              r.*member = v == "1";
            } else if constexpr (std::is_same_v<T, std::string>) {
              r.*member = UnescapeField(v);
            } else {
              r.*member = static_cast<T>(std::strtoll(v.c_str(), nullptr, 10));
            }
          },
          fields[k].member);
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<std::string> SplitTabs(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    if (tab == std::string_view::npos) {
      out.emplace_back(line.substr(start));
      return out;
    }
    out.emplace_back(line.substr(start, tab - start));
    start = tab + 1;
  }
}

}  // namespace

std::string EscapeField(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

std::string UnescapeField(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      const char n = s[++i];
      out += n == 't' ? '\t' : n == 'n' ? '\n' : n;
    } else {
      out += s[i];
    }
  }
  return out;
}

// --- Writer ---

std::unique_ptr<FlightLogWriter> FlightLogWriter::Open(const std::string& path,
                                                       std::string* error) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (error) *error = "cannot create flight log '" + path + "': " + std::strerror(errno);
    return nullptr;
  }
  std::unique_ptr<FlightLogWriter> w(new FlightLogWriter());
  w->fd_ = fd;
  w->path_ = path;
  w->Line(std::string(kFlightLogMagic) + "\t" + std::to_string(kFlightLogVersion) + "\n");
  std::string columns = ColumnsLine<BoxRecord>() + ColumnsLine<CylinderRecord>() +
                        ColumnsLine<SurfaceRecord>() + ColumnsLine<GoalRecord>() +
                        ColumnsLine<StateRecord>() + ColumnsLine<CellRecord>() +
                        ColumnsLine<PlanRecord>() + ColumnsLine<GoalEventRecord>() +
                        ColumnsLine<CrashRecord>() + ColumnsLine<EndRecord>();
  w->Line(columns);
  return w;
}

FlightLogWriter::~FlightLogWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void FlightLogWriter::Line(const std::string& line) {
  if (!error_.empty()) return;
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = "writing flight log '" + path_ + "': " + std::strerror(errno);
      return;
    }
    done += static_cast<std::size_t>(n);
  }
}

void FlightLogWriter::Header(std::string_view key, std::string_view value) {
  Line("header\t" + EscapeField(key) + "\t" + EscapeField(value) + "\n");
}
void FlightLogWriter::Write(const BoxRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const CylinderRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const SurfaceRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const GoalRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const StateRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const CellRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const PlanRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const GoalEventRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const CrashRecord& r) { Line(FormatRecord(r)); }
void FlightLogWriter::Write(const EndRecord& r) { Line(FormatRecord(r)); }

// --- Reader ---

int FlightLogTable::Column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string FlightLog::Header(std::string_view key, std::string_view fallback) const {
  for (const auto& [k, v] : header) {
    if (k == key) return v;
  }
  return std::string(fallback);
}

std::string FlightLog::IntegrityReport() const {
  std::string s;
  if (truncated) s = "the last line is cut off (dropped)";
  if (!complete) {
    if (!s.empty()) s += "; ";
    s += "no end record: the run was killed or is still running";
  }
  return s;
}

std::vector<StateRecord> FlightLog::States() const { return Extract<StateRecord>(*this); }
std::vector<CellRecord> FlightLog::Cells() const { return Extract<CellRecord>(*this); }
std::vector<PlanRecord> FlightLog::Plans() const { return Extract<PlanRecord>(*this); }
std::vector<GoalEventRecord> FlightLog::GoalEvents() const {
  return Extract<GoalEventRecord>(*this);
}
std::vector<CrashRecord> FlightLog::Crashes() const { return Extract<CrashRecord>(*this); }
std::vector<GoalRecord> FlightLog::Goals() const { return Extract<GoalRecord>(*this); }
std::vector<BoxRecord> FlightLog::Boxes() const { return Extract<BoxRecord>(*this); }
std::vector<CylinderRecord> FlightLog::Cylinders() const { return Extract<CylinderRecord>(*this); }
bool FlightLog::End(EndRecord* out) const {
  const std::vector<EndRecord> e = Extract<EndRecord>(*this);
  if (e.empty()) return false;
  *out = e.back();
  return true;
}

bool ParseFlightLog(std::string_view text, const std::string& source, FlightLog* out,
                    std::string* error) {
  *out = FlightLog{};
  auto fail = [&](std::size_t line, const std::string& why) {
    if (error) *error = source + ":" + std::to_string(line) + ": " + why;
    return false;
  };
  auto warn = [&](std::size_t line, const std::string& why) {
    ++out->skipped_lines;
    if (out->warnings.size() < 20) {
      out->warnings.push_back(source + ":" + std::to_string(line) + ": " + why);
    }
  };
  std::size_t pos = 0;
  std::size_t line_number = 0;
  bool magic_seen = false;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    ++line_number;
    if (nl == std::string_view::npos) {
      out->truncated = true;  // a record cut off by a killed run
      break;
    }
    const std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = SplitTabs(line);
    if (!magic_seen) {
      if (f.size() != 2 || f[0] != kFlightLogMagic) {
        return fail(line_number, "not a riskplan flight log (the first line must be '" +
                                     std::string(kFlightLogMagic) + "<TAB>version')");
      }
      out->version = std::atoi(f[1].c_str());
      if (out->version < 1 || out->version > kFlightLogVersion) {
        return fail(line_number, "flight log version " + f[1] +
                                     " is not supported (this reader "
                                     "reads versions 1 to " +
                                     std::to_string(kFlightLogVersion) + ")");
      }
      magic_seen = true;
      continue;
    }
    if (f[0] == "header") {
      if (f.size() != 3) {
        warn(line_number, "header line needs a key and a value");
        continue;
      }
      out->header.emplace_back(UnescapeField(f[1]), UnescapeField(f[2]));
    } else if (f[0] == "columns") {
      if (f.size() < 3) {
        warn(line_number, "columns line needs a record type and at least one field");
        continue;
      }
      FlightLogTable& t = out->tables[f[1]];
      t.columns.assign(f.begin() + 2, f.end());
    } else {
      auto it = out->tables.find(f[0]);
      if (it == out->tables.end() || it->second.columns.empty()) {
        return fail(line_number, "record type '" + f[0] + "' used before its columns line");
      }
      if (f.size() != it->second.columns.size() + 1) {
        warn(line_number, "record '" + f[0] + "' has " + std::to_string(f.size() - 1) +
                              " fields, its columns line " +
                              std::to_string(it->second.columns.size()));
        continue;
      }
      f.erase(f.begin());
      it->second.rows.push_back(std::move(f));
      if (it->first == "end") out->complete = true;
    }
  }
  if (!magic_seen) {
    return fail(1, out->truncated ? "the file ends before its first line is complete"
                                  : "empty file: not a riskplan flight log");
  }
  return true;
}

bool ReadFlightLog(const std::string& path, FlightLog* out, std::string* error) {
  // Bounded: a device is refused and a pipe read only up to a limit (core/io/input_file.h).
  std::string text;
  if (!ReadInputFile(path, &text, error)) return false;
  return ParseFlightLog(text, path, out, error);
}

bool MaskWallClockFields(std::string_view text, std::string* out, std::string* error) {
  FlightLog log;
  if (!ParseFlightLog(text, "<text>", &log, error)) return false;
  out->clear();
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    const bool last = nl == std::string_view::npos;
    if (last) nl = text.size();
    std::vector<std::string> f = SplitTabs(text.substr(pos, nl - pos));
    if (f[0] == "header" && f.size() == 3 && f[1].rfind("wall_", 0) == 0) {
      f[2] = "-";
    } else if (f[0] != "columns" && f[0] != "header") {
      auto it = log.tables.find(f[0]);
      if (it != log.tables.end()) {
        const auto& cols = it->second.columns;
        for (std::size_t i = 0; i < cols.size() && i + 1 < f.size(); ++i) {
          if (cols[i].rfind("wall_", 0) == 0) f[i + 1] = "-";
        }
      }
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i) *out += '\t';
      *out += f[i];
    }
    if (!last) *out += '\n';
    pos = nl + 1;
  }
  return true;
}

}  // namespace riskplan::sim
