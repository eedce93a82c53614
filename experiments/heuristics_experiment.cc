// `riskplan experiment heuristics`: thesis ch. 6.4, fig. 6.7-6.9 — overestimated heuristics
// (weighted A*, h = alpha * h_d, eq. 5.9) swept over alpha against the risk heuristic without
// overestimation (eq. 5.8, alpha = 1), on the 10-connected cell graph ("search3D") with the
// `prior` strategy's cost model (planning_setup.h).
//
// Run r: one query in the world drawn from the run's seed — start and goal in ground-truth free
// cells of the `altitude` layer, at least `min-distance` apart horizontally. The map is what a
// drone at the start would know: cells within `known-radius` of the start hold the ground truth,
// the rest are unknown and carry the height prior (a negative radius: everything known). Each
// configuration's solution cost (the true path cost F) and expansions are divided by those of
// exact A* (alpha = 1) on the same query. The first `picture-runs` runs also record a top view of
// the expanded vertices for alpha = 1, the `picture-alpha` and the risk heuristic (fig. 6.7).
//
// The knee of the alpha curve (geometric mean expansion ratio vs mean cost ratio, in alpha
// order): both axes normalised to [0, 1] over the alpha points, the point farthest from the chord
// between alpha = 1 and the largest alpha. "Near the knee" (decided before any run): the risk
// heuristic's normalised point lies within 0.15 of the knee's, or at least as close to the origin
// (the thesis's criterion: few expansions and low cost at once).
#include <chrono>
#include <cmath>
#include <random>

#include "experiments/experiment_list.h"
#include "experiments/planning_setup.h"
#include "planners/dense_risk_map.h"
#include "planners/planner.h"

