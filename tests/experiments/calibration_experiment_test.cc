// The `calibration` experiment (experiments/calibration_experiment.cc): bad input is refused
// before anything flies, naming the parameter; an evaluate run flies the same mission with the
// defaults and with the fitted file's parameters (paired: same seed and goals), records the
// parameters each side used, and its rows do not depend on the shard.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "riskplan/experiments/calibration_loop.h"
#include "riskplan/experiments/experiment_list.h"
#include "riskplan/framework/experiment.h"
#include "tests/experiments/thesis_experiment_support.h"

namespace riskplan::experiments {
namespace {

std::string Message(const std::map<std::string, std::string>& parameters, int runs = 4,
                    int shard_count = 1) {
  const Experiment* e = FindExperiment("calibration");
  EXPECT_NE(e, nullptr);
  ExperimentOptions o;
  o.runs = runs;
  o.quick = true;
  o.progress = false;
  o.shard_count = shard_count;
  o.out_dir = ::testing::TempDir();
  o.parameters = parameters;
  try {
    ExperimentContext ctx(*e, o);
    e->run(ctx);
  } catch (const ExperimentError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CalibrationExperiment, RejectsBadInputNamingTheParameter) {
  EXPECT_NE(Message({{"phase", "fit"}}).find("--phase: 'fit'"), std::string::npos);
  EXPECT_NE(Message({{"strategy", "3d"}}).find("uses no risk model"), std::string::npos);
  EXPECT_NE(Message({{"train-missions", "4"}}).find("--train-missions"), std::string::npos);
  EXPECT_NE(Message({{"bands", "0,3,2"}}).find("--bands: '0,3,2' must be increasing"),
            std::string::npos);
  EXPECT_NE(Message({{"bands", "0,x"}}).find("'x' is not a number"), std::string::npos);
  EXPECT_NE(Message({{"use", "median"}}).find("--use"), std::string::npos);
  EXPECT_NE(Message({{"start", "zero"}}).find("--start: 'zero'"), std::string::npos);
  EXPECT_NE(Message({{"max-step", "0"}}).find("--max-step"), std::string::npos);
  EXPECT_NE(Message({{"explore-factor", "0.5"}}).find("--explore-factor"), std::string::npos);
  EXPECT_NE(Message({{"rounds", "0"}}).find("--rounds"), std::string::npos);
  EXPECT_NE(Message({{"rounds", "2"}, {"train-missions", "1"}, {"model", "default"}})
                .find("needs --model planner"),
            std::string::npos);
  EXPECT_NE(Message({{"rounds", "2"}, {"train-missions", "2"}}).find("x 2 rounds"),
            std::string::npos);
  EXPECT_NE(Message({{"min-crashes", "0"}}).find("--min-crashes"), std::string::npos);
  EXPECT_NE(Message({{"risk-scale", "free"}}).find("--risk-scale: 'free'"), std::string::npos);
  EXPECT_NE(Message({{"crash-cost", "0"}}).find("--crash-cost"), std::string::npos);
  EXPECT_NE(Message({{"train-missions", "1"}}, 2, 2).find("cannot be sharded"), std::string::npos);
  EXPECT_NE(Message({{"phase", "evaluate"}}).find("needs --fitted-params"), std::string::npos);
  const std::string missing = ::testing::TempDir() + "/no_such_fitted.yaml";
  EXPECT_NE(Message({{"phase", "evaluate"}, {"fitted-params", missing}}).find(missing),
            std::string::npos);
}

TEST(CalibrationExperiment, EvaluateRunFliesTheSameMissionWithDefaultsAndFittedParameters) {
  const std::string path = ::testing::TempDir() + "/calibration_experiment_fitted.yaml";
  std::ofstream(path) << "neighbour_risk: 0.03\nrisk_scale: 0.04\nheight_prior:\n"
                         "  min_altitude_in_meters: [0, 5]\n  probability: [0.15, 0.01]\n";
  const std::map<std::string, std::string> p{{"phase", "evaluate"}, {"fitted-params", path}};
  const auto tables = testing::RunInMemory("calibration", 5, 1, p);
  ASSERT_EQ(tables.count("missions"), 1u);
  const Table& m = tables.at("missions");
  ASSERT_EQ(m.rows().size(), 2u);
  auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < m.columns().size(); ++c) {
      if (m.columns()[c].name == name) return c;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  EXPECT_EQ(m.rows()[0][column("params")], "default");
  EXPECT_EQ(m.rows()[1][column("params")], "fitted");
  EXPECT_EQ(m.rows()[0][column("mission_seed")], m.rows()[1][column("mission_seed")]);
  EXPECT_EQ(m.rows()[0][column("neighbour_risk")], "1");  // the reference preset's p_n
  EXPECT_EQ(m.rows()[1][column("neighbour_risk")], "0.03");
  EXPECT_EQ(m.rows()[1][column("height_prior")], "0:0.15 5:0.01");
  // lambda = crash cost (500 m) x risk scale: 500 for the defaults, 20 for the fitted file.
  EXPECT_EQ(m.rows()[0][column("risk_scale")], "1");
  EXPECT_EQ(m.rows()[0][column("lambda")], "500");
  EXPECT_EQ(m.rows()[1][column("risk_scale")], "0.04");
  EXPECT_EQ(m.rows()[1][column("lambda")], "20");
  // The same goals on both sides: straight distances per goal agree.
  const Table& g = tables.at("goals");
  ASSERT_EQ(g.rows().size(), 2u);
  const auto straight = testing::Numbers(g, "straight_distance_m");
  EXPECT_EQ(straight[0], straight[1]);
  // Every traversal of a run is logged, in the run's own rows.
  const auto traversals = testing::Numbers(tables.at("traversals"), "run");
  EXPECT_FALSE(traversals.empty());
  std::filesystem::remove(path);
}

// A run's rows depend on its index and the master seed only: shard 1 of 2 repeats run 1 of the
// unsharded experiment (phase train).
TEST(CalibrationExperiment, TrainRunsDoNotDependOnTheShard) {
  const Experiment* e = FindExperiment("calibration");
  ASSERT_NE(e, nullptr);
  auto run = [&](int shard_index, int shard_count) {
    ExperimentOptions o;
    o.runs = 2;
    o.seed = 9;
    o.quick = true;
    o.progress = false;
    o.shard_index = shard_index;
    o.shard_count = shard_count;
    o.out_dir = ::testing::TempDir();
    o.parameters = {{"phase", "train"}};
    ExperimentContext ctx(*e, o);
    e->run(ctx);
    Table missions = ctx.table("missions");
    return missions;
  };
  const Table whole = run(0, 1), shard = run(1, 2);
  ASSERT_EQ(whole.rows().size(), 2u);
  ASSERT_EQ(shard.rows().size(), 1u);
  for (std::size_t c = 0; c < whole.columns().size(); ++c) {
    if (whole.columns()[c].timing) continue;
    EXPECT_EQ(whole.rows()[1][c], shard.rows()[0][c]) << whole.columns()[c].name;
  }
}

TEST(CalibrationExperiment, BlindBandIsANumberOrEmptySoThatEveryShardMerges) {
  const Experiment* e = FindExperiment("calibration");
  ASSERT_NE(e, nullptr);
  ExperimentOptions o;
  o.runs = 4;  // 3 bands: runs 0-2 fly one band blind, run 3 none
  o.seed = 9;
  o.quick = true;
  o.progress = false;
  o.out_dir = ::testing::TempDir();
  o.parameters = {{"phase", "train"}};
  ExperimentContext ctx(*e, o);
  e->run(ctx);
  const Table missions = ctx.table("missions");
  std::size_t column = missions.columns().size();
  for (std::size_t c = 0; c < missions.columns().size(); ++c) {
    if (missions.columns()[c].name == "blind_band") column = c;
  }
  ASSERT_LT(column, missions.columns().size());
  ASSERT_EQ(missions.rows().size(), 4u);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_EQ(missions.rows()[r][column], std::to_string(r)) << "run " << r;
  }
  // A shard of the runs 1 and 3 and one of 0 and 2 must agree on the column's kind: empty, not
  // a word, where no band flew blind.
  EXPECT_EQ(missions.rows()[3][column], "");
}

// Every crash is recorded with the simulator's class, what was hit, the altitude and the distance
// from the planned path; the altitude lies in the crashed traversal's cell (1 m cells: within
// 0.5 m of its centre), and the class follows its rule on the distance (follower: beyond the
// 0.2 m corridor tolerance; unobserved and accepted-risk: within it).
TEST(CalibrationExperiment, CrashesRecordTheirCauseAltitudeAndDistanceFromThePlan) {
  const auto tables = testing::RunInMemory("calibration", 3, 3,
                                           {{"phase", "train"}, {"gusts", "12"}, {"goals", "2"}});
  const Table& m = tables.at("missions");
  auto column = [&](const Table& t, const std::string& name) {
    for (std::size_t c = 0; c < t.columns().size(); ++c) {
      if (t.columns()[c].name == name) return c;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t crashed = column(m, "crashed"), attribution = column(m, "crash_attribution"),
                    nearest = column(m, "crash_nearest"), altitude = column(m, "crash_altitude_m"),
                    cross = column(m, "crash_cross_track_m"), seed = column(m, "mission_seed");
  const Table& t = tables.at("traversals");
  const std::size_t t_seed = column(t, "mission_seed"), t_crashed = column(t, "crashed"),
                    t_altitude = column(t, "altitude_m");
  int crashes = 0;
  for (const auto& row : m.rows()) {
    if (row[crashed] == "0") {
      EXPECT_EQ(row[attribution], "none");
      EXPECT_EQ(row[nearest], "none");
      EXPECT_EQ(row[altitude], "");
      EXPECT_EQ(row[cross], "");
      continue;
    }
    ++crashes;
    const double z = std::stod(row[altitude]), off = std::stod(row[cross]);
    EXPECT_FALSE(row[nearest].empty());
    EXPECT_GE(off, 0.0);
    if (row[attribution] == "follower") {
      EXPECT_GT(off, 0.2);
    } else {
      EXPECT_TRUE(row[attribution] == "unobserved" || row[attribution] == "accepted-risk" ||
                  row[attribution] == "planner")
          << row[attribution];
      if (row[attribution] != "planner") {
        EXPECT_LE(off, 0.2);
      }
    }
    int cells = 0;
    for (const auto& r : t.rows()) {
      if (r[t_seed] != row[seed] || r[t_crashed] != "1") continue;
      ++cells;
      EXPECT_LE(std::abs(std::stod(r[t_altitude]) - z), 0.5 + 1e-9);
    }
    EXPECT_EQ(cells, 1);
  }
  EXPECT_GT(crashes, 0) << "gusts of 12 m/s crash at least one of the missions";
}

}  // namespace
}  // namespace riskplan::experiments
