// `riskplan experiment bidirectional`: thesis ch. 6.5, fig. 6.10 and 6.11 — bidirectional A*
// (planners/bidirectional_search.h) against one-way A* with a wall between start and goal.
//
// Run r: a world of `size-x` x `size-y` m with ground, up to `max-altitude`, and one wall 1 m
// thick across the x axis, drawn from the run's seed: its x in the middle third, its length
// uniform in [wall-min-length, wall-max-length] m, centred near the middle, its height uniform in
// [wall-min-height, max-altitude] m (a full-height wall must be flown around, a lower one may be
// crossed above). Start and goal are in the `altitude` layer, 3-12 m in front of and behind the
// wall, within 4 m of its centre line, both free and enterable. Everything is known (the ground
// truth). For each alpha of `alphas`, one-way (weighted) A* and bidirectional (weighted) A* on the
// 10-connected cell graph with the `prior` strategy's cost model; the ratio of their expansions is
// the measure. The first `picture-runs` runs record both searches' expanded vertices at
// `picture-alpha`.
//
// "About twice" (decided before any run): the geometric mean of the ratio lies in [1.5, 2.5].
#include <chrono>
#include <cmath>
#include <random>

#include "experiments/experiment_list.h"
#include "experiments/planning_setup.h"
#include "planners/dense_risk_map.h"
#include "planners/planner.h"

