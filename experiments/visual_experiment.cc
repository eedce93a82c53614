// `riskplan experiment visual`: thesis ch. 6.3, fig. 6.4-6.6 — the trajectories of the `risk`,
// `prior` and `smooth` strategies over the two-house world (maps/worlds/two-houses.yaml: houses
// at x 15-25 and 35-45, y 8-16, 6 m high with an 8 m ridge over y 10-14; the street at y 18-24),
// from (start-x, 12.5) to (goal-x, 12.5) on the 2.5 m goal layer, along the row of houses. Run r is
// a seed (camera noise, gusts) derived from the master seed and r; every strategy flies it.
//
// The thesis's claims become numbers per flight (flights.csv), from the flight log's states:
//   gap_min_altitude_m  lowest altitude while x is between the houses (26-34 m);
//   house_altitude_m    median altitude while over a house's x-extent (15-25, 35-45 m);
//   dip_m               house_altitude_m - gap_min_altitude_m: "descends between the houses"
//                       when the mean over the seeds is surely above 1 m (one planning cell),
//                       "holds its altitude" when surely below;
//   altitude_std_m      the altitude's standard deviation over x 15-45 m;
//   max_lateral_m       the largest |y - 12.5| over x 15-45 m: the street's middle (y = 21) is
//                       8.5 m away, so "swerves to the street's middle" means more than half that;
//                       `smooth` against `prior` is also compared paired by seed.
//   setpoint_lateral_m  the same for the follower's reference point: flown minus setpoint is the
//                       follower's share of the swerve;
//   setpoint_lane_changes  how often the reference point crosses from one 1 m cell row (lane) to
//                       another over x 15-45;
//   max_lateral_y_m     the y where max_lateral_m was reached (below 12: south of the houses);
//   max_axis_offset_m   the largest |y - 12| over x 15-45, from the houses' centre line: the
//                       flight line lies 0.5 m north of it, so a lane south of the houses is 1 m
//                       further from the line than its mirror lane north; this measure is not.
// trajectory.csv holds the positions at 10 Hz for the plots, obstacles.csv the houses.
//
// Where a swerve comes from (replans.csv): every plan of a `prior` or `smooth` flight is planned
// again, on the map it was made on and from the same state, by both strategies (they share the
// map's risk model and differ only in the costs and the graph), with the flight's planner and
// with exact A* (no expansion budget, no risk heuristic). Each plan's swerve is its cells' largest
// |y - 12.5| over x 15-45 from 3 m ahead of the vehicle on (NaN when none lies there). On one map
// and state, `smooth`'s plan against `prior`'s is the cost model's part. passes.csv: once a flight
// is past x = 45, both strategies plan one pass from (10.5, 12.5, 9.5) to the goal on its map (the
// same start and map for both); lanes.csv: on that map, each 1 m row of cells of the cruise layer,
// its known cells and those above the risk ceiling. --smooth-factor sets the turn factor alone.
//
// Over or around (over_or_around.csv): at every `risk` replan before the first house (x < 15),
// on its map of the moment, three plans with their cost terms: the flown one, exact A* to the
// goal (best), and the cheapest exact plan through a cell over the first house (over).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/flight_runs.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/framework/verdict.h"
#include "riskplan/sim/replanning.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::experiments {
namespace {

constexpr sim::Strategy kVisualStrategies[] = {sim::Strategy::kRisk, sim::Strategy::kPrior,
                                               sim::Strategy::kSmooth};
// The row of houses is centred on y = 12, a cell boundary of the 1 m planning grid: the flight
// line is the cell row 12-13 (centre 12.5), so that start and goal are cell centres (a goal off a
// centre can be further than the 0.5 m goal tolerance from where the path ends).
constexpr double kRowY = 12.5;
constexpr double kHousesY = 12.0;  // the houses' centre line

struct Shape {
  double gap_min = 0, house = 0, dip = 0, std = 0, lateral = 0, setpoint_lateral = 0;
  double lateral_y = kRowY, axis_offset = 0;
  int setpoint_lane_changes = 0;
  int samples = 0;
};

Shape MeasureShape(const std::vector<sim::StateRecord>& states) {
  Shape s;
  std::vector<double> over_houses, along;
  double gap_min = std::numeric_limits<double>::infinity();
  constexpr int kNoLane = std::numeric_limits<int>::min();
  int last_lane = kNoLane;
  for (const sim::StateRecord& st : states) {
    if (st.x_m >= 26 && st.x_m <= 34) gap_min = std::min(gap_min, st.z_m);
    if ((st.x_m >= 15 && st.x_m <= 25) || (st.x_m >= 35 && st.x_m <= 45)) {
      over_houses.push_back(st.z_m);
    }
    if (st.x_m >= 15 && st.x_m <= 45) {
      along.push_back(st.z_m);
      if (std::abs(st.y_m - kRowY) > s.lateral) {
        s.lateral = std::abs(st.y_m - kRowY);
        s.lateral_y = st.y_m;
      }
      s.axis_offset = std::max(s.axis_offset, std::abs(st.y_m - kHousesY));
      const int lane = static_cast<int>(std::floor(st.sp_y_m));
      if (last_lane != kNoLane && lane != last_lane) ++s.setpoint_lane_changes;
      last_lane = lane;
      s.setpoint_lateral = std::max(s.setpoint_lateral, std::abs(st.sp_y_m - kRowY));
    }
  }
  s.samples = static_cast<int>(along.size());
  if (over_houses.empty() || !std::isfinite(gap_min)) return s;
  s.gap_min = gap_min;
  s.house = Median(over_houses);
  s.dip = s.house - s.gap_min;
  double mean = 0;
  for (double z : along) mean += z;
  mean /= static_cast<double>(along.size());
  double var = 0;
  for (double z : along) var += (z - mean) * (z - mean);
  s.std = std::sqrt(var / static_cast<double>(along.size()));
  return s;
}

// A plan's swerve: the largest |y - 12.5| of its cells' centres with x in [max(15, from_x), 45] m;
// NaN when no cell lies there (a failed plan, or one made past the houses).
double PlanLateral(const std::vector<Cell>& cells, const GridGeometry& g,
                   double from_x = -std::numeric_limits<double>::infinity()) {
  double lateral = std::numeric_limits<double>::quiet_NaN();
  for (const Cell& c : cells) {
    const Point3 p = g.Center(c);
    if (p.x < std::max(15.0, from_x) || p.x > 45) continue;
    const double d = std::abs(p.y - kRowY);
    lateral = std::isnan(lateral) ? d : std::max(lateral, d);
  }
  return lateral;
}

// The y of the cell where PlanLateral is reached (the first such cell; NaN when none).
double PlanLateralY(const std::vector<Cell>& cells, const GridGeometry& g, double from_x) {
  const double lateral = PlanLateral(cells, g, from_x);
  for (const Cell& c : cells) {
    const Point3 p = g.Center(c);
    if (p.x < std::max(15.0, from_x) || p.x > 45) continue;
    if (std::abs(p.y - kRowY) == lateral) return p.y;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The cross plans (file comment): each of `prior` and `smooth`, with the flight's planner and
// with exact A*.
struct CrossPlan {
  sim::Strategy strategy;
  bool exact;
  const char* column;
};
constexpr CrossPlan kCrossPlans[] = {
    {sim::Strategy::kPrior, false, "prior_lateral_m"},
    {sim::Strategy::kSmooth, false, "smooth_lateral_m"},
    {sim::Strategy::kPrior, true, "prior_exact_lateral_m"},
    {sim::Strategy::kSmooth, true, "smooth_exact_lateral_m"},
};

// The plan `cross` makes on the mission's current map from the replan's input. Throws
// ExperimentError when the policy cannot be made (it could for the flight, so a bug).
// The plan `cross` makes on the mission's current map from `in` to `target`.
std::optional<sim::PlanResult> PlanTo(const sim::Mission& mission, const Eigen::Vector3d& target,
                                      const sim::ReplanInput& in, const CrossPlan& cross) {
  const sim::MissionOptions& o = mission.options();
  const sim::StrategyConfig strategy = sim::MakeStrategy(cross.strategy, o.strategy_parameters);
  sim::PlannerChoice choice = o.planner;
  if (cross.exact) {
    choice.planner = "astar";
    choice.max_expansions = 0;
    choice.risk_heuristic = false;
  }
  std::string error;
  std::unique_ptr<sim::ReplanningPolicy> policy =
      sim::MakeReplanningPolicy(mission.map(), strategy, choice, &error);
  if (!policy) throw ExperimentError("cross plan " + std::string(cross.column) + ": " + error);
  policy->SetGoal(target);
  return policy->OnMapUpdate(in);
}

std::optional<sim::PlanResult> CrossPlanOn(const sim::Mission& mission, int goal,
                                           const sim::ReplanInput& in, const CrossPlan& cross) {
  return PlanTo(mission, mission.goals().at(static_cast<std::size_t>(goal)), in, cross);
}

// `risk`'s choice between over and around (file comment): at each of its replans before the
// first house (x < 15), on its map of the moment, its own plan, the best plan (exact A*) and the
// best plan over the first house: the cheapest of exact A* to one of kOverPoints, then exact A*
// from there to the goal; its cost is the two legs' sum (`risk` prices no turns, so the join
// costs nothing). The points lie over the house's middle (x 20.5), in the first layer above the
// roof at each row of the house (6 m at y 8-10 and 14-16, 8 m at the ridge, y 10-14) and the
// layer above that.
constexpr double kDecisionX = 15.0;
const Eigen::Vector3d kOverPoints[] = {
    {20.5, 8.5, 6.5},  {20.5, 9.5, 6.5},  {20.5, 14.5, 6.5}, {20.5, 15.5, 6.5},
    {20.5, 8.5, 7.5},  {20.5, 9.5, 7.5},  {20.5, 14.5, 7.5}, {20.5, 15.5, 7.5},
    {20.5, 12.5, 8.5}, {20.5, 11.5, 8.5}, {20.5, 12.5, 9.5}, {20.5, 11.5, 9.5},
};
constexpr CrossPlan kRiskExact = {sim::Strategy::kRisk, true, "risk_exact"};

void AddDecisionRow(Table& table, int run, const std::string& seed, const sim::ReplanInput& in,
                    const std::string& plan, const std::optional<sim::PlanResult>& a,
                    const std::optional<sim::PlanResult>& b = std::nullopt) {
  const bool solved = a && a->summary.solved() && (!b || b->summary.solved());
  CostBreakdown sum;
  if (solved) {
    for (const std::optional<sim::PlanResult>* p : {&a, &b}) {
      if (!*p) continue;
      const CostBreakdown& c = (*p)->summary.breakdown;
      sum.horizontal_meters += c.horizontal_meters;
      sum.up_meters += c.up_meters;
      sum.down_meters += c.down_meters;
      sum.distance_cost += c.distance_cost;
      sum.risk_cost += c.risk_cost;
      sum.total += c.total;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto value = [&](double v) { return Table::Cell(solved ? v : nan); };
  AddRunRow(
      table, run,
      {Table::Cell(seed), Table::Cell(in.time_in_seconds), Table::Cell(in.position_in_meters.x()),
       Table::Cell(plan), Table::Cell(solved ? std::string("solved") : std::string("none")),
       value(sum.total), value(sum.distance_cost), value(sum.risk_cost),
       value(sum.horizontal_meters), value(sum.up_meters), value(sum.down_meters)});
}

// A replan's swerve counts the cells from 3 m ahead of the vehicle on: from there on, every plan
// has the room to change lanes (one diagonal cell each), so it says where the plan goes, not
// where the vehicle already is.
double AheadX(const sim::ReplanInput& in) { return in.position_in_meters.x() + 3.0; }

double CrossPlanLateral(const sim::Mission& mission, int goal, const sim::ReplanInput& in,
                        const CrossPlan& cross) {
  const std::optional<sim::PlanResult> r = CrossPlanOn(mission, goal, in, cross);
  return r ? PlanLateral(r->cells, mission.map().geometry(), AheadX(in))
           : std::numeric_limits<double>::quiet_NaN();
}

// The pass planned on the map a flight built up to the second house's far end (x 45): from
// (10.5, 12.5, 9.5), cruise altitude 4.5 m before the first house, heading +x, to the goal.
constexpr double kPassStartX = 10.5, kPassStartZ = 9.5, kPassMapX = 45.0;

// The pass's largest lateral offset, the y of that cell's centre (the side), and how often it
// moves from one row of cells to another over x 15-45 (lane changes).
struct PassShape {
  double lateral = std::numeric_limits<double>::quiet_NaN();
  double y = std::numeric_limits<double>::quiet_NaN();
  int lane_changes = 0;
};

// One row per lane y 4-21 (cell rows) at the pass's layer: over x 15-45, how many cells are known,
// how many lie over the strategy's risk ceiling, and their mean and largest risk.
void AddLaneRows(Table& table, int run, const std::string& seed, const std::string& map_of,
                 const sim::Mission& mission) {
  const maps::RiskOcTree& map = mission.map();
  const GridGeometry& g = map.geometry();
  const double ceiling = mission.strategy().cost.max_cell_risk;
  const int z = static_cast<int>(std::floor((kPassStartZ - g.origin().z) / g.resolution()));
  for (int y = 4; y <= 21; ++y) {
    int cells = 0, known = 0, over = 0;
    double sum = 0, max = 0;
    for (int x = 0; x < g.nx(); ++x) {
      const Cell cell{x, y, z};
      const Point3 p = g.Center(cell);
      if (p.x < 15 || p.x > 45 || !g.Contains(cell)) continue;
      const CellId id = g.Id(cell);
      const double risk = map.Risk(id);
      ++cells;
      known += map.IsKnown(id);
      over += !WithinRiskCeiling(risk, ceiling);
      sum += risk;
      max = std::max(max, risk);
    }
    if (cells == 0) continue;
    AddRunRow(table, run,
              {Table::Cell(seed), Table::Cell(map_of), Table::Cell(g.Center(Cell{0, y, z}).y),
               Table::Cell(g.Center(Cell{0, y, z}).z), Table::Cell(cells), Table::Cell(known),
               Table::Cell(over), Table::Cell(sum / cells), Table::Cell(max)});
  }
}

PassShape MeasurePass(const std::vector<Cell>& cells, const GridGeometry& g) {
  PassShape s;
  s.lateral = PlanLateral(cells, g);
  int last_y = -1;
  for (const Cell& c : cells) {
    const Point3 p = g.Center(c);
    if (p.x < 15 || p.x > 45) continue;
    if (std::abs(p.y - kRowY) == s.lateral) s.y = p.y;
    if (last_y >= 0 && c.y != last_y) ++s.lane_changes;
    last_y = c.y;
  }
  return s;
}

void RunVisual(ExperimentContext& ctx) {
  const maps::World world = LoadWorldOrThrow(ctx.String("world"));
  FlightConfig base;
  base.planner = ctx.String("planner");
  base.small_camera = ctx.quick();
  ApplyPresetParameters(ctx, &base);
  // The turn factor of every strategy that prices turns (smooth, and its cross plans); -1: the
  // cost preset's.
  const double smooth_factor = ctx.Double("smooth-factor");
  if (!(smooth_factor >= 0 || smooth_factor == -1) || !std::isfinite(smooth_factor)) {
    throw ExperimentError("smooth-factor = " + ctx.String("smooth-factor") +
                          " must be >= 0, or -1 for the cost preset's");
  }
  base.start = Eigen::Vector3d(ctx.Double("start-x"), kRowY, 2.5);
  base.explicit_goals = {Eigen::Vector3d(ctx.Double("goal-x"), kRowY, 2.5)};
  base.goal_timeout_in_seconds = 120.0;
  Table& flights = ctx.table("flights", {{"seed"},
                                         {"strategy"},
                                         {"status"},
                                         {"reached"},
                                         {"time_s"},
                                         {"energy_j"},
                                         {"distance_m"},
                                         {"expansions"},
                                         {"samples"},
                                         {"gap_min_altitude_m"},
                                         {"house_altitude_m"},
                                         {"dip_m"},
                                         {"altitude_std_m"},
                                         {"max_lateral_m"},
                                         {"setpoint_lateral_m"},
                                         {"max_lateral_y_m"},
                                         {"max_axis_offset_m"},
                                         {"setpoint_lane_changes"}});
  std::vector<Column> replan_columns = {{"seed"}, {"strategy"}, {"time_s"},         {"x_m"},
                                        {"y_m"},  {"vy_mps"},   {"plan_lateral_m"}, {"plan_y_m"}};
  for (const CrossPlan& cross : kCrossPlans) replan_columns.push_back({cross.column});
  Table& replans = ctx.table("replans", replan_columns);
  // The rows of cells (lanes) at the cruise layer over x 15-45 on the same map as the passes: why
  // a pass keeps the distance it does.
  Table& lanes = ctx.table("lanes", {{"seed"},
                                     {"map"},
                                     {"y_m"},
                                     {"z_m"},
                                     {"cells"},
                                     {"known"},
                                     {"over_ceiling"},
                                     {"mean_risk"},
                                     {"max_risk"}});
  Table& passes = ctx.table("passes", {{"seed"},
                                       {"map"},
                                       {"strategy"},
                                       {"exact"},
                                       {"status"},
                                       {"lateral_m"},
                                       {"y_m"},
                                       {"lane_changes"}});
  Table& decisions = ctx.table("over_or_around", {{"seed"},
                                                  {"time_s"},
                                                  {"x_m"},
                                                  {"plan"},
                                                  {"status"},
                                                  {"cost"},
                                                  {"distance_cost"},
                                                  {"risk_cost"},
                                                  {"horizontal_m"},
                                                  {"up_m"},
                                                  {"down_m"}});
  Table& trajectory =
      ctx.table("trajectory", {{"strategy"}, {"time_s"}, {"x_m"}, {"y_m"}, {"z_m"}});
  ctx.SetWorkUnits(static_cast<std::int64_t>(ctx.MyRuns().size()) * 3);
  for (int run : ctx.MyRuns()) {
    FlightConfig c = base;
    c.seed = ctx.RunSeed(run);
    for (sim::Strategy strategy : kVisualStrategies) {
      c.strategy = strategy;
      const std::string name(EnumToString(strategy));
      PlanHook hook;
      bool passed = false;
      if (strategy == sim::Strategy::kRisk) {
        hook = [&](const sim::Mission& mission, int goal, const sim::ReplanInput& in,
                   const sim::PlanResult& r) {
          if (in.position_in_meters.x() >= kDecisionX) return;
          const std::string seed = std::to_string(c.seed);
          AddDecisionRow(decisions, run, seed, in, "flown", r);
          AddDecisionRow(decisions, run, seed, in, "best",
                         CrossPlanOn(mission, goal, in, kRiskExact));
          std::optional<sim::PlanResult> best_up, best_down;
          for (const Eigen::Vector3d& over : kOverPoints) {
            std::optional<sim::PlanResult> up = PlanTo(mission, over, in, kRiskExact), down;
            if (!up || !up->summary.solved()) continue;
            sim::ReplanInput from = in;
            from.position_in_meters = over;
            down = CrossPlanOn(mission, goal, from, kRiskExact);
            if (!down || !down->summary.solved()) continue;
            if (!best_up || up->summary.cost + down->summary.cost <
                                best_up->summary.cost + best_down->summary.cost) {
              best_up = std::move(up);
              best_down = std::move(down);
            }
          }
          AddDecisionRow(decisions, run, seed, in, "over", best_up, best_down);
        };
      } else {  // `risk`'s map prices unknown space differently
        hook = [&](const sim::Mission& mission, int goal, const sim::ReplanInput& in,
                   const sim::PlanResult& r) {
          if (!passed && in.position_in_meters.x() > kPassMapX) {
            passed = true;
            sim::ReplanInput pass = in;
            pass.position_in_meters = Eigen::Vector3d(kPassStartX, kRowY, kPassStartZ);
            pass.velocity_in_meters_per_second = Eigen::Vector3d(1.0, 0.0, 0.0);
            AddLaneRows(lanes, run, std::to_string(c.seed), name, mission);
            for (const CrossPlan& cross : kCrossPlans) {
              const std::optional<sim::PlanResult> p = CrossPlanOn(mission, goal, pass, cross);
              const PassShape shape =
                  p ? MeasurePass(p->cells, mission.map().geometry()) : PassShape{};
              AddRunRow(passes, run,
                        {Table::Cell(std::to_string(c.seed)), Table::Cell(name),
                         Table::Cell(std::string(EnumToString(cross.strategy))),
                         Table::Cell(cross.exact ? 1 : 0),
                         Table::Cell(p ? std::string(EnumToString(p->summary.status))
                                       : std::string("none")),
                         Table::Cell(shape.lateral), Table::Cell(shape.y),
                         Table::Cell(shape.lane_changes)});
            }
          }
          std::vector<std::string> row = {
              Table::Cell(std::to_string(c.seed)),
              Table::Cell(name),
              Table::Cell(in.time_in_seconds),
              Table::Cell(in.position_in_meters.x()),
              Table::Cell(in.position_in_meters.y()),
              Table::Cell(in.velocity_in_meters_per_second.y()),
              Table::Cell(PlanLateral(r.cells, mission.map().geometry(), AheadX(in))),
              Table::Cell(PlanLateralY(r.cells, mission.map().geometry(), AheadX(in)))};
          for (const CrossPlan& cross : kCrossPlans) {
            row.push_back(Table::Cell(CrossPlanLateral(mission, goal, in, cross)));
          }
          AddRunRow(replans, run, row);
        };
      }
      sim::MissionOptions options = MakeFlightOptions(c);
      if (smooth_factor >= 0) options.strategy_parameters.smooth_factor = smooth_factor;
      const FlightResult f = FlyMission(world, options, hook);
      const Shape shape = MeasureShape(f.log.States());
      const sim::MissionSummary& s = f.summary;
      AddRunRow(flights, run,
                {Table::Cell(std::to_string(c.seed)), Table::Cell(name),
                 Table::Cell(std::string(EnumToString(s.status))), Table::Cell(s.goals_reached),
                 Table::Cell(s.simulated_time_in_seconds), Table::Cell(s.energy_in_joules),
                 Table::Cell(s.distance_flown_in_meters), Table::Cell(s.expansions),
                 Table::Cell(shape.samples), Table::Cell(shape.gap_min), Table::Cell(shape.house),
                 Table::Cell(shape.dip), Table::Cell(shape.std), Table::Cell(shape.lateral),
                 Table::Cell(shape.setpoint_lateral), Table::Cell(shape.lateral_y),
                 Table::Cell(shape.axis_offset), Table::Cell(shape.setpoint_lane_changes)});
      AddTrajectoryRows(trajectory, run, name, f.log, 10.0);
      if (strategy == kVisualStrategies[0]) {
        AddObstacleRows(ctx.table("obstacles", ObstacleColumns()), run, f.log);
      }
      ctx.UnitDone();
    }
  }
}

// The lanes of the cruise layer on the passes' maps (lanes.csv): per row of cells y 7-17, the
// mean number of its 30 cells over x 15-45 above the risk ceiling, the flights with any, and the
// mean number known, on each strategy's maps. Empty without lanes.csv.
// `risk`'s last choice before the first house (over_or_around.csv): per flight its last replan
// with x < 15; per plan the mean of each cost term over the flights, and over minus best.
std::string DecisionMarkdown(const SummaryInput& input) {
  if (!input.tables.count("over_or_around")) return "";
  const CsvTable& d = input.tables.at("over_or_around");
  const std::vector<double> run = d.Numbers("run"), time = d.Numbers("time_s");
  const std::vector<std::string> plan = d.Strings("plan");
  const char* terms[] = {"cost", "distance_cost", "risk_cost", "horizontal_m", "up_m", "down_m"};
  std::map<int, double> last;  // run -> time of its last replan before the house
  for (std::size_t i = 0; i < d.rows.size(); ++i) {
    const int r = static_cast<int>(run[i]);
    if (!last.count(r) || time[i] > last[r]) last[r] = time[i];
  }
  std::map<std::string, std::vector<std::vector<double>>> by_plan;  // plan -> term -> flights
  std::map<int, std::map<std::string, double>> cost_of;             // run -> plan -> cost
  for (const char* name : {"flown", "best", "over"}) by_plan[name].resize(std::size(terms));
  for (std::size_t k = 0; k < std::size(terms); ++k) {
    const std::vector<double> v = d.Numbers(terms[k]);
    for (std::size_t i = 0; i < d.rows.size(); ++i) {
      const int r = static_cast<int>(run[i]);
      if (time[i] != last[r] || !by_plan.count(plan[i]) || !std::isfinite(v[i])) continue;
      by_plan[plan[i]][k].push_back(v[i]);
      if (k == 0) cost_of[r][plan[i]] = v[i];
    }
  }
  std::vector<std::vector<std::string>> rows;
  for (const char* name : {"flown", "best", "over"}) {
    std::vector<std::string> row = {name, std::to_string(by_plan[name][0].size())};
    for (const std::vector<double>& v : by_plan[name]) {
      double sum = 0;
      for (double x : v) sum += x;
      row.push_back(v.empty() ? "n/a" : FormatFixed(sum / static_cast<double>(v.size()), 2));
    }
    rows.push_back(row);
  }
  // Over all replans before the house: how many priced over above best, and the smallest margin.
  std::map<std::pair<int, double>, std::map<std::string, double>> at;  // (run, time) -> plan
  {
    const std::vector<double> c = d.Numbers("cost");
    for (std::size_t i = 0; i < d.rows.size(); ++i) {
      if (std::isfinite(c[i])) at[{static_cast<int>(run[i]), time[i]}][plan[i]] = c[i];
    }
  }
  int replans = 0, dearer = 0;
  double margin = std::numeric_limits<double>::infinity();
  for (const auto& [key, costs] : at) {
    if (!costs.count("over") || !costs.count("best")) continue;
    ++replans;
    dearer += costs.at("over") > costs.at("best");
    margin = std::min(margin, costs.at("over") - costs.at("best"));
  }
  std::vector<double> extra;  // over minus best, per flight
  for (const auto& [r, costs] : cost_of) {
    if (costs.count("over") && costs.count("best"))
      extra.push_back(costs.at("over") - costs.at("best"));
  }
  const Interval i = extra.size() >= 2 ? MeanInterval(extra) : Interval{NAN, NAN, NAN};
  return "\n\n`risk` over or around the first house, on its map at its last replan before x = "
         "15 m (over_or_around.csv; mean over the flights): *flown*: the plan it flew; *best*: "
         "exact A* to the goal; *over*: the cheapest exact A* plan through a cell over the first "
         "house (x 20.5, the first two layers above its roof at each row), then on to the goal. "
         "Over minus best: " +
         FormatFixed(i.estimate, 2) + " [" + FormatFixed(i.low, 2) + ", " + FormatFixed(i.high, 2) +
         "] over " + std::to_string(extra.size()) + " flights. Over all " +
         std::to_string(replans) + " replans before the house with both plans, over is dearer at " +
         std::to_string(dearer) + ", by at least " + FormatFixed(margin, 2) + ".\n\n" +
         MarkdownTable({"plan", "flights", "cost", "distance cost", "risk cost", "horizontal m",
                        "up m", "down m"},
                       rows);
}

std::string LaneMarkdown(const SummaryInput& input) {
  if (!input.tables.count("lanes")) return "";
  const CsvTable& l = input.tables.at("lanes");
  const std::vector<std::string> map_of = l.Strings("map");
  const std::vector<double> y = l.Numbers("y_m"), over = l.Numbers("over_ceiling"),
                            known = l.Numbers("known"), z = l.Numbers("z_m");
  struct Lane {
    double over = 0, known = 0;
    int maps = 0, with_over = 0;
  };
  std::map<double, std::map<std::string, Lane>> lanes;
  for (std::size_t i = 0; i < l.rows.size(); ++i) {
    if (y[i] < 7 || y[i] > 17) continue;
    Lane& lane = lanes[y[i]][map_of[i]];
    lane.over += over[i];
    lane.known += known[i];
    ++lane.maps;
    lane.with_over += over[i] > 0;
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [lane_y, by] : lanes) {
    std::vector<std::string> row = {FormatFixed(lane_y, 1),
                                    FormatFixed(std::abs(lane_y - kRowY), 1)};
    for (const char* name : {"prior", "smooth"}) {
      const auto it = by.find(name);
      if (it == by.end() || it->second.maps == 0) {
        row.push_back("n/a");
        continue;
      }
      const Lane& lane = it->second;
      row.push_back(FormatFixed(lane.over / lane.maps, 1) + " (" + std::to_string(lane.with_over) +
                    " of " + std::to_string(lane.maps) + "), " +
                    FormatFixed(lane.known / lane.maps, 1) + " known");
    }
    rows.push_back(row);
  }
  return "\n\nThe cruise layer's rows of cells (lanes) on the passes' maps, at z = " +
         (z.empty() ? std::string("n/a") : FormatFixed(z.front(), 1)) +
         " m: of each row's 30 cells over x 15-45, how many lie above the risk ceiling (mean "
         "over the maps, and in how many maps any does), and how many are known (lanes.csv). A "
         "never-observed cell above the ceiling gets its risk from its neighbours.\n\n" +
         MarkdownTable({"lane y", "from the row", "prior's maps", "smooth's maps"}, rows);
}

// Where the swerve comes from (file comment), per flown strategy: the follower's share (flown
// minus setpoint), the side and the offset from the houses' centre line; the pass planned on the
// flight's own map by both cost models (same map, same start); and the largest swerve the replans
// at x 13-42 m planned ahead with either cost model from the flight's state. Empty for folders
// written before replans.csv and passes.csv existed.
std::string SwerveCauseMarkdown(const SummaryInput& input) {
  if (!input.tables.count("replans") || !input.tables.count("passes")) return "";
  const CsvTable& f = input.tables.at("flights");
  const CsvTable& p = input.tables.at("passes");
  const CsvTable& r = input.tables.at("replans");
  if (f.ColumnIndex("setpoint_lane_changes") < 0) return "";
  const std::vector<std::string> fs = f.Strings("strategy");
  const std::vector<double> frun = f.Numbers("run"), flown = f.Numbers("max_lateral_m"),
                            setpoint = f.Numbers("setpoint_lateral_m"),
                            side_y = f.Numbers("max_lateral_y_m"),
                            axis = f.Numbers("max_axis_offset_m"),
                            lane_changes = f.Numbers("setpoint_lane_changes");
  const std::vector<std::string> pmap = p.Strings("map"), pcost = p.Strings("strategy");
  const std::vector<double> prun = p.Numbers("run"), pexact = p.Numbers("exact"),
                            plat = p.Numbers("lateral_m"), pturns = p.Numbers("lane_changes");
  const std::vector<std::string> rs = r.Strings("strategy");
  const std::vector<double> rrun = r.Numbers("run"), rx = r.Numbers("x_m"),
                            rprior = r.Numbers("prior_lateral_m"),
                            rsmooth = r.Numbers("smooth_lateral_m"),
                            rplan = r.Numbers("plan_lateral_m"), rplan_y = r.Numbers("plan_y_m");
  auto interval = [](const std::vector<double>& v) {
    return v.size() >= 2 ? FormatInterval(MeanInterval(v), 2) : std::string("n/a");
  };
  auto mean = [](const std::vector<double>& v) {
    if (v.empty()) return std::string("n/a");
    double sum = 0;
    for (double x : v) sum += x;
    return FormatFixed(sum / static_cast<double>(v.size()), 2);
  };
  std::vector<std::vector<std::string>> flight_rows, plan_rows;
  std::map<std::string, std::map<int, std::pair<double, double>>> by_run;  // lateral, axis
  for (sim::Strategy strategy : {sim::Strategy::kPrior, sim::Strategy::kSmooth}) {
    const std::string name(EnumToString(strategy));
    std::vector<double> fl, sp, follower, ax, changes;
    int south = 0;
    for (std::size_t i = 0; i < f.rows.size(); ++i) {
      if (fs[i] != name) continue;
      fl.push_back(flown[i]);
      sp.push_back(setpoint[i]);
      follower.push_back(flown[i] - setpoint[i]);
      ax.push_back(axis[i]);
      changes.push_back(lane_changes[i]);
      south += side_y[i] < kHousesY;
      by_run[name][static_cast<int>(frun[i])] = {flown[i], axis[i]};
    }
    // The side of each flight's first plan off the row (a swerve of 2 m or more), and whether the
    // flight's largest swerve lies on that side.
    std::map<int, double> first_side;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      if (rs[i] == name && rplan[i] >= 2 && !first_side.count(static_cast<int>(rrun[i]))) {
        first_side[static_cast<int>(rrun[i])] = rplan_y[i];
      }
    }
    int first_south = 0, first_south_kept = 0;
    for (std::size_t i = 0; i < f.rows.size(); ++i) {
      const auto it = first_side.find(static_cast<int>(frun[i]));
      if (fs[i] != name || it == first_side.end() || !(it->second < kHousesY)) continue;
      ++first_south;
      first_south_kept += side_y[i] < kHousesY;
    }
    flight_rows.push_back({name, std::to_string(fl.size()), interval(fl), interval(sp),
                           interval(follower), interval(changes),
                           std::to_string(first_south) + " / " + std::to_string(first_south_kept),
                           std::to_string(south), interval(ax)});
    // Per run: the passes by cost model and exactness.
    std::map<int, std::map<std::pair<std::string, int>, std::pair<double, double>>> pass;
    for (std::size_t i = 0; i < p.rows.size(); ++i) {
      if (pmap[i] == name && std::isfinite(plat[i])) {
        pass[static_cast<int>(prun[i])][{pcost[i], static_cast<int>(pexact[i])}] = {plat[i],
                                                                                    pturns[i]};
      }
    }
    std::vector<double> pass_prior, pass_smooth, pass_diff, pass_diff_exact, turns_prior,
        turns_smooth, flown_over_pass;
    for (const auto& [run, by] : pass) {
      const auto pr = by.find({"prior", 0}), sm = by.find({"smooth", 0}),
                 pre = by.find({"prior", 1}), sme = by.find({"smooth", 1});
      if (pr == by.end() || sm == by.end()) continue;
      pass_prior.push_back(pr->second.first);
      pass_smooth.push_back(sm->second.first);
      pass_diff.push_back(sm->second.first - pr->second.first);
      turns_prior.push_back(pr->second.second);
      turns_smooth.push_back(sm->second.second);
      if (pre != by.end() && sme != by.end()) {
        pass_diff_exact.push_back(sme->second.first - pre->second.first);
      }
      const auto own = by.find({name, 0});
      const auto flight = by_run[name].find(run);
      if (own != by.end() && flight != by_run[name].end()) {
        flown_over_pass.push_back(flight->second.first - own->second.first);
      }
    }
    // Per run: the largest swerve planned ahead by each cost model, and the replans where
    // prior's costs plan nearer to / farther from the row than smooth's.
    std::map<int, std::pair<double, double>> ahead;
    int nearer = 0, farther = 0, compared = 0;
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      if (rs[i] != name || rx[i] < 13 || rx[i] >= 42) continue;
      auto [it, fresh] = ahead.try_emplace(static_cast<int>(rrun[i]), -1.0, -1.0);
      if (std::isfinite(rprior[i])) it->second.first = std::max(it->second.first, rprior[i]);
      if (std::isfinite(rsmooth[i])) it->second.second = std::max(it->second.second, rsmooth[i]);
      if (std::isfinite(rprior[i]) && std::isfinite(rsmooth[i])) {
        ++compared;
        nearer += rprior[i] < rsmooth[i];
        farther += rprior[i] > rsmooth[i];
      }
    }
    std::vector<double> ahead_prior, ahead_smooth;
    for (const auto& [run, v] : ahead) {
      if (v.first < 0 || v.second < 0) continue;
      ahead_prior.push_back(v.first);
      ahead_smooth.push_back(v.second);
    }
    auto percent = [&](int n) {
      return compared > 0 ? FormatFixed(100.0 * n / compared, 0) : std::string("n/a");
    };
    plan_rows.push_back(
        {name, interval(pass_prior), interval(pass_smooth), interval(pass_diff),
         interval(pass_diff_exact), mean(turns_prior) + " / " + mean(turns_smooth),
         interval(flown_over_pass), interval(ahead_prior), interval(ahead_smooth),
         percent(nearer) + " / " + percent(farther) + " of " + std::to_string(compared)});
  }
  std::vector<double> diff_lateral, diff_axis;
  for (const auto& [run, v] : by_run["smooth"]) {
    const auto it = by_run["prior"].find(run);
    if (it == by_run["prior"].end()) continue;
    diff_lateral.push_back(v.first - it->second.first);
    diff_axis.push_back(v.second - it->second.second);
  }
  return "\n\nWhere the swerve comes from (metres; mean [95 % interval] over the flights). "
         "*Setpoint*: the follower's reference point's max |y - 12.5| over x 15-45, and how "
         "often it crosses from one 1 m cell row to another there. *First plan off the row*: the "
         "flight's first plan that swerves 2 m or more (replans.csv): how many went south, and "
         "in how many of those the flight's largest swerve stayed south. *South*: "
         "flights whose largest swerve lies south of the houses, where a lane is 1 m further "
         "from the flight line than its mirror north; *from the houses' centre line*: max |y - "
         "12| over x 15-45, which does not depend on the side.\n\n" +
         MarkdownTable({"flights of", "flights", "flown", "setpoint", "flown - setpoint",
                        "setpoint lane changes", "first plan off the row south / kept", "south",
                        "from the houses' centre line"},
                       flight_rows) +
         "\nsmooth minus prior, paired by seed: max |y - 12.5| " + interval(diff_lateral) +
         ", max |y - 12| " + interval(diff_axis) +
         ".\n\n*Pass*: a plan on the map the flight had built when it passed x = 45, from (10.5, "
         "12.5, 9.5) heading +x to the goal, with each strategy's costs (the flights' planner; "
         "*exact*: A* without budget or risk heuristic), its max |y - 12.5| over x 15-45 and its "
         "lane changes there (passes.csv). *Planned ahead*: the largest max |y - 12.5|, counted "
         "from 3 m ahead of the vehicle, of the plans each strategy's costs make from the flight's "
         "state and map at its replans with the vehicle at x 13-42 (replans.csv); the last column "
         "counts those replans where prior's costs plan nearer to the row than smooth's, and "
         "farther.\n\n" +
         MarkdownTable(
             {"map of", "pass, prior's costs", "pass, smooth's costs", "smooth - prior (pass)",
              "smooth - prior (pass, exact)", "pass lane changes prior / smooth",
              "flown - own pass", "planned ahead, prior's costs", "planned ahead, smooth's costs",
              "prior's nearer / farther (%)"},
             plan_rows) +
         LaneMarkdown(input);
}

SummaryOutput SummariseVisual(const SummaryInput& input) {
  const CsvTable& t = input.tables.at("flights");
  const std::vector<std::string> strategy = t.Strings("strategy"), status = t.Strings("status");
  const std::vector<double> dip = t.Numbers("dip_m"), gap = t.Numbers("gap_min_altitude_m"),
                            house = t.Numbers("house_altitude_m"), sd = t.Numbers("altitude_std_m"),
                            lateral = t.Numbers("max_lateral_m"), samples = t.Numbers("samples"),
                            reached = t.Numbers("reached");
  struct Agg {
    std::vector<double> dip, gap, house, sd, lateral;
    int flights = 0, reached = 0, crashed = 0;
  };
  std::map<std::string, Agg> agg;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    Agg& a = agg[strategy[i]];
    ++a.flights;
    a.reached += reached[i] > 0;
    a.crashed += status[i] == "crashed";
    if (samples[i] <= 0) continue;  // never flew along the houses
    a.dip.push_back(dip[i]);
    a.gap.push_back(gap[i]);
    a.house.push_back(house[i]);
    a.sd.push_back(sd[i]);
    a.lateral.push_back(lateral[i]);
  }
  auto range = [&](const std::vector<double>& v) {
    if (v.empty()) return std::string("n/a");
    return FormatFixed(Median(v), 2) + " [" +
           FormatFixed(*std::min_element(v.begin(), v.end()), 2) + ", " +
           FormatFixed(*std::max_element(v.begin(), v.end()), 2) + "]";
  };
  std::vector<std::vector<std::string>> rows;
  for (sim::Strategy s : kVisualStrategies) {
    const std::string name(EnumToString(s));
    if (!agg.count(name)) continue;
    const Agg& a = agg.at(name);
    rows.push_back({name, std::to_string(a.flights), std::to_string(a.reached),
                    std::to_string(a.crashed), range(a.house), range(a.gap), range(a.dip),
                    range(a.sd), range(a.lateral)});
  }
  SummaryOutput out;
  out.markdown = "Two-house world, from x = " + input.parameters.at("start-x") +
                 " to x = " + input.parameters.at("goal-x") +
                 " along y = 12.5 at 2.5 m, planner `" + input.parameters.at("planner") + "`, " +
                 std::to_string(input.runs) + " seed(s), " + PresetText(input.parameters) + ". " +
                 kPresetReason + " Median [min, max] over the seeds; metres.\n\n" +
                 MarkdownTable({"strategy", "flights", "reached", "crashed", "altitude over houses",
                                "lowest altitude between houses", "dip", "altitude std (x 15-45)",
                                "max |y - 12.5| (x 15-45)"},
                               rows) +
                 SwerveCauseMarkdown(input) + DecisionMarkdown(input);
  // The claims as verdicts (framework/verdict.h) on the mean over the seeds (normal 95 %
  // interval), and the swerve and the dip also paired by seed against `prior`.
  std::map<std::string, std::map<int, std::pair<double, double>>> by_seed;  // dip, lateral
  {
    const std::vector<double> run = t.Numbers("run");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      if (samples[i] > 0) by_seed[strategy[i]][static_cast<int>(run[i])] = {dip[i], lateral[i]};
    }
  }
  auto paired = [&](const std::string& a, const std::string& b, bool use_dip) {
    std::vector<double> d;
    if (!by_seed.count(a) || !by_seed.count(b)) return d;
    for (const auto& [r, va] : by_seed.at(a)) {
      const auto it = by_seed.at(b).find(r);
      if (it == by_seed.at(b).end()) continue;
      d.push_back(use_dip ? it->second.first - va.first : it->second.second - va.second);
    }
    return d;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<ClaimCheck> checks;
  auto check = [&](const std::string& claim, const std::vector<double>& v, const ClaimRange& range,
                   const std::string& test) {
    const Interval i = v.size() >= 2 ? MeanInterval(v) : Interval{NAN, NAN, NAN};
    checks.push_back(CheckClaim(claim, i, range, static_cast<std::int64_t>(v.size()), "flights",
                                test + " (m), mean over the seeds, normal 95 % interval", 2));
  };
  auto values = [&](const std::string& name, std::vector<double> Agg::*field) {
    return agg.count(name) ? agg.at(name).*field : std::vector<double>{};
  };
  // The houses are 6 m high (8 m at the ridge): a strategy whose median altitude over their
  // x-extent is lower flew round them, not over them, and has nothing to descend from.
  check("`risk` flies over the first house (fig. 6.6, the premise of its descent)",
        values("risk", &Agg::house), ClaimRange{6.0, inf},
        "median altitude while over the houses' x-extent; the houses are 6 m high");
  // A dip of more than one 1 m planning cell is a descent; less is holding the altitude.
  check("`risk` descends between the houses (ch. 6.3, fig. 6.6)", values("risk", &Agg::dip),
        ClaimRange{1.0, inf}, "dip: median altitude over the houses minus the lowest between them");
  check("`prior` holds its altitude between the houses (fig. 6.6)", values("prior", &Agg::dip),
        ClaimRange{-inf, 1.0}, "dip");
  check("`smooth` holds its altitude between the houses (fig. 6.6)", values("smooth", &Agg::dip),
        ClaimRange{-inf, 1.0}, "dip");
  check("`risk` dips further than `prior`", paired("prior", "risk", true), ClaimRange{0.0, inf},
        "dip of risk minus dip of prior, paired by seed");
  check("`risk` turns into the street's middle (fig. 6.5)", values("risk", &Agg::lateral),
        ClaimRange{4.25, inf}, "largest |y - 12.5| over x 15-45");
  check("`prior` turns into the street's middle (fig. 6.5)", values("prior", &Agg::lateral),
        ClaimRange{4.25, inf},
        "largest |y - 12.5| over x 15-45; the street's middle is 8.5 m away, half of it 4.25");
  check("`smooth` does not turn into the street's middle (fig. 6.5)",
        values("smooth", &Agg::lateral), ClaimRange{-inf, 4.25}, "largest |y - 12.5| over x 15-45");
  check("`smooth` swerves less than `prior` (fig. 6.5)", paired("prior", "smooth", false),
        ClaimRange{-inf, 0.0}, "largest |y - 12.5| of smooth minus prior's, paired by seed");
  for (const ClaimCheck& c : checks) {
    out.claims.push_back(AsClaim(c));
  }
  const std::string top = "visual_top.png", profile = "visual_profile.png";
  if (RunPlotScript("visual.py",
                    {"--trajectory", input.tables.at("trajectory").path, "--obstacles",
                     input.tables.at("obstacles").path, "--top", input.out_dir + "/" + top,
                     "--profile", input.out_dir + "/" + profile})) {
    out.plots.push_back(top);
    out.plots.push_back(profile);
  }
  return out;
}

}  // namespace

Experiment MakeVisualExperiment() {
  Experiment e;
  e.name = "visual";
  e.description =
      "fig. 6.4-6.6: trajectories of risk, prior, smooth over the two-house world (top view, "
      "height profile), descent between the houses and swerve measured";
  e.default_runs = 5;
  e.quick_runs = 1;
  e.parameters = {
      {"world", ParameterSpec::Type::kString, "two-houses", "built-in world"},
      {"planner", ParameterSpec::Type::kString, "staged",
       "search algorithm: " + riskplan::PlannerNames(riskplan::PlannerUse::kMission)},
      {"start-x", ParameterSpec::Type::kDouble, "5.5", "start x (m), y = 12.5, z = 2.5"},
      {"goal-x", ParameterSpec::Type::kDouble, "55.5", "goal x (m), y = 12.5, z = 2.5"},
      {"smooth-factor", ParameterSpec::Type::kDouble, "-1",
       "smooth's turn factor f(k x 45 deg) = factor k^2 (-1: the cost preset's, 20 for 2017, 10 "
       "for thesis-era); the other costs stay the preset's"},
  };
  for (ParameterSpec& p : PresetParameters()) e.parameters.push_back(std::move(p));
  e.run = RunVisual;
  e.summarise = SummariseVisual;
  return e;
}

}  // namespace riskplan::experiments
