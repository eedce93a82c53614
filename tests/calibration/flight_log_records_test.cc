// Simulator flight logs -> traversal records: the crash cell is the last one entered before the
// crash, later cells are dropped, a crash-free log is censored, a cut log keeps its records.
#include "riskplan/calibration/flight_log_records.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#ifdef RISKPLAN_CALIBRATION_HAVE_SIM
#include "riskplan/flightlog/flight_log.h"
#endif

namespace riskplan::calibration {
namespace {

namespace fs = std::filesystem;

#ifdef RISKPLAN_CALIBRATION_HAVE_SIM

std::string TempPath(const std::string& name) {
  return (fs::temp_directory_path() /
          ("riskplan_calibration_" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
           name))
      .string();
}

// Cells entered at t = 0, 1, 2, 3 s: known free, unknown at 12 m, known with a neighbourhood,
// unknown at 3 m.
void WriteCells(sim::FlightLogWriter* w) {
  w->Write(sim::CellRecord{0.0, 0, 1, 1, 1, true, 0.02, 0.0, 1.5, 0, 0.02, false});
  w->Write(sim::CellRecord{1.0, 0, 2, 1, 12, false, 0.0, 0.0, 12.5, 1, 0.2, false});
  w->Write(sim::CellRecord{2.0, 0, 3, 1, 12, true, 0.1, 0.97, 12.5, 1, 0.2, false});
  w->Write(sim::CellRecord{3.0, 0, 4, 1, 3, false, 0.0, 1.0, 3.5, 0, 0.5, true});
}

TEST(FlightLogRecords, CrashMarksTheCellEnteredLastBeforeIt) {
  const std::string path = TempPath("crash.log");
  std::string error;
  {
    auto w = sim::FlightLogWriter::Open(path, &error);
    ASSERT_NE(w, nullptr) << error;
    WriteCells(w.get());
    sim::CrashRecord crash;
    crash.time_s = 2.5;
    crash.cause = "contact";
    crash.z_m = 0.4;
    crash.nearest = "ground";
    crash.attribution = "follower";
    crash.cross_track_m = 0.83;
    w->Write(crash);
    sim::EndRecord end;
    end.status = "crashed";
    end.crashes = 1;
    w->Write(end);
  }
  ASSERT_TRUE(LooksLikeFlightLog(path));
  std::vector<TraversalRecord> records;
  FlightLogFileReport report;
  ASSERT_TRUE(ReadFlightLogRecords(path, 7, &records, &report, &error)) << error;
  ASSERT_EQ(records.size(), 3u);  // the cell entered at 3 s is after the crash
  EXPECT_EQ(report.dropped_after_crash, 1);
  EXPECT_EQ(report.crashes, 1);
  EXPECT_TRUE(report.complete);
  EXPECT_FALSE(records[0].crashed);
  EXPECT_FALSE(records[0].unknown);
  EXPECT_DOUBLE_EQ(records[0].occupancy, 0.02);
  EXPECT_TRUE(records[1].unknown);
  EXPECT_DOUBLE_EQ(records[1].altitude_in_meters, 12.5);
  EXPECT_TRUE(records[2].crashed);
  EXPECT_DOUBLE_EQ(records[2].neighbourhood, 0.97);
  EXPECT_EQ(records[2].flight, 7);
  // The crash record's facts, as written.
  EXPECT_EQ(report.crash_attribution, "follower");
  EXPECT_EQ(report.crash_nearest, "ground");
  EXPECT_DOUBLE_EQ(report.crash_altitude_in_meters, 0.4);
  EXPECT_DOUBLE_EQ(report.crash_cross_track_in_meters, 0.83);
  fs::remove(path);
}

TEST(FlightLogRecords, CrashFreeLogIsCensoredAndCutLogKeepsItsRecords) {
  const std::string path = TempPath("cut.log");
  std::string error;
  {
    auto w = sim::FlightLogWriter::Open(path, &error);
    ASSERT_NE(w, nullptr) << error;
    WriteCells(w.get());
  }
  // A killed run: no end record, and half a line at the end.
  std::ofstream(path, std::ios::app) << "cell\t4.0\t0\t5";
  std::vector<TraversalRecord> records;
  FlightLogFileReport report;
  ASSERT_TRUE(ReadFlightLogRecords(path, 0, &records, &report, &error)) << error;
  EXPECT_EQ(records.size(), 4u);
  EXPECT_TRUE(report.truncated);
  EXPECT_FALSE(report.complete);
  EXPECT_FALSE(report.messages.empty());
  for (const TraversalRecord& r : records) EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(report.crash_attribution.empty());
  EXPECT_TRUE(std::isnan(report.crash_altitude_in_meters));
  EXPECT_TRUE(std::isnan(report.crash_cross_track_in_meters));
  fs::remove(path);
}

// A NaN feature (a corrupted or buggy log): that cell is dropped and reported by record number,
// as the record CSV drops such lines; the other cells stay.
TEST(FlightLogRecords, NanCellIsDroppedAndReported) {
  const std::string path = TempPath("nan.log");
  std::string error;
  {
    auto w = sim::FlightLogWriter::Open(path, &error);
    ASSERT_NE(w, nullptr) << error;
    WriteCells(w.get());
    w->Write(sim::CellRecord{4.0, 0, 5, 1, 3, true, std::nan(""), 0.0, 3.5, 0, 0.5, false});
    w->Write(sim::CellRecord{5.0, 0, 6, 1, 3, true, 0.01, -1.0, 3.5, 0, 0.5, false});
  }
  std::vector<TraversalRecord> records;
  FlightLogFileReport report;
  ASSERT_TRUE(ReadFlightLogRecords(path, 0, &records, &report, &error)) << error;
  EXPECT_EQ(records.size(), 4u);
  EXPECT_EQ(report.dropped_invalid, 2);
  std::string all;
  for (const std::string& m : report.messages) all += m + "\n";
  EXPECT_NE(all.find(path + ": cell record 5 (t = 4.0"), std::string::npos) << all;
  EXPECT_NE(all.find("occupancy = nan"), std::string::npos) << all;
  EXPECT_NE(all.find("neighbourhood = -1"), std::string::npos) << all;
  fs::remove(path);
}

// When the crash cell itself is invalid, the crash cannot be attributed: it is not used, and the
// flight is censored there (the earlier cells survived), with a message.
TEST(FlightLogRecords, InvalidCrashCellCensorsTheFlight) {
  const std::string path = TempPath("nan_crash.log");
  std::string error;
  {
    auto w = sim::FlightLogWriter::Open(path, &error);
    ASSERT_NE(w, nullptr) << error;
    w->Write(sim::CellRecord{0.0, 0, 1, 1, 1, true, 0.02, 0.0, 1.5, 0, 0.02, false});
    w->Write(sim::CellRecord{1.0, 0, 2, 1, 1, true, 0.02, std::nan(""), 1.5, 0, 0.02, false});
    sim::CrashRecord crash;
    crash.time_s = 1.5;
    crash.cause = "contact";
    w->Write(crash);
  }
  std::vector<TraversalRecord> records;
  FlightLogFileReport report;
  ASSERT_TRUE(ReadFlightLogRecords(path, 0, &records, &report, &error)) << error;
  ASSERT_EQ(records.size(), 1u);
  EXPECT_FALSE(records[0].crashed);
  EXPECT_EQ(report.crashes, 0);
  std::string all;
  for (const std::string& m : report.messages) all += m + "\n";
  EXPECT_NE(all.find("the crash cell was dropped"), std::string::npos) << all;
  fs::remove(path);
}

// Another format version is refused (not guessed at), naming the file and line; a log with only
// its header has no records and says it is incomplete (the CLI then exits 2: no usable records).
TEST(FlightLogRecords, OtherVersionIsRefusedAndHeaderOnlyLogHasNoRecords) {
  const std::string path = TempPath("v2.log");
  std::string error;
  {
    auto w = sim::FlightLogWriter::Open(path, &error);
    ASSERT_NE(w, nullptr) << error;
    w->Header("seed", "1");
  }
  std::vector<TraversalRecord> records;
  FlightLogFileReport report;
  ASSERT_TRUE(ReadFlightLogRecords(path, 0, &records, &report, &error)) << error;
  EXPECT_TRUE(records.empty());
  EXPECT_FALSE(report.complete);
  EXPECT_FALSE(report.messages.empty());

  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("\t1\n"), 3, "\t2\n");
  std::ofstream(path, std::ios::trunc) << text;
  EXPECT_FALSE(ReadFlightLogRecords(path, 0, &records, &report, &error));
  EXPECT_NE(error.find(path + ":1:"), std::string::npos) << error;
  EXPECT_NE(error.find("version 2"), std::string::npos) << error;
  EXPECT_TRUE(records.empty());
  fs::remove(path);
}

#else

TEST(FlightLogRecords, WithoutTheSimulatorReaderSaysSo) {
  std::vector<TraversalRecord> records;
  FlightLogFileReport report;
  std::string error;
  EXPECT_FALSE(ReadFlightLogRecords("x.log", 0, &records, &report, &error));
  EXPECT_NE(error.find("no flight-log reader"), std::string::npos) << error;
}

#endif

}  // namespace
}  // namespace riskplan::calibration