namespace riskplan::experiments {
namespace {

constexpr double kNearKnee = 0.15;

struct Config {
  std::string name;  // "alpha=2" or "risk"
  double alpha = 1.0;
  bool risk = false;
};

std::vector<Config> Configs(const std::vector<double>& alphas) {
  std::vector<Config> out;
  for (double a : alphas) out.push_back({"alpha=" + Short(a), a, false});
  out.push_back({"risk", 1.0, true});
  return out;
}

void RunHeuristics(ExperimentContext& ctx) {
  const PlanningModel model = ModelFromContext(ctx);
  std::vector<double> alphas = ParseDoubleList("alphas", ctx.String("alphas"));
  for (double a : alphas) {
    if (!(a >= 1.0)) throw ExperimentError("--alphas: each alpha must be >= 1");
  }
  if (alphas.front() != 1.0) throw ExperimentError("--alphas must start with 1 (the reference)");
  const double known_radius = ctx.Double("known-radius");
  const double min_distance = ctx.Double("min-distance");
  const double picture_alpha = ctx.Double("picture-alpha");
  const int picture_runs = static_cast<int>(ctx.Int("picture-runs"));
  const std::int64_t max_expansions = ctx.Int("max-expansions");
  if (max_expansions < 0) throw ExperimentError("--max-expansions must be >= 0 (0: no limit)");
  const maps::World world = LoadWorldOrThrow(ctx.String("world"));
  const VoxelGrid truth =
      GroundTruthGrid(world, model.cell_size_in_meters, ctx.Double("max-altitude"));
  const GridGeometry& g = truth.geometry();
  const int layer =
      static_cast<int>(std::floor((ctx.Double("altitude") - g.origin().z) / g.resolution()));
  if (layer < 0 || layer >= g.nz()) throw ExperimentError("--altitude is outside the grid");
  const DenseRiskMap truth_map(truth, model.risk);
  // Candidate cells: ground-truth free and enterable in the fully known map.
  std::vector<Cell> candidates;
  for (int y = 0; y < g.ny(); ++y) {
    for (int x = 0; x < g.nx(); ++x) {
      const CellId id = g.Id(x, y, layer);
      if (!truth.IsOccupied(id) && model.cost.AllowsCellRisk(truth_map.Risk(id))) {
        candidates.push_back({x, y, layer});
      }
    }
  }
  if (candidates.size() < 2) throw ExperimentError("--altitude: no free cells in that layer");
  const std::vector<Config> configs = Configs(alphas);
  Table& results = ctx.table("searches", {{"config"},
                                          {"alpha"},
                                          {"risk_heuristic"},
                                          {"status"},
                                          {"cost"},
                                          {"expansions"},
                                          {"cost_ratio"},
                                          {"expansion_ratio"},
                                          {"start"},
                                          {"goal"},
                                          {"seconds", true}});
  Table& picture = ctx.table("picture", PictureColumns());
  for (int run : ctx.MyRuns()) {
    std::mt19937_64 rng(ctx.RunSeed(run));
    std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
    const double min_cells = min_distance / g.resolution();
    SearchQuery q;
    bool found = false;
    for (int attempt = 0; attempt < 10000 && !found; ++attempt) {
      q.start = candidates[pick(rng)];
      q.goal = candidates[pick(rng)];
      found = std::hypot(q.goal.x - q.start.x, q.goal.y - q.start.y) >= min_cells;
    }
    if (!found) throw ExperimentError("--min-distance: no pair of free cells that far apart");
    VoxelGrid known = truth;
    ForgetBeyond(&known, q.start, known_radius);
    const DenseRiskMap map(std::move(known), model.risk);
    const bool pictured = run < picture_runs;
    double base_cost = 0.0, base_expansions = 0.0;
    for (const Config& c : configs) {
      PlannerOptions po;
      po.planner = c.alpha == 1.0 ? PlannerKind::kAStar : PlannerKind::kWeightedAStar;
      po.graph = GraphKind::kCell;
      po.connectivity = Connectivity::k10;
      po.cost = model.cost;
      po.search.heuristic_weight = c.alpha;
      po.search.risk_heuristic = c.risk;
      po.search.stop.max_expansions = max_expansions;
      const bool draw = pictured && (c.risk || c.alpha == 1.0 || c.alpha == picture_alpha);
      po.search.record_expanded = draw;
      Planner<DenseRiskMap> planner(map, po);
      const SearchSummary r = planner.Solve(q);
      if (&c == &configs.front()) {
        base_cost = r.solved() ? r.cost : std::nan("");
        base_expansions = static_cast<double>(std::max<std::int64_t>(r.expansions, 1));
      }
      const double cost = r.solved() ? r.cost : std::nan("");
      AddRunRow(results, run,
                {Table::Cell(c.name), Table::Cell(c.alpha), Table::Cell(c.risk ? 1 : 0),
                 Table::Cell(std::string(EnumToString(r.status))), Table::Cell(cost),
                 Table::Cell(r.expansions), Table::Cell(cost / base_cost),
                 Table::Cell(static_cast<double>(r.expansions) / base_expansions),
                 Table::Cell(ToString(q.start)), Table::Cell(ToString(q.goal)),
                 Table::Cell(r.time_in_seconds)});
      if (draw) {
        AddPictureExpanded(picture, run, c.name, GraphKind::kCell, g, r.expanded);
        AddPicturePath(picture, run, c.name, g, r.path);
      }
    }
    if (pictured) AddPictureObstacles(picture, run, map.grid());
    ctx.UnitDone();
  }
}

SummaryOutput SummariseHeuristics(const SummaryInput& input) {
  SummaryOutput out;
  const CsvTable& t = input.tables.at("searches");
  const std::vector<std::string> config = t.Strings("config");
  const std::vector<std::string> status = t.Strings("status");
  const std::vector<double> alpha = t.Numbers("alpha");
  const std::vector<double> risk = t.Numbers("risk_heuristic");
  const std::vector<double> cost_ratio = t.Numbers("cost_ratio");
  const std::vector<double> exp_ratio = t.Numbers("expansion_ratio");
  // Configurations in order of first appearance (alphas ascending as given, then risk).
  std::vector<std::string> names;
  for (const auto& c : config) {
    if (std::find(names.begin(), names.end(), c) == names.end()) names.push_back(c);
  }
  struct Point {
    std::string name;
    double alpha = 1.0;
    bool risk = false;
    Interval expansions, cost;
    int solved = 0, total = 0;
  };
  std::vector<Point> points;
  for (const auto& n : names) {
    Point p;
    p.name = n;
    std::vector<double> e, c;
    for (std::size_t i = 0; i < config.size(); ++i) {
      if (config[i] != n) continue;
      p.alpha = alpha[i];
      p.risk = risk[i] > 0.5;
      ++p.total;
      if (status[i] != "solved" || !std::isfinite(cost_ratio[i]) || !(exp_ratio[i] > 0.0)) continue;
      ++p.solved;
      e.push_back(exp_ratio[i]);
      c.push_back(cost_ratio[i]);
    }
    if (!e.empty()) {
      p.expansions = GeometricMeanInterval(e);
      p.cost = MeanInterval(c);
    }
    points.push_back(p);
  }
  std::vector<std::vector<std::string>> rows;
  std::vector<double> xs, ys;
  const Point* risk_point = nullptr;
  std::vector<const Point*> curve;
  for (const Point& p : points) {
    rows.push_back({p.name, std::to_string(p.solved) + "/" + std::to_string(p.total),
                    FormatInterval(p.expansions, 3), FormatInterval(p.cost, 4)});
    if (p.solved == 0) continue;
    if (p.risk) {
      risk_point = &p;
    } else {
      curve.push_back(&p);
      xs.push_back(p.expansions.estimate);
      ys.push_back(p.cost.estimate);
    }
  }
  out.markdown =
      "World '" + RecordedParameter(input, "world", "default") + "', known radius " +
      RecordedParameter(input, "known-radius", "?") +
      " m around the start, 10-connected cell graph, lambda " +
      RecordedParameter(input, "lambda", "500") +
      ". Ratios are per query against exact A* (alpha = 1): expansions as a geometric "
      "mean, cost as a mean, with 95 % intervals.\n\n" +
      MarkdownTable({"configuration", "solved", "expansions / A*", "cost / optimal"}, rows);
  std::string measured = "too few alpha points", verdict = "not testable here";
  const Knee knee = ChordKnee(xs, ys);
  if (knee.index >= 0 && risk_point != nullptr) {
    const auto [xmin, xmax] = std::minmax_element(xs.begin(), xs.end());
    const auto [ymin, ymax] = std::minmax_element(ys.begin(), ys.end());
    const double xr = *xmax - *xmin > 0 ? *xmax - *xmin : 1.0;
    const double yr = *ymax - *ymin > 0 ? *ymax - *ymin : 1.0;
    auto nx = [&](double x) { return (x - *xmin) / xr; };
    auto ny = [&](double y) { return (y - *ymin) / yr; };
    const double kx = nx(xs[static_cast<std::size_t>(knee.index)]);
    const double ky = ny(ys[static_cast<std::size_t>(knee.index)]);
    const double rx = nx(risk_point->expansions.estimate), ry = ny(risk_point->cost.estimate);
    const double to_knee = std::hypot(rx - kx, ry - ky);
    const double origin_risk = std::hypot(rx, ry), origin_knee = std::hypot(kx, ky);
    double best = 1e300;
    std::string best_name;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double d = std::hypot(nx(xs[i]), ny(ys[i]));
      if (d < best) best = d, best_name = curve[i]->name;
    }
    measured = "knee at " + curve[static_cast<std::size_t>(knee.index)]->name + " (normalised " +
               Short(kx) + ", " + Short(ky) + "); risk heuristic: expansions " +
               FormatInterval(risk_point->expansions, 3) + " x A*, cost " +
               FormatInterval(risk_point->cost, 4) + " x optimal, normalised (" + Short(rx) + ", " +
               Short(ry) + "), " + Short(to_knee) +
               " from the knee; distance to the "
               "origin " +
               Short(origin_risk) + " vs knee " + Short(origin_knee) + " and best alpha (" +
               best_name + ") " + Short(best);
    if (to_knee <= kNearKnee || origin_risk <= origin_knee) {
      verdict = "holds";
    } else {
      verdict = rx < kx ? "does not hold: the risk heuristic expands fewer vertices than the knee "
                          "but pays more cost (it overestimates more than the knee's alpha)"
                        : "does not hold: the risk heuristic expands more than the knee's alpha";
    }
  }
  out.claims.push_back(
      {"the risk heuristic without overestimation lands near the knee of the "
       "alpha curve (ch. 6.4.2, fig. 6.9)",
       measured, verdict});
  const std::string plot = "heuristics.png", view = "heuristics_expanded.png";
  if (RunPlotScript(
          "heuristics.py",
          {"--searches", t.path, "--picture", input.tables.at("picture").path, "--knee",
           knee.index >= 0 ? curve[static_cast<std::size_t>(knee.index)]->name : "", "--out",
           input.out_dir + "/" + plot, "--view-out", input.out_dir + "/" + view})) {
    out.plots.push_back(plot);
    out.plots.push_back(view);
  }
  return out;
}

}  // namespace

