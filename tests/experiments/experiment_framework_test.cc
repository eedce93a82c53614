// The experiment framework (framework/experiment.h): shards merged equal an unsharded run with
// the same seed, the merge refuses incomplete or mismatched shards, results on disk are never
// replaced by accident, parameters are checked, and the summary statistics match published
// values.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <utility>
#include <vector>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/framework/experiment.h"
#include "riskplan/framework/internal/experiment_output.h"
#include "riskplan/framework/run_info.h"

namespace riskplan::experiments {
namespace {
namespace fs = std::filesystem;

class ExperimentFramework : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::temp_directory_path() /
        ("riskplan_framework_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    experiment_ = FindExperiment("selftest");
    ASSERT_NE(experiment_, nullptr);
  }
  void TearDown() override { fs::remove_all(root_); }

  ExperimentOptions Options(const std::string& dir, int shard = 0, int shards = 1) const {
    ExperimentOptions o;
    o.runs = 7;
    o.seed = 42;
    o.shard_index = shard;
    o.shard_count = shards;
    o.out_dir = (root_ / dir).string();
    o.progress = false;
    o.plots = false;
    o.parameters["samples"] = "50";
    return o;
  }
  std::string Dir(const std::string& name) const { return (root_ / name).string(); }

  // The table without its timing columns.
  static std::vector<std::vector<std::string>> Deterministic(const CsvTable& table) {
    std::set<std::string> timing;
    std::stringstream list(table.meta.at("timing_columns"));
    for (std::string c; std::getline(list, c, ',');) timing.insert(c);
    std::vector<std::vector<std::string>> rows;
    for (const auto& row : table.rows) {
      std::vector<std::string> kept;
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (!timing.count(table.header[i])) kept.push_back(row[i]);
      }
      rows.push_back(kept);
    }
    return rows;
  }

  fs::path root_;
  const Experiment* experiment_ = nullptr;
};

TEST_F(ExperimentFramework, MergedShardsEqualAnUnshardedRun) {
  RunExperiment(*experiment_, Options("whole"));
  std::vector<std::string> shards;
  for (int i : {2, 0, 1}) {  // any order
    RunExperiment(*experiment_, Options("part" + std::to_string(i), i, 3));
    shards.push_back(Dir("part" + std::to_string(i)));
    EXPECT_FALSE(fs::exists(root_ / ("part" + std::to_string(i)) / "summary.md"))
        << "a shard alone must not write a summary";
  }
  MergeShards(shards, Dir("merged"), false);

  const CsvTable whole = ReadCsvTable(Dir("whole") + "/samples.csv");
  const CsvTable merged = ReadCsvTable(Dir("merged") + "/samples.csv");
  ASSERT_EQ(whole.rows.size(), 7u);
  EXPECT_EQ(whole.header, merged.header);
  EXPECT_EQ(Deterministic(whole), Deterministic(merged));
  EXPECT_NE(Deterministic(whole)[0], Deterministic(whole)[1]) << "runs must differ";
  EXPECT_EQ(merged.meta.at("merged_from"), "3");
  EXPECT_EQ(merged.meta.at("seed"), "42");
  EXPECT_EQ(merged.meta.at("parameter.samples"), "50");

  // The summaries differ only in their provenance line.
  auto claims = [](const std::string& path) {
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.substr(text.find("## Claims"));
  };
  EXPECT_EQ(claims(Dir("whole") + "/summary.md"), claims(Dir("merged") + "/summary.md"));
}

TEST_F(ExperimentFramework, HeadersGiveTheTimeTheRunsStartedNotWhenTheFilesWereWritten) {
  // Runs that start in one second (UTC, whole seconds) and end in a later one.
  Experiment slow = *experiment_;
  std::string inside;
  slow.run = [&](ExperimentContext& ctx) {
    inside = CurrentRunInfo("test").started_utc;
    while (CurrentRunInfo("test").started_utc == inside) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    experiment_->run(ctx);
  };
  RunExperiment(slow, Options("slow"));
  const std::string after = CurrentRunInfo("test").started_utc;
  const CsvTable t = ReadCsvTable(Dir("slow") + "/samples.csv");
  const std::string started = t.meta.at("started_utc");
  EXPECT_LE(started, inside);  // ISO 8601 in UTC compares as text
  EXPECT_LT(started, after);
}

