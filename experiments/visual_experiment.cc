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
// trajectory.csv holds the positions at 10 Hz for the plots, obstacles.csv the houses.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/flight_runs.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/framework/verdict.h"

namespace riskplan::experiments {
namespace {

constexpr sim::Strategy kVisualStrategies[] = {sim::Strategy::kRisk, sim::Strategy::kPrior,
                                               sim::Strategy::kSmooth};
// The row of houses is centred on y = 12, a cell boundary of the 1 m planning grid: the flight
// line is the cell row 12-13 (centre 12.5), so that start and goal are cell centres (a goal off a
// centre can be further than the 0.5 m goal tolerance from where the path ends).
constexpr double kRowY = 12.5;

struct Shape {
  double gap_min = 0, house = 0, dip = 0, std = 0, lateral = 0;
  int samples = 0;
};

Shape MeasureShape(const std::vector<sim::StateRecord>& states) {
  Shape s;
  std::vector<double> over_houses, along;
  double gap_min = std::numeric_limits<double>::infinity();
  for (const sim::StateRecord& st : states) {
    if (st.x_m >= 26 && st.x_m <= 34) gap_min = std::min(gap_min, st.z_m);
    if ((st.x_m >= 15 && st.x_m <= 25) || (st.x_m >= 35 && st.x_m <= 45)) {
      over_houses.push_back(st.z_m);
    }
    if (st.x_m >= 15 && st.x_m <= 45) {
      along.push_back(st.z_m);
      s.lateral = std::max(s.lateral, std::abs(st.y_m - kRowY));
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

void RunVisual(ExperimentContext& ctx) {
  const maps::World world = LoadWorldOrThrow(ctx.String("world"));
  FlightConfig base;
  base.planner = ctx.String("planner");
  base.small_camera = ctx.quick();
  ApplyPresetParameters(ctx, &base);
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
                                         {"max_lateral_m"}});
  Table& trajectory =
      ctx.table("trajectory", {{"strategy"}, {"time_s"}, {"x_m"}, {"y_m"}, {"z_m"}});
  ctx.SetWorkUnits(static_cast<std::int64_t>(ctx.MyRuns().size()) * 3);
  for (int run : ctx.MyRuns()) {
    FlightConfig c = base;
    c.seed = ctx.RunSeed(run);
    for (sim::Strategy strategy : kVisualStrategies) {
      c.strategy = strategy;
      const FlightResult f = FlyMission(world, MakeFlightOptions(c));
      const std::string name(EnumToString(strategy));
      const Shape shape = MeasureShape(f.log.States());
      const sim::MissionSummary& s = f.summary;
      AddRunRow(flights, run,
                {Table::Cell(std::to_string(c.seed)), Table::Cell(name),
                 Table::Cell(std::string(EnumToString(s.status))), Table::Cell(s.goals_reached),
                 Table::Cell(s.simulated_time_in_seconds), Table::Cell(s.energy_in_joules),
                 Table::Cell(s.distance_flown_in_meters), Table::Cell(s.expansions),
                 Table::Cell(shape.samples), Table::Cell(shape.gap_min), Table::Cell(shape.house),
                 Table::Cell(shape.dip), Table::Cell(shape.std), Table::Cell(shape.lateral)});
      AddTrajectoryRows(trajectory, run, name, f.log, 10.0);
      if (strategy == kVisualStrategies[0]) {
        AddObstacleRows(ctx.table("obstacles", ObstacleColumns()), run, f.log);
      }
      ctx.UnitDone();
    }
  }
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
                               rows);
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
  };
  for (ParameterSpec& p : PresetParameters()) e.parameters.push_back(std::move(p));
  e.run = RunVisual;
  e.summarise = SummariseVisual;
  return e;
}

}  // namespace riskplan::experiments