namespace riskplan::experiments {
namespace {

constexpr double kTwiceLow = 1.5, kTwiceHigh = 2.5;

struct Placement {
  maps::World world;
  Point3 start, goal;
};

Placement DrawPlacement(std::mt19937_64& rng, double sx, double sy, double top, double altitude,
                        double min_length, double max_length, double min_height) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Placement p;
  p.world.name = "wall";
  p.world.bounds = {{0.0, 0.0, 0.0}, {sx, sy, top}};
  p.world.ground.present = true;
  // Whole metres, so the wall occupies whole cells.
  const double wx = std::floor(sx / 3.0 + unit(rng) * sx / 3.0);
  const double length = std::round(min_length + unit(rng) * (max_length - min_length));
  const double cy = std::round(sy / 2.0 + (unit(rng) - 0.5) * 6.0);
  const double height = std::round(min_height + unit(rng) * (top - min_height));
  maps::Box wall;
  wall.label = "wall";
  wall.center = {wx + 0.5, cy, height / 2.0};
  wall.size = {1.0, std::min(length, sy - 2.0), height};
  p.world.boxes.push_back(wall);
  const double z = altitude;
  p.start = {wx + 0.5 - (3.0 + 9.0 * unit(rng)), cy + (unit(rng) - 0.5) * 8.0, z};
  p.goal = {wx + 0.5 + (3.0 + 9.0 * unit(rng)), cy + (unit(rng) - 0.5) * 8.0, z};
  return p;
}

void RunBidirectional(ExperimentContext& ctx) {
  const PlanningModel model = ModelFromContext(ctx);
  const std::vector<double> alphas = ParseDoubleList("alphas", ctx.String("alphas"));
  for (double a : alphas) {
    if (!(a >= 1.0)) throw ExperimentError("--alphas: each alpha must be >= 1");
  }
  const double sx = ctx.Double("size-x"), sy = ctx.Double("size-y");
  const double top = ctx.Double("max-altitude"), altitude = ctx.Double("altitude");
  const double min_length = ctx.Double("wall-min-length");
  const double max_length = ctx.Double("wall-max-length");
  const double min_height = ctx.Double("wall-min-height");
  const double picture_alpha = ctx.Double("picture-alpha");
  const int picture_runs = static_cast<int>(ctx.Int("picture-runs"));
  if (!(sx >= 30.0 && sx <= 500.0) || !(sy >= 12.0 && sy <= 500.0)) {
    throw ExperimentError("--size-x must be in [30, 500] m and --size-y in [12, 500] m");
  }
  if (!(top > altitude + 1.0) || !(altitude >= 1.0) || !(top <= 100.0)) {
    throw ExperimentError("--altitude must be >= 1 m and --max-altitude above it, <= 100 m");
  }
  if (!(min_length >= 1.0 && max_length >= min_length) || !std::isfinite(max_length)) {
    throw ExperimentError("--wall-min-length must be >= 1 and <= --wall-max-length");
  }
  if (!(min_height >= 1.0 && min_height <= top)) {
    throw ExperimentError("--wall-min-height must be in [1, --max-altitude]");
  }
  Table& results = ctx.table("searches", {{"alpha"},
                                          {"search"},
                                          {"status"},
                                          {"cost"},
                                          {"expansions"},
                                          {"wall_x_m"},
                                          {"wall_length_m"},
                                          {"wall_height_m"},
                                          {"start"},
                                          {"goal"},
                                          {"seconds", true}});
  Table& picture = ctx.table("picture", PictureColumns());
  for (int run : ctx.MyRuns()) {
    std::mt19937_64 rng(ctx.RunSeed(run));
    Placement p;
    VoxelGrid grid;
    SearchQuery q;
    bool ok = false;
    for (int attempt = 0; attempt < 100 && !ok; ++attempt) {
      p = DrawPlacement(rng, sx, sy, top, altitude, min_length, max_length, min_height);
      grid = GroundTruthGrid(p.world, model.cell_size_in_meters, top);
      const DenseRiskMap probe(grid, model.risk);
      const GridGeometry& g = grid.geometry();
      ok = g.CellAt(p.start, &q.start) && g.CellAt(p.goal, &q.goal) &&
           model.cost.AllowsCellRisk(probe.Risk(g.Id(q.start))) &&
           model.cost.AllowsCellRisk(probe.Risk(g.Id(q.goal)));
    }
    if (!ok) throw ExperimentError("no enterable start and goal found around the wall");
    const DenseRiskMap map(grid, model.risk);
    const GridGeometry& g = map.geometry();
    const maps::Box& wall = p.world.boxes.front();
    const bool pictured = run < picture_runs;
    for (double alpha : alphas) {
      for (const bool bidirectional : {false, true}) {
        PlannerOptions po;
        po.planner = bidirectional
                         ? PlannerKind::kBidirectional
                         : (alpha == 1.0 ? PlannerKind::kAStar : PlannerKind::kWeightedAStar);
        po.graph = GraphKind::kCell;
        po.connectivity = Connectivity::k10;
        po.cost = model.cost;
        po.search.heuristic_weight = alpha;
        const bool draw = pictured && alpha == picture_alpha;
        po.search.record_expanded = draw;
        Planner<DenseRiskMap> planner(map, po);
        const SearchSummary r = planner.Solve(q);
        const std::string name = bidirectional ? "bidirectional" : "one-way";
        AddRunRow(results, run,
                  {Table::Cell(alpha), Table::Cell(name),
                   Table::Cell(std::string(EnumToString(r.status))),
                   Table::Cell(r.solved() ? r.cost : std::nan("")), Table::Cell(r.expansions),
                   Table::Cell(wall.center.x - 0.5), Table::Cell(wall.size.y),
                   Table::Cell(wall.size.z), Table::Cell(ToString(q.start)),
                   Table::Cell(ToString(q.goal)), Table::Cell(r.time_in_seconds)});
        if (draw) {
          AddPictureExpanded(picture, run, name, GraphKind::kCell, g, r.expanded);
          AddPicturePath(picture, run, name, g, r.path);
        }
      }
    }
    if (pictured) AddPictureObstacles(picture, run, grid);
    ctx.UnitDone();
  }
}

SummaryOutput SummariseBidirectional(const SummaryInput& input) {
  SummaryOutput out;
  const CsvTable& t = input.tables.at("searches");
  const std::vector<double> run = t.Numbers("run");
  const std::vector<double> alpha = t.Numbers("alpha");
  const std::vector<std::string> search = t.Strings("search");
  const std::vector<std::string> status = t.Strings("status");
  const std::vector<double> expansions = t.Numbers("expansions");
  const std::vector<double> cost = t.Numbers("cost");
  std::vector<double> alphas;
  for (double a : alpha) {
    if (std::find(alphas.begin(), alphas.end(), a) == alphas.end()) alphas.push_back(a);
  }
  std::sort(alphas.begin(), alphas.end());
  std::vector<std::vector<std::string>> rows;
  for (double a : alphas) {
    // Pair the two searches of each run.
    std::map<double, std::pair<int, int>> by_run;
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (alpha[i] != a) continue;
      auto& pair = by_run.try_emplace(run[i], -1, -1).first->second;
      (search[i] == "bidirectional" ? pair.second : pair.first) = static_cast<int>(i);
    }
    std::vector<double> ratio, cost_ratio;
    std::int64_t more = 0;
    int unsolved = 0;
    for (const auto& [r, pair] : by_run) {
      if (pair.first < 0 || pair.second < 0) continue;
      const auto u = static_cast<std::size_t>(pair.first),
                 b = static_cast<std::size_t>(pair.second);
      if (status[u] != "solved" || status[b] != "solved") {
        ++unsolved;
        continue;
      }
      ratio.push_back(std::max(expansions[b], 1.0) / std::max(expansions[u], 1.0));
      cost_ratio.push_back(cost[b] / cost[u]);
      more += expansions[b] > expansions[u] ? 1 : 0;
    }
    if (ratio.empty()) continue;
    const Interval gm = GeometricMeanInterval(ratio);
    const Interval share = ProportionInterval(more, static_cast<std::int64_t>(ratio.size()));
    rows.push_back({Short(a), std::to_string(ratio.size()), FormatInterval(gm, 3),
                    Short(Median(ratio)), FormatInterval(share, 3),
                    FormatInterval(MeanInterval(cost_ratio), 4), std::to_string(unsolved)});
    std::string verdict;
    if (gm.estimate >= kTwiceLow && gm.estimate <= kTwiceHigh) {
      verdict = "holds";
    } else if (gm.estimate > 1.0) {
      verdict = "partly: bidirectional expands more, but not about twice";
    } else {
      verdict = "does not hold: bidirectional expands fewer here";
      if (a == 1.0) verdict += " (exact A*: the thesis's effect needs overestimation)";
    }
    out.claims.push_back(
        {"bidirectional search expands about twice as many vertices as one-way "
         "search with a wall between start and goal (ch. 6.5, fig. 6.10, 6.11); "
         "alpha " +
             Short(a),
         "expansion ratio bidirectional / one-way: geometric mean " + FormatInterval(gm, 3) +
             ", median " + Short(Median(ratio)) + ", more in " + FormatInterval(share, 3) + " of " +
             std::to_string(ratio.size()) + " placements",
         verdict});
  }
  out.markdown =
      "Random walls (1 m thick) between start and goal, everything known, "
      "10-connected cell graph, lambda " +
      RecordedParameter(input, "lambda", "500") +
      ". Ratios per placement, bidirectional / one-way; 'about twice' means a "
      "geometric mean in [1.5, 2.5].\n\n" +
      MarkdownTable({"alpha", "placements", "expansion ratio (geo. mean, 95 %)", "median",
                     "share where bidirectional expands more", "cost ratio (mean)", "unsolved"},
                    rows);
  const std::string plot = "bidirectional.png", view = "bidirectional_expanded.png";
  if (RunPlotScript("bidirectional.py",
                    {"--searches", t.path, "--picture", input.tables.at("picture").path, "--out",
                     input.out_dir + "/" + plot, "--view-out", input.out_dir + "/" + view})) {
    out.plots.push_back(plot);
    out.plots.push_back(view);
  }
  return out;
}

}  // namespace

