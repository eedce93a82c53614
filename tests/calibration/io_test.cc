// Record CSV reading (truncation, NaN, versions), the fitted-parameter YAML (round trip into
// RiskModelOptions, errors with file and line, nothing written without an estimate) and the map's
// empirical height prior.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "riskplan/calibration/height_prior_stats.h"
#include "riskplan/calibration/record_csv.h"
#include "riskplan/calibration/risk_fit.h"
#include "riskplan/calibration/risk_params_io.h"
#include "riskplan/calibration/synthetic.h"

namespace riskplan::calibration {
namespace {

namespace fs = std::filesystem;

class CalibrationIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("riskplan_calibration_io_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  fs::path dir_;
};

constexpr const char* kHead =
    "riskplan-records,1\nflight,occupancy,neighbourhood,unknown,altitude_in_meters,crashed\n";

TEST_F(CalibrationIo, CsvRoundTripKeepsEveryRecord) {
  SyntheticOptions so;
  so.num_flights = 20;
  const std::vector<TraversalRecord> records = GenerateSyntheticFlights(SyntheticTruth{}, so);
  const std::string path = (dir_ / "records.csv").string();
  std::string error;
  ASSERT_TRUE(WriteRecordCsv(path, records, &error)) << error;
  std::vector<TraversalRecord> back;
  RecordFileReport report;
  ASSERT_TRUE(ReadRecordCsv(path, &back, &report, &error)) << error;
  ASSERT_EQ(back.size(), records.size());
  EXPECT_EQ(report.dropped_lines, 0);
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(back[i].occupancy, records[i].occupancy);
    EXPECT_EQ(back[i].neighbourhood, records[i].neighbourhood);
    EXPECT_EQ(back[i].crashed, records[i].crashed);
    EXPECT_EQ(back[i].flight, records[i].flight);
  }
}

TEST_F(CalibrationIo, TruncatedCsvKeepsCompleteLinesAndSaysWhatWasDropped) {
  const std::string path =
      Write("cut.csv", std::string(kHead) + "0,0.01,0,0,2.5,0\n0,0.01,0.97,0,2.5,1\n1,0.02,0,1,1");
  std::vector<TraversalRecord> records;
  RecordFileReport report;
  std::string error;
  ASSERT_TRUE(ReadRecordCsv(path, &records, &report, &error)) << error;
  EXPECT_EQ(records.size(), 2u);
  EXPECT_TRUE(report.truncated);
  EXPECT_EQ(report.dropped_lines, 1);
  ASSERT_EQ(report.messages.size(), 1u);
  EXPECT_NE(report.messages[0].find("cut.csv:5: last line has no newline"), std::string::npos)
      << report.messages[0];
}

TEST_F(CalibrationIo, NanFeatureLineIsDroppedWithFileAndLine) {
  const std::string path =
      Write("nan.csv", std::string(kHead) + "0,nan,0,0,2.5,0\n0,0.01,0,0,2.5,1\n");
  std::vector<TraversalRecord> records;
  RecordFileReport report;
  std::string error;
  ASSERT_TRUE(ReadRecordCsv(path, &records, &report, &error)) << error;
  EXPECT_EQ(records.size(), 1u);
  ASSERT_EQ(report.messages.size(), 1u);
  EXPECT_NE(report.messages[0].find("nan.csv:3: occupancy = nan"), std::string::npos)
      << report.messages[0];
}

TEST_F(CalibrationIo, EmptyAndUnknownVersionFilesAreFatal) {
  std::vector<TraversalRecord> records;
  RecordFileReport report;
  std::string error;
  EXPECT_FALSE(ReadRecordCsv(Write("empty.csv", ""), &records, &report, &error));
  EXPECT_NE(error.find("empty file"), std::string::npos) << error;
  EXPECT_FALSE(ReadRecordCsv(Write("v2.csv", "riskplan-records,2\n"), &records, &report, &error));
  EXPECT_NE(error.find("v2.csv:1: format version 2 is not supported"), std::string::npos) << error;
  EXPECT_FALSE(ReadRecordCsv(Write("hdr.csv", "riskplan-records,1\nflight,occ\n"), &records,
                             &report, &error));
  EXPECT_NE(error.find("hdr.csv:2: expected the header"), std::string::npos) << error;
  EXPECT_TRUE(records.empty());
}

TEST_F(CalibrationIo, FlightIdsStayDistinctAcrossFiles) {
  const std::string a = Write("a.csv", std::string(kHead) + "0,0.01,0,0,2.5,0\n");
  const std::string b = Write("b.csv", std::string(kHead) + "0,0.01,0,0,2.5,1\n");
  std::vector<TraversalRecord> records;
  std::vector<RecordFileReport> reports;
  std::string error;
  ASSERT_TRUE(ReadRecordCsvFiles({a, b}, &records, &reports, &error)) << error;
  ASSERT_EQ(records.size(), 2u);
  EXPECT_NE(records[0].flight, records[1].flight);
  EXPECT_EQ(ComputeStatistics(records).flights, 2);
  EXPECT_EQ(ComputeStatistics(records).censored_flights, 1);
}

FitSummary SyntheticFit() {
  SyntheticOptions so;
  so.seed = 5;
  return FitRiskModel(GenerateSyntheticFlights(SyntheticTruth{}, so), FitOptions{});
}

TEST_F(CalibrationIo, FittedYamlLoadsIntoPlannerOptions) {
  const FitSummary fit = SyntheticFit();
  ASSERT_TRUE(fit.HasEstimate()) << fit.FullReport();
  const std::string path = (dir_ / "fitted.yaml").string();
  std::string error;
  RiskParamsProvenance provenance;
  provenance.command_line = "test \"quoted\"";
  ASSERT_TRUE(WriteRiskParams(path, fit, RiskModelOptions{}, provenance, &error)) << error;
  RiskModelOptions options;
  options.robot_radius_in_meters = 0.7;  // not in the file: untouched
  ASSERT_TRUE(LoadRiskParams(path, &options, &error)) << error;
  EXPECT_EQ(options.neighbour_risk, fit.Find("neighbour_risk")->estimate);
  ASSERT_EQ(options.height_prior.probability.size(), 2u);
  EXPECT_EQ(options.height_prior.probability[1], fit.Find("height_prior[1]")->estimate);
  EXPECT_EQ(options.height_prior.min_altitude_in_meters, (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(options.robot_radius_in_meters, 0.7);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "fitted.yaml") << "stray temporary " << entry.path();
  }
}

TEST_F(CalibrationIo, TheClearanceOfThePlannerFormTravelsWithTheFittedValues) {
  const FitSummary fit = SyntheticFit();
  ASSERT_TRUE(fit.HasEstimate()) << fit.FullReport();
  std::string error;
  for (bool clearance : {false, true}) {
    RiskModelOptions form;
    form.obstacle_clearance = clearance;
    const std::string path = (dir_ / ("c" + std::to_string(clearance) + ".yaml")).string();
    ASSERT_TRUE(WriteRiskParams(path, fit, form, {}, &error)) << error;
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("\nobstacle_clearance: true\n") != std::string::npos, clearance) << text;
    // Loaded over options without it: on when the file says so, untouched when it is silent.
    RiskModelOptions options;
    ASSERT_TRUE(LoadRiskParams(path, &options, &error)) << error;
    EXPECT_EQ(options.obstacle_clearance, clearance);
  }
  const std::string bad = Write("b.yaml", "neighbour_risk: 0.1\nobstacle_clearance: 2\n");
  RiskModelOptions options;
  EXPECT_FALSE(LoadRiskParams(bad, &options, &error));
  EXPECT_NE(error.find("b.yaml:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("obstacle_clearance must be true or false"), std::string::npos) << error;
  const std::string off = Write("o.yaml", "neighbour_risk: 0.1\nobstacle_clearance: false\n");
  options.obstacle_clearance = true;
  ASSERT_TRUE(LoadRiskParams(off, &options, &error)) << error;
  EXPECT_FALSE(options.obstacle_clearance);
}

TEST_F(CalibrationIo, NothingWrittenWithoutEstimate) {
  FitSummary fit;
  fit.status = FitStatus::kNoCrashes;
  fit.message = "no crash";
  const std::string path = (dir_ / "fitted.yaml").string();
  std::string error;
  EXPECT_FALSE(WriteRiskParams(path, fit, RiskModelOptions{}, {}, &error));
  EXPECT_NE(error.find("not written"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(path));
}

TEST_F(CalibrationIo, LoadErrorsNameFileAndLine) {
  RiskModelOptions options;
  std::string error;
  const std::string bad_key = Write("k.yaml", "neighbour_risk: 0.1\nneighbor_risk: 0.2\n");
  EXPECT_FALSE(LoadRiskParams(bad_key, &options, &error));
  EXPECT_NE(error.find("k.yaml:2: unknown key 'neighbor_risk'"), std::string::npos) << error;
  const std::string bad_prior =
      Write("p.yaml", "height_prior:\n  min_altitude_in_meters: [0, 10]\n  probability: [0.5]\n");
  EXPECT_FALSE(LoadRiskParams(bad_prior, &options, &error));
  EXPECT_NE(error.find("p.yaml:2:"), std::string::npos) << error;
  const std::string syntax = Write("s.yaml", "neighbour_risk: [0.1\n");
  EXPECT_FALSE(LoadRiskParams(syntax, &options, &error));
  EXPECT_NE(error.find("s.yaml:"), std::string::npos) << error;
  const std::string negative = Write("n.yaml", "neighbour_risk: -1\n");
  EXPECT_FALSE(LoadRiskParams(negative, &options, &error));
  EXPECT_NE(error.find("neighbour_risk"), std::string::npos) << error;
  EXPECT_EQ(options.neighbour_risk, 0.0);  // untouched on failure
}

// A 4 x 4 x 4 grid of 5 m cells: band [0, 10) m holds z = 0, 1 (centres 2.5, 7.5 m), band
// [10, ...) holds z = 2, 3. Occupy 8 of the 32 cells below and 2 of 32 above, leave 4 unknown.
TEST(EmpiricalHeightPrior, FractionOfOccupiedKnownCellsPerBand) {
  VoxelGrid grid(GridGeometry(4, 4, 4, 5.0));
  grid.FillKnown(0.1f);
  const GridGeometry& g = grid.geometry();
  for (int x = 0; x < 4; ++x) {
    grid.SetKnown(g.Id(x, 0, 0), 0.9f);
    grid.SetKnown(g.Id(x, 1, 1), 0.7f);
  }
  grid.SetKnown(g.Id(0, 0, 3), 0.6f);
  grid.SetKnown(g.Id(1, 0, 3), 0.99f);
  for (int x = 0; x < 4; ++x) grid.SetUnknown(g.Id(x, 3, 3));
  EmpiricalHeightPriorOptions o;
  std::vector<MapBandStatistics> bands;
  std::string error;
  ASSERT_TRUE(ComputeMapBandStatistics(grid, o, &bands, &error)) << error;
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_EQ(bands[0].known_cells, 32);
  EXPECT_EQ(bands[0].occupied_cells, 8);
  EXPECT_EQ(bands[1].known_cells, 28);
  EXPECT_EQ(bands[1].unknown_cells, 4);
  HeightPrior prior;
  ASSERT_TRUE(EmpiricalHeightPrior(bands, &prior, &error)) << error;
  EXPECT_DOUBLE_EQ(prior.probability[0], 8.0 / 32.0);
  EXPECT_DOUBLE_EQ(prior.probability[1], 2.0 / 28.0);

  o.band_min_altitude_in_meters = {0.0, 10.0, 100.0};  // band 2 has no cell at all
  ASSERT_TRUE(ComputeMapBandStatistics(grid, o, &bands, &error));
  EXPECT_FALSE(EmpiricalHeightPrior(bands, &prior, &error));
  EXPECT_NE(error.find("band 2"), std::string::npos) << error;
}

}  // namespace
}  // namespace riskplan::calibration
