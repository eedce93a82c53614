// The simulated-flight experiments (strategies, latency, visual) in their quick configuration,
// reduced to one goal: the tables' shape (one row per run x strategy or planner, one per replan),
// agreement between the tables and the flight logs they were read from, determinism of every
// non-timing column for a seed, and bad input named by its parameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "riskplan/framework/experiment.h"
#include "tests/experiments/thesis_experiment_support.h"

namespace riskplan::experiments {
namespace {

using testing::RunQuick;

std::vector<std::string> Column(const CsvTable& t, const std::string& name) {
  EXPECT_GE(t.ColumnIndex(name), 0) << t.path << ": no column " << name;
  return t.Strings(name);
}

TEST(StrategiesExperiment, OneRowPerRunAndStrategyConsistentWithTheFlightLogs) {
  auto tables = RunQuick("strategies", 11, 1, {{"goals", "1"}});
  ASSERT_TRUE(tables.count("missions") && tables.count("goals"));
  const CsvTable& m = tables.at("missions");
  ASSERT_EQ(m.rows.size(), 5u);
  const std::vector<std::string> strategy = Column(m, "strategy");
  EXPECT_EQ(std::set<std::string>(strategy.begin(), strategy.end()),
            (std::set<std::string>{"2d", "3d", "risk", "prior", "smooth"}));
  // Every strategy flew the same mission seed.
  const std::vector<std::string> seeds = Column(m, "mission_seed");
  EXPECT_EQ(std::set<std::string>(seeds.begin(), seeds.end()).size(), 1u);
  const std::vector<double> crashes = m.Numbers("crashes"), log_crashes = m.Numbers("log_crashes"),
                            reached = m.Numbers("goals_reached"),
                            log_reached = m.Numbers("log_goals_reached"),
                            attempted = m.Numbers("goals_attempted");
  const std::vector<std::string> status = Column(m, "status");
  const CsvTable& g = tables.at("goals");
  const std::vector<std::string> goal_strategy = Column(g, "strategy"),
                                 outcome = Column(g, "outcome");
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    SCOPED_TRACE(strategy[i]);
    EXPECT_EQ(crashes[i], log_crashes[i]);  // summary vs the log's crash records
    EXPECT_EQ(reached[i], log_reached[i]);  // summary vs the log's end record
    EXPECT_EQ(status[i] == "crashed", crashes[i] > 0);
    EXPECT_LE(reached[i], attempted[i]);
    // goals.csv: one row per attempted goal, outcomes adding up to the mission's counts.
    int rows = 0, reached_rows = 0, crashed_rows = 0;
    for (std::size_t j = 0; j < g.rows.size(); ++j) {
      if (goal_strategy[j] != strategy[i]) continue;
      ++rows;
      reached_rows += outcome[j] == "reached";
      crashed_rows += outcome[j] == "crashed";
    }
    EXPECT_EQ(rows, attempted[i]);
    EXPECT_EQ(reached_rows, reached[i]);
    EXPECT_EQ(crashed_rows, crashes[i]);
  }
}

TEST(LatencyExperiment, ReplanRateHoldsDStarLiteToTheStagedPipelinesRate) {
  // At --replan-rate 1 D* Lite repairs at most once per simulated second, plus at once for a new
  // goal or a blocked path, exactly like the staged pipeline; by default it repairs every update.
  const std::map<std::string, std::string> p{
      {"goals", "1"}, {"planners", "dstar-lite"}, {"replan-rate", "1"}};
  auto slow = RunQuick("latency", 5, 1, p);
  ASSERT_TRUE(slow.count("replans"));
  const CsvTable& r = slow.at("replans");
  const std::vector<std::string> trigger = Column(r, "trigger");
  const std::vector<double> time = r.Numbers("time_s");
  ASSERT_GE(r.rows.size(), 2u);
  double last = -1e9;
  for (std::size_t j = 0; j < r.rows.size(); ++j) {
    EXPECT_NE(trigger[j], "map-update") << "replan " << j;
    if (trigger[j] == "rate") {
      EXPECT_GE(time[j] - last, 1.0 - 1e-6) << "replan " << j;
    }
    last = time[j];
  }
  auto every = RunQuick("latency", 5, 1, {{"goals", "1"}, {"planners", "dstar-lite"}});
  const CsvTable& m_slow = slow.at("missions");
  const CsvTable& m_every = every.at("missions");
  const double per_second_slow = m_slow.Numbers("plans")[0] / m_slow.Numbers("simulated_time_s")[0];
  const double per_second_every =
      m_every.Numbers("plans")[0] / m_every.Numbers("simulated_time_s")[0];
  EXPECT_LT(per_second_slow, 0.5 * per_second_every);
  EXPECT_GE(m_slow.ColumnIndex("planning_cpu_s"), 0);
}

TEST(LatencyExperiment, SameSeedGivesIdenticalNonTimingColumnsAndOneRowPerReplan) {
  const std::map<std::string, std::string> p{{"goals", "1"}, {"planners", "staged,dstar-lite"}};
  auto a = RunQuick("latency", 5, 1, p);
  auto b = RunQuick("latency", 5, 1, p);
  for (const char* name : {"missions", "replans"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(a.count(name) && b.count(name));
    const CsvTable& ta = a.at(name);
    const CsvTable& tb = b.at(name);
    ASSERT_EQ(ta.header, tb.header);
    ASSERT_EQ(ta.rows.size(), tb.rows.size());
    for (const std::string& column : ta.header) {
      if (column.find("latency") != std::string::npos || column == "cpu_time_s" ||
          column == "planning_cpu_s") {
        continue;
      }
      EXPECT_EQ(ta.Strings(column), tb.Strings(column)) << column;
    }
  }
  // One replans row per plan of the mission, and their expansions add up to the mission's.
  const CsvTable& m = a.at("missions");
  const CsvTable& r = a.at("replans");
  ASSERT_EQ(m.rows.size(), 2u);
  const std::vector<std::string> planner = Column(m, "planner"), rp = Column(r, "planner");
  const std::vector<double> plans = m.Numbers("plans"), expansions = m.Numbers("expansions"),
                            rexp = r.Numbers("expansions"), latency = r.Numbers("latency_s");
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    double n = 0, sum = 0;
    for (std::size_t j = 0; j < r.rows.size(); ++j) {
      if (rp[j] != planner[i]) continue;
      ++n;
      sum += rexp[j];
      EXPECT_GE(latency[j], 0.0);
    }
    EXPECT_EQ(n, plans[i]) << planner[i];
    EXPECT_EQ(sum, expansions[i]) << planner[i];
  }
  // D* Lite repairs on every map update (10 Hz), the staged pipeline replans at 1 Hz plus events:
  // per simulated second D* Lite plans more often.
  const std::vector<double> sim_time = m.Numbers("simulated_time_s");
  const int s = planner[0] == "staged" ? 0 : 1;
  EXPECT_GT(plans[1 - s] / sim_time[1 - s], plans[s] / sim_time[s]);
}

TEST(LatencyExperiment, UnknownPlannerIsNamed) {
  const Experiment* e = FindExperiment("latency");
  ASSERT_NE(e, nullptr);
  ExperimentOptions o;
  o.quick = true;
  o.progress = false;
  o.out_dir = ::testing::TempDir() + "/latency_bad_planner";
  o.parameters = {{"planners", "staged,foo"}};
  try {
    RunExperiment(*e, o);
    FAIL() << "accepted an unknown planner";
  } catch (const ExperimentError& error) {
    EXPECT_NE(std::string(error.what()).find("--planners: unknown planner 'foo'"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(o.out_dir + "/missions.csv"));
}

TEST(VisualExperiment, ShapeMeasuresAgreeWithTheTrajectory) {
  auto tables = RunQuick("visual", 2, 1);
  ASSERT_TRUE(tables.count("flights") && tables.count("trajectory") && tables.count("obstacles"));
  const CsvTable& f = tables.at("flights");
  ASSERT_EQ(f.rows.size(), 3u);
  EXPECT_EQ(tables.at("obstacles").rows.size(), 4u);  // two houses, two roofs
  const CsvTable& t = tables.at("trajectory");
  const std::vector<std::string> ts = Column(t, "strategy"), fs = Column(f, "strategy");
  const std::vector<double> x = t.Numbers("x_m"), y = t.Numbers("y_m"), z = t.Numbers("z_m");
  const std::vector<double> lateral = f.Numbers("max_lateral_m"),
                            gap = f.Numbers("gap_min_altitude_m"), samples = f.Numbers("samples");
  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    SCOPED_TRACE(fs[i]);
    if (samples[i] == 0) continue;
    // The trajectory (10 Hz) is a subset of the log's states (20 Hz) the measures came from.
    double lat = 0, low = 1e9;
    for (std::size_t j = 0; j < t.rows.size(); ++j) {
      if (ts[j] != fs[i]) continue;
      if (x[j] >= 15 && x[j] <= 45) lat = std::max(lat, std::abs(y[j] - 12.5));
      if (x[j] >= 26 && x[j] <= 34) low = std::min(low, z[j]);
    }
    EXPECT_LE(lat, lateral[i] + 1e-9);
    EXPECT_GT(lat, lateral[i] - 0.5);
    if (low < 1e9) {
      EXPECT_GE(low, gap[i] - 1e-9);
      EXPECT_LT(low, gap[i] + 0.5);
    }
  }
}

// The cross plans are fresh policies on the flight's map: the one of the flown strategy must
// reproduce the plan the flight flew, replan by replan (NaN when neither reaches the houses).
TEST(VisualExperiment, CrossPlanOfTheFlownStrategyReproducesTheFlownPlan) {
  auto tables = RunQuick("visual", 3, 1);
  ASSERT_TRUE(tables.count("replans") && tables.count("passes"));
  const CsvTable& r = tables.at("replans");
  const std::vector<std::string> strategy = Column(r, "strategy");
  const std::vector<double> own = r.Numbers("plan_lateral_m"), prior = r.Numbers("prior_lateral_m"),
                            smooth = r.Numbers("smooth_lateral_m");
  int compared = 0, finite = 0;
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    ASSERT_TRUE(strategy[i] == "prior" || strategy[i] == "smooth") << strategy[i];
    const double cross = strategy[i] == "prior" ? prior[i] : smooth[i];
    EXPECT_EQ(std::isnan(own[i]), std::isnan(cross)) << "replan row " << i;
    if (!std::isnan(own[i])) {
      EXPECT_EQ(own[i], cross) << "replan row " << i;
      ++finite;
    }
    ++compared;
  }
  EXPECT_GT(compared, 0);
  EXPECT_GT(finite, 0);  // some plans lead past the houses
  // One pass per map (prior's, smooth's) and cost model (2 strategies x staged/exact), each a
  // whole-cell offset on the 1 m grid whose cell centres lie at .5.
  const CsvTable& p = tables.at("passes");
  EXPECT_EQ(p.rows.size(), 8u);
  for (double lateral : p.Numbers("lateral_m")) {
    if (std::isnan(lateral)) continue;
    EXPECT_EQ(lateral, std::round(lateral));
  }
  // lanes.csv: rows y 4-21 of the cruise layer on each of the two maps, counts within 30 cells.
  const CsvTable& l = tables.at("lanes");
  EXPECT_EQ(l.rows.size(), 36u);
  const std::vector<double> cells = l.Numbers("cells"), known = l.Numbers("known"),
                            over = l.Numbers("over_ceiling");
  for (std::size_t i = 0; i < l.rows.size(); ++i) {
    EXPECT_EQ(cells[i], 30);  // x 15.5 .. 44.5
    EXPECT_LE(known[i], cells[i]);
    EXPECT_LE(over[i], cells[i]);
  }
  // The follower's share: the flown swerve stays within half a cell of the setpoint's.
  const CsvTable& f = tables.at("flights");
  const std::vector<double> flown = f.Numbers("max_lateral_m"),
                            setpoint = f.Numbers("setpoint_lateral_m");
  for (std::size_t i = 0; i < f.rows.size(); ++i) EXPECT_NEAR(flown[i], setpoint[i], 0.5);
}

// over_or_around.csv: three plans per `risk` replan before the first house. Exact A* to the goal
// (best) is no dearer than the flown plan or any plan through a cell over the house (over); each
// cost is its distance cost (c_h 1, c_u 5, c_d 1 in the 2017 preset) plus its risk cost; and the
// over plan climbs at least from the 2.5 m layer to the first layer above the 6 m roof.
TEST(VisualExperiment, OverOrAroundBestPlanIsCheapestAndCostsAddUp) {
  auto tables = RunQuick("visual", 5, 1);
  ASSERT_TRUE(tables.count("over_or_around"));
  const CsvTable& d = tables.at("over_or_around");
  ASSERT_GT(d.rows.size(), 0u);
  ASSERT_EQ(d.rows.size() % 3, 0u);
  const std::vector<std::string> plan = Column(d, "plan"), status = Column(d, "status");
  const std::vector<double> x = d.Numbers("x_m"), cost = d.Numbers("cost"),
                            distance = d.Numbers("distance_cost"), risk = d.Numbers("risk_cost"),
                            h = d.Numbers("horizontal_m"), up = d.Numbers("up_m"),
                            down = d.Numbers("down_m");
  int over_solved = 0;
  for (std::size_t i = 0; i < d.rows.size(); i += 3) {
    SCOPED_TRACE("replan row " + std::to_string(i));
    ASSERT_EQ(plan[i], "flown");
    ASSERT_EQ(plan[i + 1], "best");
    ASSERT_EQ(plan[i + 2], "over");
    EXPECT_LT(x[i], 15.0);
    for (std::size_t j = i; j < i + 3; ++j) {
      if (status[j] != "solved") continue;
      EXPECT_NEAR(cost[j], distance[j] + risk[j], 1e-6 * cost[j]);
      EXPECT_NEAR(distance[j], h[j] + 5 * up[j] + down[j], 1e-6 * distance[j]);
    }
    ASSERT_EQ(status[i + 1], "solved");
    if (status[i] == "solved") {
      EXPECT_LE(cost[i + 1], cost[i] + 1e-9);
    }
    if (status[i + 2] == "solved") {
      ++over_solved;
      EXPECT_LE(cost[i + 1], cost[i + 2] + 1e-9);
      EXPECT_GE(up[i + 2], 4.0 - 1e-9);
    }
  }
  EXPECT_GT(over_solved, 0);
}

// --smooth-factor prices turns differently for `smooth` only: `risk` and `prior` fly the same
// flights, and a negative factor other than -1 (the preset's) is named.
TEST(VisualExperiment, SmoothFactorChangesOnlyTheStrategyThatPricesTurns) {
  auto base = RunQuick("visual", 4, 1);
  auto cheap = RunQuick("visual", 4, 1, {{"smooth-factor", "0.25"}});
  ASSERT_TRUE(base.count("flights") && cheap.count("flights"));
  const CsvTable &a = base.at("flights"), &b = cheap.at("flights");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const std::vector<std::string> strategy = Column(a, "strategy");
  for (const std::string column : {"max_lateral_m", "setpoint_lateral_m", "dip_m", "time_s"}) {
    const std::vector<double> x = a.Numbers(column), y = b.Numbers(column);
    for (std::size_t i = 0; i < a.rows.size(); ++i) {
      if (strategy[i] != "smooth") {
        EXPECT_EQ(x[i], y[i]) << strategy[i] << " " << column;
      }
    }
  }
  const Experiment* e = FindExperiment("visual");
  ASSERT_NE(e, nullptr);
  ExperimentOptions o;
  o.quick = true;
  o.progress = false;
  o.out_dir = ::testing::TempDir() + "/visual_bad_smooth_factor";
  o.parameters = {{"smooth-factor", "-2"}};
  try {
    RunExperiment(*e, o);
    FAIL() << "accepted a negative smooth factor";
  } catch (const ExperimentError& error) {
    EXPECT_NE(std::string(error.what()).find("smooth-factor = -2"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(o.out_dir + "/flights.csv"));
}

}  // namespace
}  // namespace riskplan::experiments
