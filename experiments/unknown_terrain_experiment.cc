// `riskplan experiment unknown-terrain`:
// navigation in unknown terrain, D* Lite and friends against searches from scratch.
//  * 2-D: run r takes a scenario of a shipped MovingAI map (map r mod M; a scenario of the
//    file's longest quarter, drawn with the run's seed); an agent with the free-space assumption
//    senses a disc, replans and moves one cell (experiments/navigation_experiment.h); every
//    planner drives its own agent; baseline repeated forward A* (lazily reset).
//  * 3-D: runs r < problems-3d also take a seeded random start/goal pair in the world (default
//    `default`), navigated on the pose graph with the full cost model, the flights' depth camera
//    into an OctoMap, every planner replanning on the same map updates
//    (navigation/navigation_3d.h); baselines A* from scratch (D* Lite, warm starts) and the staged
//    pipeline (Anytime D*, ARA*).
// Tables: nav2d / nav3d (a row per run x planner), replans2d / replans3d (a row per replan; the
// summary pools them for the median / p95). Times are timing columns: 2-D the searches' own
// timers, 3-D thread CPU time (and the searches' wall timers).
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "riskplan/core/io/map_file.h"
#include "riskplan/core/io/movingai.h"
#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/internal/unknown_terrain_summary.h"
#include "riskplan/experiments/navigation_3d_report.h"
#include "riskplan/experiments/navigation_experiment.h"
#include "riskplan/framework/plot_runner.h"
#include "riskplan/maps/world_file.h"
#include "riskplan/navigation/navigation_3d.h"
#include "riskplan/sim/random.h"

