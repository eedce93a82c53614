// The flight-log format: typed round trip, escaping, a log cut short by a killed run, malformed
// input, and the wall-clock masking the determinism check relies on.
#include "riskplan/flightlog/flight_log.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace riskplan::sim {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/riskplan_flight_log_" + name;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

StateRecord SomeState(double t) {
  StateRecord s;
  s.time_s = t;
  s.x_m = 1.25;
  s.y_m = -2.5;
  s.z_m = 3.0;
  s.vx_mps = 0.125;
  s.yaw_rad = -1.5;
  s.goal = 3;
  s.cell_x = 1;
  s.cell_y = 2;
  s.cell_z = 3;
  s.known = true;
  s.occupancy = 0.001;
  s.neighbourhood = 1.002;
  s.band = 2;
  s.risk = 0.1012;
  s.hull_distance_m = 4.5;
  s.power_w = 133.25;
  s.energy_j = 1000.5;
  return s;
}

// Writes a small complete log and returns its path.
std::string WriteSample(const std::string& name) {
  const std::string path = TempPath(name);
  std::string error;
  auto w = FlightLogWriter::Open(path, &error);
  EXPECT_NE(w, nullptr) << error;
  w->Header("world.name", "two\thouses\nand a \\ backslash");
  w->Header("wall_clock_start_utc", "2024-01-01T00:00:00Z");
  w->Write(BoxRecord{"house", 10, 12, 3, 8, 8, 6, 0.5});
  w->Write(GoalRecord{0, 5, 6, 2.5});
  w->Write(SomeState(0.5));
  w->Write(CellRecord{0.5, 0, 1, 2, 3, false, 0, 1.0, 3.5, 3, 0.1, false});
  w->Write(PlanRecord{0.5, 0, "rate", "solved", 12.5, 42, 7, 3, false, true, 0.00123});
  w->Write(SomeState(1.0));
  w->Write(CrashRecord{1.0, 0, "too-close", 1, 2, 3, 0.05, "box #0 'house'", "follower", true,
                       false, 0.75});
  w->Write(GoalEventRecord{1.0, 0, "crashed", 1.0, 150.0, 2.5, 1, 42, 12.5});
  w->Write(EndRecord{1.0, "crashed", 0, 1, 1, 150.0, 2.5, 42, 1, 0.5, 2.0, 0.25, 4.0});
  EXPECT_TRUE(w->ok()) << w->error();
  return path;
}

TEST(FlightLog, TypedRecordsRoundTrip) {
  const std::string path = WriteSample("roundtrip");
  FlightLog log;
  std::string error;
  ASSERT_TRUE(ReadFlightLog(path, &log, &error)) << error;
  EXPECT_EQ(log.version, kFlightLogVersion);
  EXPECT_TRUE(log.complete);
  EXPECT_FALSE(log.truncated);
  EXPECT_EQ(log.IntegrityReport(), "");
  EXPECT_EQ(log.Header("world.name"), "two\thouses\nand a \\ backslash");
  ASSERT_EQ(log.States().size(), 2u);
  const StateRecord s = log.States()[1];
  EXPECT_DOUBLE_EQ(s.time_s, 1.0);
  EXPECT_DOUBLE_EQ(s.x_m, 1.25);
  EXPECT_DOUBLE_EQ(s.y_m, -2.5);
  EXPECT_DOUBLE_EQ(s.yaw_rad, -1.5);
  EXPECT_EQ(s.goal, 3);
  EXPECT_EQ(s.cell_z, 3);
  EXPECT_TRUE(s.known);
  EXPECT_DOUBLE_EQ(s.occupancy, 0.001);
  EXPECT_DOUBLE_EQ(s.neighbourhood, 1.002);
  EXPECT_EQ(s.band, 2);
  EXPECT_DOUBLE_EQ(s.energy_j, 1000.5);
  ASSERT_EQ(log.Cells().size(), 1u);
  EXPECT_DOUBLE_EQ(log.Cells()[0].altitude_m, 3.5);
  EXPECT_FALSE(log.Cells()[0].known);
  ASSERT_EQ(log.Plans().size(), 1u);
  EXPECT_EQ(log.Plans()[0].status, "solved");
  EXPECT_EQ(log.Plans()[0].expansions, 42);
  EXPECT_TRUE(log.Plans()[0].goal_repaired);
  ASSERT_EQ(log.Crashes().size(), 1u);
  EXPECT_EQ(log.Crashes()[0].nearest, "box #0 'house'");
  EXPECT_EQ(log.Crashes()[0].attribution, "follower");
  EXPECT_TRUE(log.Crashes()[0].obstacle_observed);
  EXPECT_FALSE(log.Crashes()[0].path_legal);
  EXPECT_DOUBLE_EQ(log.Crashes()[0].cross_track_m, 0.75);
  ASSERT_EQ(log.Boxes().size(), 1u);
  EXPECT_EQ(log.Boxes()[0].label, "house");
  EXPECT_DOUBLE_EQ(log.Boxes()[0].yaw_rad, 0.5);
  EXPECT_EQ(log.Goals().size(), 1u);
  EndRecord end;
  ASSERT_TRUE(log.End(&end));
  EXPECT_EQ(end.status, "crashed");
  EXPECT_EQ(end.crashes, 1);
}

