// `riskplan experiment heuristics` and `bidirectional` (thesis fig. 6.7-6.11), and the summary
// statistics they share (experiments/planning_setup.h).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "riskplan/experiments/planning_setup.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/framework/internal/experiment_output.h"
#include "tests/experiments/thesis_experiment_support.h"

namespace riskplan::experiments {
namespace {

TEST(PlanningSetup, SpearmanMatchesHandComputedRanks) {
  EXPECT_DOUBLE_EQ(SpearmanCorrelation({1, 2, 3, 4}, {10, 20, 25, 100}), 1.0);
  EXPECT_DOUBLE_EQ(SpearmanCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  // y ranks with a tie: {1, 2.5, 2.5, 4} against x ranks {1, 2, 3, 4}: Pearson of the ranks is
  // 4.5 / sqrt(5 * 4.5) = 0.9486833.
  EXPECT_NEAR(SpearmanCorrelation({1, 2, 3, 4}, {1, 5, 5, 9}), 4.5 / std::sqrt(5.0 * 4.5), 1e-12);
  EXPECT_TRUE(std::isnan(SpearmanCorrelation({1, 2, 3}, {2, 2, 2})));
}

TEST(PlanningSetup, ChordKneeFindsTheFarthestPointFromTheNormalisedChord) {
  // An L-shaped curve: the corner is the knee.
  const Knee k = ChordKnee({100, 10, 5, 1}, {1.0, 1.01, 1.2, 3.0});
  EXPECT_EQ(k.index, 1);
  // Normalised: (0,1)->(1,0) chord; the corner point (0.1, 0.0)... distance from x + y = 1.
  const double nx = (10.0 - 1.0) / 99.0, ny = 0.01 / 2.0;
  EXPECT_NEAR(k.distance, std::abs(nx + ny - 1.0) / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(ChordKnee({1, 2}, {2, 1}).index, -1);
}

TEST(PlanningSetup, DoubleListsRejectJunkNamingTheParameter) {
  EXPECT_EQ(ParseDoubleList("alphas", "1, 2,4"), (std::vector<double>{1, 2, 4}));
  try {
    ParseDoubleList("alphas", "1,x");
    FAIL();
  } catch (const ExperimentError& e) {
    EXPECT_NE(std::string(e.what()).find("--alphas: 'x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseDoubleList("alphas", "1,inf"), ExperimentError);
  EXPECT_THROW(ParseDoubleList("alphas", ""), ExperimentError);
}

// overestimate.csv walks exact A*'s optimal path: the cost still to go from its start is the
// search's own cost (searches.csv), it falls along the path, and the heuristic's distance term
// never exceeds the distance still to go (it is a free-space lower bound).
TEST(HeuristicsExperiment, OverestimateRowsFollowTheOptimalPathsCostToGo) {
  const auto a = testing::RunInMemory("heuristics", 3, 2, {{"alphas", "1,2"}});
  const Table& t = a.at("searches");
  const Table& o = a.at("overestimate");
  ASSERT_GT(o.rows().size(), 0u);
  const auto run = testing::Numbers(t, "run"), radius = testing::Numbers(t, "known_radius_m"),
             alpha = testing::Numbers(t, "alpha"), risk = testing::Numbers(t, "risk_heuristic"),
             cost = testing::Numbers(t, "cost");
  std::map<std::pair<double, double>, double> optimal;  // (run, radius) -> exact A*'s cost
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (alpha[i] == 1.0 && risk[i] == 0.0) optimal[{run[i], radius[i]}] = cost[i];
  }
  const auto orun = testing::Numbers(o, "run"), oradius = testing::Numbers(o, "known_radius_m"),
             step = testing::Numbers(o, "step"), hd = testing::Numbers(o, "h_distance"),
             gd = testing::Numbers(o, "to_go_distance"), gr = testing::Numbers(o, "to_go_risk");
  int starts = 0;
  for (std::size_t i = 0; i < orun.size(); ++i) {
    SCOPED_TRACE("overestimate row " + std::to_string(i));
    EXPECT_LE(hd[i], gd[i] + 1e-9);
    if (step[i] == 0) {
      ASSERT_TRUE(optimal.count({orun[i], oradius[i]}));
      EXPECT_NEAR(gd[i] + gr[i], optimal.at({orun[i], oradius[i]}), 1e-6);
      ++starts;
    } else {
      ASSERT_GT(i, 0u);
      EXPECT_EQ(step[i], step[i - 1] + 1);
      EXPECT_LT(gd[i] + gr[i], gd[i - 1] + gr[i - 1]);
    }
  }
  EXPECT_EQ(starts, static_cast<int>(optimal.size()));  // every solved query has its path
}

TEST(HeuristicsExperiment, RatiosRespectTheWeightedAStarBoundAndRepeatForTheSameSeed) {
  const std::map<std::string, std::string> p{{"alphas", "1,2,8"}};
  const auto a = testing::RunInMemory("heuristics", 2, 2, p);
  const auto b = testing::RunInMemory("heuristics", 2, 2, p);
  const Table& t = a.at("searches");
  ASSERT_EQ(t.rows().size(), 16u);  // 2 runs x 2 map variants (10 m, 40 m) x (3 alphas + risk)
  const auto radius = testing::Numbers(t, "known_radius_m");
  EXPECT_EQ(std::set<double>(radius.begin(), radius.end()), (std::set<double>{10.0, 40.0}));
  for (const auto& [name, table] : a) testing::ExpectSameNonTimingColumns(table, b.at(name));
  const auto alpha = testing::Numbers(t, "alpha");
  const auto risk = testing::Numbers(t, "risk_heuristic");
  const auto cost = testing::Numbers(t, "cost_ratio");
  const auto expansions = testing::Numbers(t, "expansion_ratio");
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    ASSERT_TRUE(std::isfinite(cost[i])) << "row " << i << " unsolved";
    // Exact A* is optimal, so nothing is cheaper; weighted A* stays within alpha (eq. 5.9).
    EXPECT_GE(cost[i], 1.0 - 1e-9) << "row " << i;
    if (risk[i] == 0.0) {
      EXPECT_LE(cost[i], alpha[i] + 1e-9) << "row " << i;
    }
    if (alpha[i] == 1.0 && risk[i] == 0.0) {
      EXPECT_EQ(expansions[i], 1.0);
    }
  }
  // Only run 0 is pictured, with obstacles, expansions and paths.
  std::set<std::string> kinds;
  for (const auto& row : a.at("picture").rows()) {
    EXPECT_EQ(row[0], "0");
    kinds.insert(row[2]);
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"expanded", "obstacle", "path"}));
}

// A searches table made by hand: per run, (expansions, cost) of each configuration.
CsvTable ConstructedSearches(
    const std::vector<std::pair<double, std::vector<std::tuple<std::string, double, double>>>>&
        variants,
    int runs) {
  CsvTable t;
  t.path = "searches.csv";
  t.header = {"run", "known_radius_m", "config", "status", "cost", "expansions"};
  for (int r = 0; r < runs; ++r) {
    for (const auto& [radius, configs] : variants) {
      for (const auto& [name, e, c] : configs) {
        // The risk heuristic varies a little between runs, so its intervals are not degenerate.
        const double jitter = name == "risk" ? r : 0.0;
        t.rows.push_back({std::to_string(r), Table::Cell(radius), name, "solved",
                          Table::Cell(c + 0.1 * jitter), Table::Cell(e + jitter)});
      }
    }
  }
  return t;
}

TEST(HeuristicsExperiment, KneeRuleAndDominanceOnAConstructedSweep) {
  // Radius 10: normalised (x = (e - 80) / 920, y = (c - 100) / 30) the alphas lie at (1, 0),
  // (0.348, 0.033), (0.022, 0.1), (0, 1), (0, 1): the knee is alpha=4, interior, as the last two
  // points are equal. The risk heuristic (90-93 expansions, cost 102-102.3) beats it on both.
  // Radius 40: the sweep still falls at its end (90 -> 80 expansions): no interior knee.
  const std::vector<std::tuple<std::string, double, double>> flat{
      {"alpha=1", 1000, 100}, {"alpha=2", 400, 101}, {"alpha=4", 100, 103},
      {"alpha=8", 80, 130},   {"alpha=16", 80, 130}, {"risk", 90, 102}};
  const std::vector<std::tuple<std::string, double, double>> falling{
      {"alpha=1", 1000, 100}, {"alpha=2", 400, 101}, {"alpha=4", 100, 103},
      {"alpha=8", 90, 120},   {"alpha=16", 80, 130}, {"risk", 90, 102}};
  SummaryInput input;
  input.tables.emplace("searches", ConstructedSearches({{10.0, flat}, {40.0, falling}}, 4));
  CsvTable picture;
  picture.path = "picture.csv";
  input.tables.emplace("picture", picture);
  SetPlotsEnabled(false);
  const SummaryOutput out = FindExperiment("heuristics")->summarise(input);
  SetPlotsEnabled(true);
  ASSERT_EQ(out.claims.size(), 6u);  // per variant: knee inside, fewer expansions, lower cost
  EXPECT_EQ(out.claims[0].verdict, "holds") << out.claims[0].measured;
  EXPECT_NE(out.claims[0].measured.find("knee alpha=4"), std::string::npos)
      << out.claims[0].measured;
  EXPECT_EQ(out.claims[1].verdict, "holds") << out.claims[1].measured;  // 0.90-0.93 of 100
  EXPECT_EQ(out.claims[2].verdict, "holds") << out.claims[2].measured;  // 102-102.3 of 103
  EXPECT_EQ(out.claims[3].verdict, "does not hold") << out.claims[3].measured;
  EXPECT_NE(out.claims[3].measured.find("not flattened"), std::string::npos);
  EXPECT_EQ(out.claims[4].verdict, "inconclusive");  // no knee to compare against
  EXPECT_EQ(out.claims[5].verdict, "inconclusive");
}

TEST(HeuristicsExperiment, BadAlphasAreRejected) {
  EXPECT_THROW(testing::RunInMemory("heuristics", 1, 1, {{"alphas", "2,4"}}), ExperimentError);
  EXPECT_THROW(testing::RunInMemory("heuristics", 1, 1, {{"alphas", "1,0.5"}}), ExperimentError);
  EXPECT_THROW(testing::RunInMemory("heuristics", 1, 1, {{"world", "moon"}}), ExperimentError);
}

TEST(BidirectionalExperiment, ExactSearchesAgreeOnTheCostAndRunsRepeat) {
  const std::map<std::string, std::string> p{{"alphas", "1,2"}, {"wall-lengths", "0,20"}};
  const auto a = testing::RunInMemory("bidirectional", 9, 2, p);
  const auto b = testing::RunInMemory("bidirectional", 9, 2, p);
  const Table& t = a.at("searches");
  ASSERT_EQ(t.rows().size(), 16u);  // 2 runs x 2 wall lengths x 2 alphas x 2 searches
  for (const auto& [name, table] : a) testing::ExpectSameNonTimingColumns(table, b.at(name));
  const auto alpha = testing::Numbers(t, "alpha");
  const auto cost = testing::Numbers(t, "cost");
  // Rows come in (one-way, bidirectional) pairs; with alpha 1 both are exact.
  for (std::size_t i = 0; i + 1 < alpha.size(); i += 2) {
    ASSERT_TRUE(std::isfinite(cost[i]) && std::isfinite(cost[i + 1]));
    if (alpha[i] == 1.0) {
      EXPECT_NEAR(cost[i], cost[i + 1], 1e-9 * cost[i]);
    }
  }
  EXPECT_FALSE(a.at("picture").rows().empty());
  // The control and the wall share start and goal; without the wall the exact path is no longer
  // (and over open ground it is the straight line's cost at most).
  const auto length = testing::Numbers(t, "wall_length_m");
  std::map<std::pair<std::string, double>, double> exact;  // (run, length) -> alpha-1 cost
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    if (alpha[i] == 1.0) exact[{t.rows()[i][0], length[i]}] = cost[i];
  }
  for (const std::string r : {"0", "1"}) {
    ASSERT_TRUE(exact.count({r, 0.0}) && exact.count({r, 20.0}));
    EXPECT_LE(exact.at({r, 0.0}), exact.at({r, 20.0}) + 1e-9) << "run " << r;
  }
}

// The side counters (planners/bidirectional_search.h): only bidirectional rows have them; both
// sides expand, the sides meet before the returned path is found, and that happens no later than
// the search stops.
TEST(BidirectionalExperiment, SideCountersOrderTheMeetingsWithinTheExpansions) {
  const auto a =
      testing::RunInMemory("bidirectional", 4, 3, {{"alphas", "1,2"}, {"wall-lengths", "0,20"}});
  const Table& t = a.at("searches");
  const auto e = testing::Numbers(t, "expansions"), f = testing::Numbers(t, "forward_expansions"),
             first = testing::Numbers(t, "first_meet_expansions"),
             last = testing::Numbers(t, "last_meet_expansions");
  int bidirectional = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    if (i % 2 == 0) {  // rows come in (one-way, bidirectional) pairs
      EXPECT_EQ(f[i], 0);
      EXPECT_EQ(first[i], 0);
      EXPECT_EQ(last[i], 0);
      continue;
    }
    ++bidirectional;
    EXPECT_GT(f[i], 0);
    EXPECT_LT(f[i], e[i]);  // the backward side expanded too
    EXPECT_GT(first[i], 0);
    EXPECT_LE(first[i], last[i]);
    EXPECT_LE(last[i], e[i]);
  }
  EXPECT_EQ(bidirectional, 12);  // 3 runs x 2 lengths x 2 alphas
}

TEST(BidirectionalExperiment, WallEffectDividesByTheSamePlacementsControl) {
  // Two placements; without a wall bidirectional expands 1.0x and 1.2x of one-way, with the wall
  // 2.0x and 2.4x: the wall effect is exactly 2 for both, the expansion ratio 2.0 and 2.4.
  CsvTable t;
  t.path = "searches.csv";
  t.header = {"run", "alpha", "search", "status", "expansions", "wall_length_m", "seconds"};
  auto add = [&](int run, double length, double one, double bi) {
    t.rows.push_back({std::to_string(run), "2", "one-way", "solved", Table::Cell(one),
                      Table::Cell(length), "0.01"});
    t.rows.push_back({std::to_string(run), "2", "bidirectional", "solved", Table::Cell(bi),
                      Table::Cell(length), "0.02"});
  };
  add(0, 0.0, 100, 100);
  add(0, 20.0, 100, 200);
  add(1, 0.0, 100, 120);
  add(1, 20.0, 50, 120);
  SummaryInput input;
  input.tables.emplace("searches", t);
  CsvTable picture;
  picture.path = "picture.csv";
  input.tables.emplace("picture", picture);
  SetPlotsEnabled(false);
  const SummaryOutput out = FindExperiment("bidirectional")->summarise(input);
  SetPlotsEnabled(true);
  ASSERT_EQ(out.claims.size(), 3u);  // expansions, time, wall effect at the longest wall
  // Geometric mean of 2.0 and 2.4 = 2.191; with two points the interval is wide (and stays in
  // [1.5, 2.5] only if narrow): check the estimate.
  EXPECT_NE(out.claims[0].measured.find("2.191"), std::string::npos) << out.claims[0].measured;
  EXPECT_NE(out.claims[1].measured.find("2.000 [2.000, 2.000]"), std::string::npos)
      << out.claims[1].measured;  // time ratio 0.02 / 0.01 in every search
  EXPECT_EQ(out.claims[1].verdict, "holds");
  EXPECT_NE(out.claims[2].measured.find("2.000 [2.000, 2.000]"), std::string::npos)
      << out.claims[2].measured;
  EXPECT_EQ(out.claims[2].verdict, "holds");
}

}  // namespace
}  // namespace riskplan::experiments