Experiment MakeHeuristicsExperiment() {
  Experiment e;
  e.name = "heuristics";
  e.description =
      "thesis fig. 6.7-6.9: expansions and cost vs overestimation alpha, and the risk "
      "heuristic's point against the knee";
  e.default_runs = 40;
  e.quick_runs = 3;
  using T = ParameterSpec::Type;
  e.parameters = ModelParameterSpecs();
  e.parameters.push_back({"world", T::kString, "default", "built-in world name or world file"});
  e.parameters.push_back({"max-altitude", T::kDouble, "10", "top of the planning grid, metres"});
  e.parameters.push_back({"altitude", T::kDouble, "2", "start and goal layer (contains it), m"});
  e.parameters.push_back({"min-distance", T::kDouble, "30", "horizontal start-goal distance, m"});
  e.parameters.push_back({"known-radius", T::kDouble, "10",
                          "ground truth within this radius of the start, m; < 0: all"});
  e.parameters.push_back({"alphas", T::kString, "1,1.25,1.5,2,3,4,6,8,12,16,24,32",
                          "overestimation factors, ascending, starting with 1"});
  e.parameters.push_back({"max-expansions", T::kInt, "0", "budget per search (0: none)"});
  e.parameters.push_back({"picture-runs", T::kInt, "1", "runs that record expanded vertices"});
  e.parameters.push_back({"picture-alpha", T::kDouble, "4", "alpha drawn besides 1 and risk"});
  e.run = RunHeuristics;
  e.summarise = SummariseHeuristics;
  return e;
}

}  // namespace riskplan::experiments