namespace riskplan::experiments {
namespace {

std::vector<PlannerKind> ParseList(const std::string& field, const std::string& text,
                                   PlannerUse use) {
  std::vector<PlannerKind> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    PlannerKind value{};
    std::string error;
    if (!PlannerFromString(item, use, &value, &error))
      throw ExperimentError("--" + field + ": " + error);
    if (std::find(out.begin(), out.end(), value) == out.end()) out.push_back(value);
  }
  if (out.empty()) throw ExperimentError("--" + field + ": no planner in '" + text + "'");
  return out;
}

std::vector<std::string> SplitNames(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

struct Map2D {
  std::string name;
  VoxelGrid truth;
  MovingAiScenarioFile scen;
};

std::vector<Map2D> LoadMaps(const std::string& dir, const std::vector<std::string>& names) {
  std::vector<Map2D> maps;
  for (const std::string& n : names) {
    Map2D m;
    m.name = n;
    std::string error;
    MapFormat format;
    const std::string path = dir + "/" + n + ".map";
    if (!LoadMap(path, &m.truth, &format, &error)) throw ExperimentError("--maps-2d: " + error);
    if (format != MapFormat::kMovingAi2D) throw ExperimentError(path + ": not a MovingAI 2-D map");
    if (!LoadMovingAiScenarios(path + ".scen", &m.scen, &error)) throw ExperimentError(error);
    if (!CheckScenariosFitMap(m.scen, path + ".scen", m.truth.geometry(), &error)) {
      throw ExperimentError(error);
    }
    if (m.scen.scenarios.empty()) throw ExperimentError(path + ".scen: no scenarios");
    maps.push_back(std::move(m));
  }
  if (maps.empty()) throw ExperimentError("--maps-2d: no map");
  return maps;
}

void Run2D(ExperimentContext& ctx, int run, const std::vector<Map2D>& maps,
           const NavigationExperimentOptions& o) {
  const Map2D& m = maps[static_cast<std::size_t>(run) % maps.size()];
  sim::Rng rng(ctx.RunSeed(run));
  const std::size_t n = m.scen.scenarios.size();
  const std::size_t index = n - 1 - rng.UniformInt(std::max<std::size_t>(1, n / 4));
  const MovingAiScenario& s = m.scen.scenarios[index];
  const std::vector<PlannerRun> runs = RunNavigation2D(m.truth, {s.start, kAnyHeading, s.goal}, o);
  Table& rows = ctx.table("nav2d");
  Table& replans = ctx.table("replans2d");
  for (const PlannerRun& r : runs) {
    const std::string planner(EnumToString(r.planner));
    AddRunRow(
        rows, run,
        {Table::Cell(m.name), Table::Cell(s.line), Table::Cell(s.start.x), Table::Cell(s.start.y),
         Table::Cell(s.goal.x), Table::Cell(s.goal.y), Table::Cell(planner),
         Table::Cell(std::string(EnumToString(r.result.outcome))), Table::Cell(r.result.moves),
         Table::Cell(static_cast<std::int64_t>(r.result.replans.size())), Table::Cell(r.expansions),
         Table::Cell(r.heap_operations), Table::Cell(r.times.total * 1e6),
         Table::Cell(r.times.median * 1e6), Table::Cell(r.times.p95 * 1e6),
         Table::Cell(r.times.max * 1e6), Table::Cell(r.result.mismatches)});
    for (std::size_t k = 0; k < r.result.replans.size(); ++k) {
      const ReplanRecord& x = r.result.replans[k];
      AddRunRow(replans, run,
                {Table::Cell(planner), Table::Cell(static_cast<std::int64_t>(k)),
                 Table::Cell(x.expansions), Table::Cell(x.heap_operations),
                 Table::Cell(x.time_in_seconds * 1e6)});
    }
  }
}

void Run3D(ExperimentContext& ctx, int run, const NavigationWorld& world,
           const Navigation3DOptions& o, int layer, double min_distance) {
  const std::uint64_t seed = ctx.RunSeed(run);
  const std::vector<Problem3D> problems = world.RandomProblems(1, layer, min_distance, seed);
  if (problems.empty()) {
    throw ExperimentError("no valid start/goal pair at least " + std::to_string(min_distance) +
                          " m apart on layer " + std::to_string(layer) + " (--min-distance)");
  }
  const Problem3D& p = problems[0];
  const std::uint64_t sensor_seed = sim::Rng(seed).Next();
  const Navigation3DResult r = RunNavigation3D(world, p, o, sensor_seed);
  Table& rows = ctx.table("nav3d");
  Table& replans = ctx.table("replans3d");
  for (const PlannerTrack& t : r.planners) {
    std::vector<std::string> cells{Table::Cell(p.start.x),
                                   Table::Cell(p.start.y),
                                   Table::Cell(p.start.z),
                                   Table::Cell(p.goal.x),
                                   Table::Cell(p.goal.y),
                                   Table::Cell(p.goal.z),
                                   Table::Cell(std::to_string(sensor_seed))};
    for (std::string& c : Navigation3DCells(t)) cells.push_back(std::move(c));
    AddRunRow(rows, run, std::move(cells));
    const std::string planner(EnumToString(t.planner));
    for (std::size_t k = 0; k < t.replans.size(); ++k) {
      const ReplanSample& x = t.replans[k];
      AddRunRow(
          replans, run,
          {Table::Cell(planner), Table::Cell(static_cast<std::int64_t>(k)),
           Table::Cell(x.changed_cells), Table::Cell(x.expansions), Table::Cell(x.heap_operations),
           Table::Cell(x.rhs_updates), Table::Cell(x.weight_changes), Table::Cell(x.rekeyed),
           Table::Cell(x.cost), Table::Cell(x.mismatch ? 1 : 0), Table::Cell(x.cpu_seconds * 1e6),
           Table::Cell(x.wall_seconds * 1e6)});
    }
  }
}

void RunUnknownTerrain(ExperimentContext& ctx) {
  const bool quick = ctx.quick();
  NavigationExperimentOptions o2;
  o2.planners = ParseList("planners-2d", ctx.String("planners-2d"), PlannerUse::kReplanOnGraph);
  if (std::find(o2.planners.begin(), o2.planners.end(), PlannerKind::kAStar) == o2.planners.end()) {
    o2.planners.insert(o2.planners.begin(), PlannerKind::kAStar);
  }
  o2.sensor_radius_in_cells = static_cast<int>(ctx.Int("sensor-radius"));
  std::string error;
  if (!o2.IsValid(&error)) throw ExperimentError("2-D options: " + error);
  const std::string dir =
      ctx.String("movingai-dir").empty() ? MovingAi2DDir().string() : ctx.String("movingai-dir");
  const std::vector<Map2D> maps =
      LoadMaps(dir, quick ? std::vector<std::string>{"arena"} : SplitNames(ctx.String("maps-2d")));

  Navigation3DOptions o3;
  o3.planners = {PlannerKind::kAStar};
  for (PlannerKind p : ParseList("planners-3d", ctx.String("planners-3d"), PlannerUse::kReplan)) {
    if (quick && p != PlannerKind::kDStarLite) continue;  // quick: A* and D* Lite, a few moves
    const PlannerKind b = BaselineOf(p);
    if (std::find(o3.planners.begin(), o3.planners.end(), b) == o3.planners.end()) {
      o3.planners.push_back(b);
    }
    if (std::find(o3.planners.begin(), o3.planners.end(), p) == o3.planners.end()) {
      o3.planners.push_back(p);
    }
  }
  if (quick && o3.planners.size() == 1) o3.planners.push_back(PlannerKind::kDStarLite);
  o3.max_moves = quick ? 4 : ctx.Int("max-moves-3d");
  o3.verify = ctx.Bool("verify-3d");
  maps::World world;
  if (!maps::LoadWorld(ctx.String("world"), &world, &error))
    throw ExperimentError("--world: " + error);
  const auto nav = NavigationWorld::Create(world, o3, &error);
  if (!nav) throw ExperimentError("--world " + ctx.String("world") + ": " + error);
  const double altitude = ctx.Double("altitude");
  Cell layer_cell;
  const GridGeometry& g = nav->grid();
  if (!g.CellAt({g.origin().x, g.origin().y, altitude}, &layer_cell)) {
    throw ExperimentError("--altitude " + std::to_string(altitude) +
                          " is outside the planning grid");
  }
  const int problems_3d = static_cast<int>(ctx.Int("problems-3d"));

  ctx.table("nav2d", {{"map"},
                      {"scenario_line"},
                      {"start_x"},
                      {"start_y"},
                      {"goal_x"},
                      {"goal_y"},
                      {"planner"},
                      {"outcome"},
                      {"moves"},
                      {"replans"},
                      {"expansions"},
                      {"heap_ops"},
                      {"search_us_total", true},
                      {"replan_us_median", true},
                      {"replan_us_p95", true},
                      {"replan_us_max", true},
                      {"mismatches"}});
  ctx.table("replans2d",
            {{"planner"}, {"step"}, {"expansions"}, {"heap_ops"}, {"search_us", true}});
  std::vector<Column> c3{{"start_x"}, {"start_y"}, {"start_z"},    {"goal_x"},
                         {"goal_y"},  {"goal_z"},  {"sensor_seed"}};
  for (const std::string& n : Navigation3DColumns()) {
    c3.push_back({n, n.rfind("cpu_", 0) == 0 || n.rfind("wall_", 0) == 0});
  }
  ctx.table("nav3d", c3);
  ctx.table("replans3d", {{"planner"},
                          {"step"},
                          {"changed_cells"},
                          {"expansions"},
                          {"heap_ops"},
                          {"rhs_updates"},
                          {"weight_changes"},
                          {"rekeyed"},
                          {"cost"},
                          {"mismatch"},
                          {"cpu_us", true},
                          {"wall_us", true}});
  ctx.SetWorkUnits(static_cast<std::int64_t>(ctx.MyRuns().size()));
  for (int run : ctx.MyRuns()) {
    Run2D(ctx, run, maps, o2);
    if (run < problems_3d) Run3D(ctx, run, *nav, o3, layer_cell.z, ctx.Double("min-distance"));
    ctx.UnitDone();
  }
}

}  // namespace

Experiment MakeUnknownTerrainExperiment() {
  Experiment e;
  e.name = "unknown-terrain";
  e.description =
      "Navigation in unknown terrain: D* Lite, warm starts and Anytime D* vs search from "
      "scratch on MovingAI 2-D maps and the 3-D default world; ratio tables against the speed-up "
      "targets";
  e.default_runs = 20;
  e.quick_runs = 1;
  using T = ParameterSpec::Type;
  e.parameters = {
      {"maps-2d", T::kString, "16room_000,arena,lak303d,maze512-4-0,random512-20-0",
       "MovingAI 2-D maps (names in --movingai-dir); run r takes map r mod count (quick: arena)"},
      {"movingai-dir", T::kString, "", "folder of the .map/.scen files (empty: the shipped ones)"},
      {"planners-2d", T::kString, "dstar-lite,mpgaa,adaptive-astar",
       "2-D planners besides the baseline astar"},
      {"sensor-radius", T::kInt, "10", "2-D sensing radius, cells"},
      {"world", T::kString, "default", "3-D world (built-in name or .yaml)"},
      {"planners-3d", T::kString, "dstar-lite,anytime-dstar",
       "3-D planners; their baselines (astar, staged) are added (quick: astar, dstar-lite)"},
      {"problems-3d", T::kInt, "8", "runs r below this also navigate one 3-D problem"},
      {"altitude", T::kDouble, "2", "3-D start and goal altitude, m"},
      {"min-distance", T::kDouble, "40", "least horizontal start-goal distance, m"},
      {"max-moves-3d", T::kInt, "1000", "3-D move limit (quick: 4)"},
      {"verify-3d", T::kBool, "false", "check every 3-D replan against a fresh A*"},
  };
  e.run = RunUnknownTerrain;
  e.summarise = SummariseUnknownTerrain;
  return e;
}

}  // namespace riskplan::experiments
