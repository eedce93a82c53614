// Flight logs: a versioned, self-describing text format, written record by record and flushed,
// and a reader that accepts a log cut short by a killed run.
//
// Format "riskplan-flight-log", version 1. UTF-8 text, one record per line, fields separated by a
// TAB, every line ending in '\n'. The first line is
//     riskplan-flight-log <TAB> 1
// then, in this order (each kind may repeat):
//     header  <TAB> key <TAB> value     run metadata: format, git revision, world, seed, every
//                                       option (keys "option.<component>.<field>"), start time
//     columns <TAB> type <TAB> name...  the field names of record type `type`, units in the names
//                                       (_s seconds, _m metres, _mps m/s, _rad radians, _w watts,
//                                       _j joules); a reader looks fields up by name, so versions
//                                       1.x may append fields
//     <type>  <TAB> field...            records; the world first (box, cylinder, surface), the
//                                       mission's goals (goal), then the flight
// Lines starting with '#' are comments. Text fields are escaped: '\\' -> "\\\\", TAB -> "\\t",
// newline -> "\\n". Numbers are printed with fixed decimals ("C" locale), so equal runs print
// equal bytes.
//
// Record types of version 1 (fields in flightlog/flight_log.cc, kColumns):
//   box, cylinder, surface  the world's solids and ground markings (ground truth, for plots)
//   goal                    a mission goal: index and position
//   state                   the vehicle at the logged rate: time, position, velocity, attitude
//                           (roll, pitch, yaw), commanded set-point (carrot position, velocity,
//                           yaw), goal index, the planning cell and what the map believed about it
//                           at that moment (known, occupancy, neighbourhood occupancy sum, altitude
//                           band, risk), the distance sensor (hull distance), electrical power and
//                           energy so far
//   cell                    entering a planning cell (a traversal, calibration/records.h): the
//                           cell, the map's belief when entered, its centre altitude and band, and
//                           whether the ground truth has a solid in it
//   plan                    a planning call: trigger, status, cost, expansions, path length
//   goal_event              a goal ended: reached / timed-out / crashed, with its time and energy
//   crash                   the crash: cause (too-close / contact), position, hull distance and
//                           the nearest obstacle
//   end                     the last record of a complete log: status and totals
//
// Determinism: fields and header keys whose names start with "wall_" hold clock measurements
// (start time, planning latency, wall and CPU run time); everything else is a function of the
// build, the options and the seed. Two runs with equal options and seed give logs that are equal
// byte for byte once "wall_" values are masked (MaskWallClockFields).
//
// Crash safety: the writer issues one write(2) per record, so a killed run leaves every record up
// to its last complete line. The reader drops a last line without '\n' (reports `truncated`)
// and reports a log without its `end` record as incomplete.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace riskplan::sim {

inline constexpr std::string_view kFlightLogMagic = "riskplan-flight-log";
inline constexpr int kFlightLogVersion = 1;

// --- Typed records (the writer's input and the reader's output) ---

struct StateRecord {
  double time_s = 0, x_m = 0, y_m = 0, z_m = 0, vx_mps = 0, vy_mps = 0, vz_mps = 0;
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  double sp_x_m = 0, sp_y_m = 0, sp_z_m = 0, sp_vx_mps = 0, sp_vy_mps = 0, sp_vz_mps = 0;
  double sp_yaw_rad = 0;
  int goal = 0;
  int cell_x = 0, cell_y = 0, cell_z = 0;  // -1 each when outside the planning grid
  bool known = false;
  double occupancy = 0, neighbourhood = 0;
  int band = 0;
  double risk = 0, hull_distance_m = 0, power_w = 0, energy_j = 0;
};

// Entering a planning cell, with what the map believed about it then.
struct CellRecord {
  double time_s = 0;
  int goal = 0;
  int cell_x = 0, cell_y = 0, cell_z = 0;
  bool known = false;
  double occupancy = 0;         // 0 when unknown
  double neighbourhood = 0;     // sum over the known neighbours (centre excluded), ground = 1
  double altitude_m = 0;        // of the cell centre above the planning grid's origin
  int band = 0;                 // height-prior band of that altitude
  double risk = 0;              // the planner's risk of the cell
  bool truth_occupied = false;  // a solid overlaps the cell (ground truth)
};

struct PlanRecord {
  double time_s = 0;
  int goal = 0;
  std::string trigger, status;
  double cost = 0;
  long long expansions = 0;
  int path_cells = 0, waypoints = 0;
  bool start_repaired = false, goal_repaired = false;
  double wall_latency_s = 0;
};

struct GoalEventRecord {
  double time_s = 0;
  int goal = 0;
  std::string outcome;  // reached, timed-out, crashed
  double duration_s = 0, energy_j = 0, distance_m = 0;
  int plans = 0;
  long long expansions = 0;
  double first_plan_cost = 0;  // 0 when no plan succeeded
};