TEST_F(ExperimentFramework, RunSeedsDoNotDependOnTheSharding) {
  ExperimentContext whole(*experiment_, Options("a"));
  ExperimentContext part(*experiment_, Options("b", 1, 4));
  EXPECT_EQ(part.MyRuns(), (std::vector<int>{1, 5}));
  for (int r : part.MyRuns()) EXPECT_EQ(part.RunSeed(r), whole.RunSeed(r));
  EXPECT_NE(whole.RunSeed(0), whole.RunSeed(1));
  ExperimentOptions other = Options("c");
  other.seed = 43;
  EXPECT_NE(ExperimentContext(*experiment_, other).RunSeed(0), whole.RunSeed(0));
}

TEST_F(ExperimentFramework, MergeRefusesMissingDuplicateAndForeignShards) {
  for (int i = 0; i < 3; ++i) RunExperiment(*experiment_, Options("p" + std::to_string(i), i, 3));
  auto merge_error = [&](const std::vector<std::string>& dirs) {
    try {
      MergeShards(dirs, Dir("m"), true);
    } catch (const ExperimentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(merge_error({Dir("p0"), Dir("p2")}).find("shards 1 of 3 are missing"),
            std::string::npos);
  EXPECT_NE(merge_error({Dir("p0"), Dir("p1"), Dir("p1")}).find("given twice"), std::string::npos);

  ExperimentOptions foreign = Options("q1", 1, 3);
  foreign.seed = 7;
  RunExperiment(*experiment_, foreign);
  const std::string error = merge_error({Dir("p0"), Dir("q1"), Dir("p2")});
  EXPECT_NE(error.find(Dir("q1")), std::string::npos) << error;
  EXPECT_NE(error.find("not a shard of the same run"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(root_ / "m" / "samples.csv")) << "a refused merge writes nothing";
}

TEST_F(ExperimentFramework, ExistingResultsAreNotReplacedWithoutOverwrite) {
  RunExperiment(*experiment_, Options("out"));
  const std::string path = Dir("out") + "/samples.csv";
  { std::ofstream(path) << "kept\n"; }
  EXPECT_THROW(RunExperiment(*experiment_, Options("out")), ExperimentError);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "kept");
  ExperimentOptions again = Options("out");
  again.overwrite = true;
  RunExperiment(*experiment_, again);
  EXPECT_EQ(ReadCsvTable(path).rows.size(), 7u);
}

TEST_F(ExperimentFramework, ParametersAreCheckedBeforeAnythingRuns) {
  ExperimentOptions bad = Options("bad");
  bad.parameters["samples"] = "12x";
  EXPECT_THROW(RunExperiment(*experiment_, bad), ExperimentError);
  bad.parameters = {{"sample", "3"}};
  EXPECT_THROW(RunExperiment(*experiment_, bad), ExperimentError);
  bad = Options("bad", 3, 3);
  EXPECT_THROW(RunExperiment(*experiment_, bad), ExperimentError);
  EXPECT_FALSE(fs::exists(root_ / "bad")) << "invalid options create no folder";
}

TEST_F(ExperimentFramework, BooleanParametersAreRecordedAsTrueOrFalse) {
  // The calibration summary and the parameter files it writes read the recorded text of
  // --clearance: every accepted spelling must be recorded as the canonical one.
  const Experiment* calibration = FindExperiment("calibration");
  ASSERT_NE(calibration, nullptr);
  for (const auto& [given, recorded] :
       std::vector<std::pair<std::string, std::string>>{{"yes", "true"},
                                                        {"on", "true"},
                                                        {"1", "true"},
                                                        {"true", "true"},
                                                        {"no", "false"},
                                                        {"0", "false"},
                                                        {"off", "false"}}) {
    ExperimentOptions o;
    o.runs = 1;
    o.progress = false;
    o.out_dir = Dir("bool");
    o.parameters = {{"clearance", given}};
    const ExperimentContext ctx(*calibration, o);
    EXPECT_EQ(ctx.String("clearance"), recorded) << given;
    EXPECT_EQ(ctx.Bool("clearance"), recorded == "true") << given;
  }
}

TEST_F(ExperimentFramework, CsvCellsRoundTrip) {
  Table table("t", {{"run"}, {"text"}, {"value"}});
  table.AddRow({"0", Table::Cell(std::string("a, \"quoted\" word")), Table::Cell(0.1)});
  table.AddRow({"1", Table::Cell(std::string("plain")), Table::Cell(std::nan(""))});
  EXPECT_THROW(table.AddRow({"2"}), std::logic_error);
  const std::string path = Dir("t.csv");
  {
    std::ofstream out(path);
    out << "# experiment x\n# timing_columns \nrun,text,value\n";
    for (const auto& row : table.rows()) out << row[0] << "," << row[1] << "," << row[2] << "\n";
  }
  const CsvTable read = ReadCsvTable(path);
  EXPECT_EQ(read.Strings("text")[0], "a, \"quoted\" word");
  EXPECT_EQ(read.Numbers("value")[0], 0.1);
  EXPECT_TRUE(std::isnan(read.Numbers("value")[1]));
  EXPECT_THROW(read.Numbers("text"), ExperimentError);
  { std::ofstream(path) << "run,a\n0,1,2\n"; }
  try {
    ReadCsvTable(path);
    FAIL() << "a row with too many cells must be rejected";
  } catch (const ExperimentError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2:"), std::string::npos) << e.what();
  }
}

TEST(ExperimentStatistics, MatchPublishedValues) {
  // Wilson score intervals at 95 % (Newcombe 1998, table I): 0/10 -> [0, 0.2775],
  // 5/10 -> [0.2366, 0.7634].
  const Interval zero = ProportionInterval(0, 10);
  EXPECT_NEAR(zero.low, 0.0, 1e-4);
  EXPECT_NEAR(zero.high, 0.2775, 1e-4);
  const Interval half = ProportionInterval(5, 10);
  EXPECT_NEAR(half.low, 0.2366, 1e-4);
  EXPECT_NEAR(half.high, 0.7634, 1e-4);
  // Nearest-rank percentiles of 1..20: p95 is the 19th value, the median is 10.5.
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(Percentile(v, 0.95), 19.0);
  EXPECT_EQ(Percentile(v, 1.0), 20.0);
  EXPECT_EQ(Median(v), 10.5);
  // Mean interval: 1..20 has mean 10.5 and sd sqrt(35); half-width 1.96 sqrt(35 / 20).
  const Interval mean = MeanInterval(v);
  EXPECT_DOUBLE_EQ(mean.estimate, 10.5);
  EXPECT_NEAR(mean.high - mean.estimate, 1.959964 * std::sqrt(35.0 / 20.0), 1e-9);
}

TEST(ExperimentRegistry, NamesAreUniqueAndEveryExperimentIsComplete) {
  std::set<std::string> names;
  for (const Experiment& e : AllExperiments()) {
    EXPECT_TRUE(names.insert(e.name).second) << "duplicate experiment " << e.name;
    EXPECT_FALSE(e.description.empty()) << e.name;
    EXPECT_TRUE(e.run && e.summarise) << e.name;
    EXPECT_GE(e.default_runs, e.quick_runs) << e.name;
    EXPECT_GE(e.quick_runs, 1) << e.name;
  }
  EXPECT_TRUE(names.count("selftest"));
}

}  // namespace
}  // namespace riskplan::experiments

namespace riskplan::experiments {
namespace {

TEST(ExperimentSummary, ReproduceCommandQuotesWhatTheShellWouldSplit) {
  const std::map<std::string, std::string> meta{{"experiment", "x"},
                                                {"runs", "2"},
                                                {"seed", "1"},
                                                {"quick", "0"},
                                                {"parameter.empty", ""},
                                                {"parameter.list", "1,2"},
                                                {"parameter.text", "a b"},
                                                {"parameter.q", "it's"}};
  EXPECT_EQ(ReproduceCommand(meta),
            "riskplan experiment x --runs 2 --seed 1 --empty '' --list 1,2 --q 'it'\\''s' --text "
            "'a b' --out DIR");
}

}  // namespace
}  // namespace riskplan::experiments