// A run killed mid-record: every complete line before the cut is kept, the cut line is dropped
// and reported, and the missing end record makes the log incomplete.
TEST(FlightLog, TruncatedLogKeepsCompleteRecordsAndSaysSo) {
  const std::string text = ReadAll(WriteSample("truncated"));
  // Cut in the middle of the second state record.
  const std::size_t second_state = text.find("\nstate\t", text.find("\nstate\t") + 1);
  ASSERT_NE(second_state, std::string::npos);
  const std::string cut = text.substr(0, second_state + 12);
  FlightLog log;
  std::string error;
  ASSERT_TRUE(ParseFlightLog(cut, "cut.log", &log, &error)) << error;
  EXPECT_TRUE(log.truncated);
  EXPECT_FALSE(log.complete);
  EXPECT_EQ(log.States().size(), 1u);
  EXPECT_EQ(log.Plans().size(), 1u);
  EXPECT_NE(log.IntegrityReport().find("cut off"), std::string::npos);
  EXPECT_NE(log.IntegrityReport().find("no end record"), std::string::npos);
  EndRecord end;
  EXPECT_FALSE(log.End(&end));

  // Cut exactly at a line end: nothing is truncated, but the log is incomplete.
  const std::string clean = text.substr(0, second_state + 1);
  ASSERT_TRUE(ParseFlightLog(clean, "clean.log", &log, &error)) << error;
  EXPECT_FALSE(log.truncated);
  EXPECT_FALSE(log.complete);
  EXPECT_EQ(log.States().size(), 1u);
}

TEST(FlightLog, MalformedInputIsReportedWithItsLine) {
  FlightLog log;
  std::string error;
  EXPECT_FALSE(ParseFlightLog("hello\n", "x.log", &log, &error));
  EXPECT_NE(error.find("x.log:1"), std::string::npos) << error;
  EXPECT_NE(error.find("not a riskplan flight log"), std::string::npos) << error;
  EXPECT_FALSE(ParseFlightLog("riskplan-flight-log\t99\n", "x.log", &log, &error));
  EXPECT_NE(error.find("version 99"), std::string::npos) << error;
  EXPECT_FALSE(ParseFlightLog("riskplan-flight-log\t1\nstate\t1\t2\n", "x.log", &log, &error));
  EXPECT_NE(error.find("x.log:2"), std::string::npos) << error;
  EXPECT_NE(error.find("before its columns"), std::string::npos) << error;
  EXPECT_FALSE(ParseFlightLog("", "x.log", &log, &error));
  EXPECT_FALSE(ReadFlightLog(TempPath("does_not_exist"), &log, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;

  // A record with the wrong number of fields is skipped, with a warning naming its line.
  ASSERT_TRUE(
      ParseFlightLog("riskplan-flight-log\t1\ncolumns\tgoal\tgoal\tx_m\ty_m\tz_m\n"
                     "goal\t0\t1\t2\t3\ngoal\t1\t2\n",
                     "x.log", &log, &error))
      << error;
  EXPECT_EQ(log.Goals().size(), 1u);
  EXPECT_EQ(log.skipped_lines, 1);
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_NE(log.warnings[0].find("x.log:4"), std::string::npos) << log.warnings[0];
}

// Columns are looked up by name: a reader of 1.0 reads a log with an extra, unknown column.
TEST(FlightLog, ColumnsAreFoundByName) {
  FlightLog log;
  std::string error;
  ASSERT_TRUE(
      ParseFlightLog("riskplan-flight-log\t1\ncolumns\tgoal\tz_m\textra\tgoal\tx_m\n"
                     "goal\t7.5\tfoo\t4\t1.5\n",
                     "x.log", &log, &error))
      << error;
  ASSERT_EQ(log.Goals().size(), 1u);
  EXPECT_EQ(log.Goals()[0].goal, 4);
  EXPECT_DOUBLE_EQ(log.Goals()[0].x_m, 1.5);
  EXPECT_DOUBLE_EQ(log.Goals()[0].y_m, 0.0);  // absent: default
  EXPECT_DOUBLE_EQ(log.Goals()[0].z_m, 7.5);
}

TEST(FlightLog, MaskingBlanksExactlyTheWallClockFields) {
  const std::string text = ReadAll(WriteSample("mask"));
  std::string masked, error;
  ASSERT_TRUE(MaskWallClockFields(text, &masked, &error)) << error;
  EXPECT_EQ(masked.size() < text.size(), true);
  EXPECT_EQ(masked.find("2024-01-01"), std::string::npos);
  EXPECT_EQ(masked.find("0.001230"), std::string::npos);  // the plan's wall latency
  EXPECT_NE(masked.find("12.5000"), std::string::npos);   // the plan's cost stays
  FlightLog log;
  ASSERT_TRUE(ParseFlightLog(masked, "masked", &log, &error)) << error;
  EXPECT_EQ(log.Header("wall_clock_start_utc"), "-");
  EXPECT_EQ(log.Plans()[0].cost, 12.5);
  EXPECT_EQ(EscapeField("a\tb\\c\nd"), "a\\tb\\\\c\\nd");
  EXPECT_EQ(UnescapeField(EscapeField("a\tb\\c\nd")), "a\tb\\c\nd");
}

}  // namespace
}  // namespace riskplan::sim