struct CrashRecord {
  double time_s = 0;
  int goal = 0;
  std::string cause;
  double x_m = 0, y_m = 0, z_m = 0, hull_distance_m = 0;
  std::string nearest;
  // The crash's class (sim/crash_attribution.h) and the facts it was decided from.
  std::string attribution;
  bool obstacle_observed = false;
  bool path_legal = true;
  double cross_track_m = 0;
};

struct EndRecord {
  double time_s = 0;
  std::string status;
  int goals_reached = 0, goals_total = 0, crashes = 0;
  double energy_j = 0, distance_m = 0;
  long long expansions = 0;
  int plans = 0;
  // Clock measurements (not deterministic): wall time, CPU time of the mission thread, and the
  // real-time factors they give.
  double wall_time_s = 0, wall_real_time_factor = 0, wall_cpu_time_s = 0,
         wall_cpu_real_time_factor = 0;
};

struct BoxRecord {
  std::string label;
  double cx_m = 0, cy_m = 0, cz_m = 0, sx_m = 0, sy_m = 0, sz_m = 0, yaw_rad = 0;
};
struct CylinderRecord {
  std::string label;
  double base_x_m = 0, base_y_m = 0, base_z_m = 0, radius_m = 0, height_m = 0;
};
struct SurfaceRecord {
  std::string label;
  double cx_m = 0, cy_m = 0, sx_m = 0, sy_m = 0, yaw_rad = 0;
};
struct GoalRecord {
  int goal = 0;
  double x_m = 0, y_m = 0, z_m = 0;
};

// --- Writer ---

class FlightLogWriter {
 public:
  // Creates (truncates) `path` and writes the first line and every `columns` line. nullptr and a
  // message naming the path on failure.
  static std::unique_ptr<FlightLogWriter> Open(const std::string& path, std::string* error);
  ~FlightLogWriter();
  FlightLogWriter(const FlightLogWriter&) = delete;
  FlightLogWriter& operator=(const FlightLogWriter&) = delete;

  void Header(std::string_view key, std::string_view value);
  void Write(const BoxRecord& r);
  void Write(const CylinderRecord& r);
  void Write(const SurfaceRecord& r);
  void Write(const GoalRecord& r);
  void Write(const StateRecord& r);
  void Write(const CellRecord& r);
  void Write(const PlanRecord& r);
  void Write(const GoalEventRecord& r);
  void Write(const CrashRecord& r);
  void Write(const EndRecord& r);

  // False once a write failed (disk full...); the first error is kept.
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  FlightLogWriter() = default;
  void Line(const std::string& line);

  int fd_ = -1;
  std::string path_;
  std::string error_;
};

// --- Reader ---

// The raw records of one type: column names (from its `columns` line) and text fields.
struct FlightLogTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  // Index of a column, or -1.
  int Column(std::string_view name) const;
};

struct FlightLog {
  int version = 0;
  std::vector<std::pair<std::string, std::string>> header;  // in file order
  std::map<std::string, FlightLogTable> tables;             // by record type
  bool truncated = false;             // the last line had no '\n' and was dropped
  bool complete = false;              // an `end` record was read
  std::vector<std::string> warnings;  // "path:line: why" for skipped lines (the first 20)
  std::int64_t skipped_lines = 0;

  // The header value of `key`, or `fallback`.
  std::string Header(std::string_view key, std::string_view fallback = "") const;
  // A one-line account of truncation / incompleteness, empty for a complete log.
  std::string IntegrityReport() const;

  std::vector<StateRecord> States() const;
  std::vector<CellRecord> Cells() const;
  std::vector<PlanRecord> Plans() const;
  std::vector<GoalEventRecord> GoalEvents() const;
  std::vector<CrashRecord> Crashes() const;
  std::vector<GoalRecord> Goals() const;
  std::vector<BoxRecord> Boxes() const;
  std::vector<CylinderRecord> Cylinders() const;
  bool End(EndRecord* out) const;  // false when incomplete
};

// Reads a log. Fatal (false, *error names the path and line): cannot open, not a flight log, a
// version newer than this reader's major version, a record type used before its `columns` line.
// Lenient: a truncated last line is dropped (truncated = true); a record with the wrong number of
// fields is skipped with a warning.
bool ReadFlightLog(const std::string& path, FlightLog* out, std::string* error);
bool ParseFlightLog(std::string_view text, const std::string& source, FlightLog* out,
                    std::string* error);

// The log's text with every "wall_" header value and record field replaced by "-": what must be
// equal, byte for byte, between two runs with the same options and seed.
bool MaskWallClockFields(std::string_view text, std::string* out, std::string* error);

// Text field escaping of the format.
std::string EscapeField(std::string_view s);
std::string UnescapeField(std::string_view s);

}  // namespace riskplan::sim