Experiment MakeBidirectionalExperiment() {
  Experiment e;
  e.name = "bidirectional";
  e.description =
      "thesis fig. 6.10/6.11: expansions of bidirectional vs one-way A* with a wall "
      "between start and goal";
  e.default_runs = 100;
  e.quick_runs = 4;
  using T = ParameterSpec::Type;
  e.parameters = ModelParameterSpecs();
  e.parameters.push_back({"alphas", T::kString, "1,2,4", "overestimation factors"});
  e.parameters.push_back({"size-x", T::kDouble, "60", "world length along x, m"});
  e.parameters.push_back({"size-y", T::kDouble, "40", "world width, m"});
  e.parameters.push_back({"max-altitude", T::kDouble, "10", "top of the planning grid, m"});
  e.parameters.push_back({"altitude", T::kDouble, "2", "start and goal layer (contains it), m"});
  e.parameters.push_back({"wall-min-length", T::kDouble, "10", "m"});
  e.parameters.push_back({"wall-max-length", T::kDouble, "30", "m"});
  e.parameters.push_back({"wall-min-height", T::kDouble, "5", "m (the maximum: max-altitude)"});
  e.parameters.push_back({"picture-runs", T::kInt, "1", "runs that record expanded vertices"});
  e.parameters.push_back({"picture-alpha", T::kDouble, "2", "alpha of the pictured searches"});
  e.run = RunBidirectional;
  e.summarise = SummariseBidirectional;
  return e;
}

}  // namespace riskplan::experiments
