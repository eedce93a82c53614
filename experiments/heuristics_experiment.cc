// `riskplan experiment heuristics`: thesis ch. 6.4, fig. 6.7-6.9 — overestimated heuristics
// (weighted A*, h = alpha * h_d, eq. 5.9) swept over alpha against the risk heuristic without
// overestimation (eq. 5.8, alpha = 1), on the 10-connected cell graph ("search3D") with the
// `prior` strategy's cost model (planning_setup.h).
//
// Run r: one query in the world drawn from the run's seed — start and goal in ground-truth free
// cells of the `altitude` layer, at least `min-distance` apart horizontally — planned once per
// map variant of `known-radii`: cells within that radius of the start hold the ground truth, the
// rest are unknown and carry the height prior (a negative radius: everything known). The default
// 10 m is what a drone at the start would know; 40 m (most of the 80 m default world) is the
// mostly-known map of fig. 6.7, where the search "only expands vertices close to obstacles".
// Each configuration's solution cost (the true path cost F) and expansions are divided by those
// of exact A* (alpha = 1) on the same query and map. The first `picture-runs` runs also record a
// top view of the expanded vertices for alpha = 1, the `picture-alpha` and the risk heuristic.
// overestimate.csv: along exact A*'s path, the risk heuristic's terms against the cost still to
// go, cell by cell (AddOverestimateRows).
//
// Decided before any run, per map variant:
//   the knee: the alpha point closest to the origin with both axes (geometric mean expansion
//     ratio, mean cost ratio) normalised to [0, 1] over the sweep (the thesis: "choose alpha such
//     that we are closest to the origin"). It counts only when interior: not the first or last
//     alpha, and the sweep has flattened at its end (the last two alphas' expansions and costs
//     within 5 %), so that more alphas would not move the normalisation (OriginKnee).
//   "the risk heuristic finds the knee", as dominance over the knee's alpha, paired per query:
//     the geometric mean of expansions(risk) / expansions(knee alpha) and the mean of
//     cost(risk) / cost(knee alpha), each with its 95 % interval, must both lie below 1.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/planning_setup.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/planner.h"

namespace riskplan::experiments {
namespace {

constexpr double kFlatTolerance = 0.05;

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

// Where the risk heuristic overestimates (overestimate.csv): along exact A*'s optimal path every
// suffix is optimal, so the cost still to go from each of its cells, h*(u), is the suffix's cost,
// split into its distance and risk terms. One row per path cell before the goal: the eq. 5.8
// heuristic's distance term h_d (a lower bound of the distance still to go) and risk term
// lambda * (p_prior(u_z) * (h_d cells - 1) + r(t)), the suffix's distance and risk costs, whether
// the cell is known, and its own lambda * r against lambda * p_prior of its layer.
void AddOverestimateRows(Table& table, int run, double known_radius, const DenseRiskMap& map,
                         const PlanningModel& model, const SearchQuery& q,
                         const SearchSummary& optimal) {
  if (!optimal.solved() || optimal.vertices.size() < 2) return;
  const CellGraph3D<DenseRiskMap> graph(map, model.cost, Connectivity::k10);
  const auto distance = graph.MakeHeuristic(q.goal, HeuristicOptions{1.0, false, false}, false);
  const auto with_risk = graph.MakeHeuristic(q.goal, HeuristicOptions{1.0, false, true}, false);
  const std::vector<VertexId>& path = optimal.vertices;
  std::vector<CostBreakdown> to_go(path.size());  // to_go[i]: the suffix from path[i]
  for (std::size_t i = path.size() - 1; i-- > 0;) {
    to_go[i] = to_go[i + 1];
    graph.AccumulateEdge(path[i], path[i + 1], &to_go[i]);
  }
  const double lambda = model.cost.risk_weight;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const VertexId v = path[i];
    const Cell c = graph.CellOf(v);
    const double hd = distance(v), hr = with_risk(v) - hd;
    const double star = to_go[i].distance_cost + to_go[i].risk_cost;
    AddRunRow(table, run,
              {Table::Cell(known_radius), Table::Cell(static_cast<std::int64_t>(i)),
               Table::Cell(map.IsKnown(graph.CellIdOf(v)) ? 1 : 0),
               Table::Cell(lambda * map.Risk(graph.CellIdOf(v))),
               Table::Cell(lambda * map.PriorRisk(c.z)), Table::Cell(hd), Table::Cell(hr),
               Table::Cell(to_go[i].distance_cost), Table::Cell(to_go[i].risk_cost),
               Table::Cell(hd + hr - star)});
  }
}

void RunHeuristics(ExperimentContext& ctx) {
  const PlanningModel model = ModelFromContext(ctx);
  std::vector<double> alphas = ParseDoubleList("alphas", ctx.String("alphas"));
  for (double a : alphas) {
    if (!(a >= 1.0)) throw ExperimentError("--alphas: each alpha must be >= 1");
  }
  if (alphas.front() != 1.0) throw ExperimentError("--alphas must start with 1 (the reference)");
  const std::vector<double> known_radii = ParseDoubleList("known-radii", ctx.String("known-radii"));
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
  Table& results = ctx.table("searches", {{"known_radius_m"},
                                          {"config"},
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
  Table& overestimate = ctx.table("overestimate", {{"known_radius_m"},
                                                   {"step"},
                                                   {"known"},
                                                   {"cell_risk_cost"},
                                                   {"prior_risk_cost"},
                                                   {"h_distance"},
                                                   {"h_risk"},
                                                   {"to_go_distance"},
                                                   {"to_go_risk"},
                                                   {"overestimate"}});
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
    for (double known_radius : known_radii) {
      VoxelGrid known = truth;
      ForgetBeyond(&known, q.start, known_radius);
      const DenseRiskMap map(std::move(known), model.risk);
      const bool pictured = run < picture_runs;
      const std::string prefix = "r" + Short(known_radius) + " ";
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
          AddOverestimateRows(overestimate, run, known_radius, map, model, q, r);
        }
        const double cost = r.solved() ? r.cost : std::nan("");
        AddRunRow(results, run,
                  {Table::Cell(known_radius), Table::Cell(c.name), Table::Cell(c.alpha),
                   Table::Cell(c.risk ? 1 : 0), Table::Cell(std::string(EnumToString(r.status))),
                   Table::Cell(cost), Table::Cell(r.expansions), Table::Cell(cost / base_cost),
                   Table::Cell(static_cast<double>(r.expansions) / base_expansions),
                   Table::Cell(ToString(q.start)), Table::Cell(ToString(q.goal)),
                   Table::Cell(r.time_in_seconds)});
        if (draw) {
          AddPictureExpanded(picture, run, prefix + c.name, GraphKind::kCell, g, r.expanded);
          AddPicturePath(picture, run, prefix + c.name, g, r.path);
        }
      }
      if (pictured) AddPictureObstacles(picture, run, map.grid());
    }
    ctx.UnitDone();
  }
}

// One map variant's sweep: per configuration the per-query ratios, by run.
struct Sweep {
  double known_radius = 0.0;
  std::vector<std::string> names;  // alphas ascending as given, then risk
  std::map<std::string, std::map<int, std::pair<double, double>>> by_config;  // run -> (e, c)
  std::map<std::string, int> total;
};

// Where the risk heuristic overestimates (overestimate.csv), per map variant, pooled over the
// queries' optimal paths and split by whether the path cell is known: the share of cells where
// the heuristic exceeds the cost still to go, the mean excess of each of its terms over the
// suffix's, and the cell's own lambda * r against the lambda * p_prior the heuristic charges.
std::string OverestimateMarkdown(const SummaryInput& input) {
  if (!input.tables.count("overestimate")) return "";
  const CsvTable& t = input.tables.at("overestimate");
  const std::vector<double> radius = t.Numbers("known_radius_m"), known = t.Numbers("known"),
                            step = t.Numbers("step"), cell = t.Numbers("cell_risk_cost"),
                            prior = t.Numbers("prior_risk_cost"), hd = t.Numbers("h_distance"),
                            hr = t.Numbers("h_risk"), gd = t.Numbers("to_go_distance"),
                            gr = t.Numbers("to_go_risk"), over = t.Numbers("overestimate");
  struct Acc {
    int cells = 0, over = 0, entered = 0;
    double excess = 0, risk_excess = 0, distance_excess = 0, cell = 0, prior = 0;
  };
  std::map<double, std::map<int, Acc>> acc;  // radius -> known -> sums
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    Acc& a = acc[radius[i]][static_cast<int>(known[i])];
    ++a.cells;
    a.over += over[i] > 1e-9 * std::max(1.0, gd[i] + gr[i]);
    a.excess += over[i];
    a.risk_excess += hr[i] - gr[i];
    a.distance_excess += hd[i] - gd[i];
    if (step[i] > 0) {  // a cell the path enters (the start is not entered)
      ++a.entered;
      a.cell += cell[i];
      a.prior += prior[i];
    }
  }
  // At each query's start: the risk term's excess over the risk still to go, split by the path's
  // cells into the layer part (lambda * (p_prior of the start's layer - p_prior of the cell's):
  // the heuristic charges the start layer's prior for every cell still to go), the known part
  // (lambda * (p_prior of the cell's layer - r of the cell)) and the rest (the path's cell count
  // against h_d - 1, and the target's term).
  struct Split {
    int queries = 0;
    double to_go = 0, total = 0, layer = 0, known = 0;
  };
  std::map<double, Split> split;  // radius -> sums over the queries
  {
    double start_prior = 0;
    Split* current = nullptr;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      if (step[i] == 0) {
        current = &split[radius[i]];
        ++current->queries;
        current->to_go += gd[i] + gr[i];
        current->total += hr[i] - gr[i];
        start_prior = prior[i];
      } else if (current != nullptr) {
        current->layer += start_prior - prior[i];
        current->known += prior[i] - cell[i];
      }
    }
  }
  std::vector<std::vector<std::string>> split_rows;
  for (const auto& [r, sp] : split) {
    const double n = std::max(sp.queries, 1);
    split_rows.push_back({r < 0 ? std::string("all") : Short(r) + " m", std::to_string(sp.queries),
                          FormatFixed(sp.to_go / n, 1), FormatFixed(sp.total / n, 1),
                          FormatFixed(sp.layer / n, 1), FormatFixed(sp.known / n, 1),
                          FormatFixed((sp.total - sp.layer - sp.known) / n, 1)});
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [r, by_known] : acc) {
    for (const auto& [k, a] : by_known) {
      const double n = std::max(a.cells, 1), m = std::max(a.entered, 1);
      rows.push_back({r < 0 ? std::string("all") : Short(r) + " m", k ? "known" : "unknown",
                      std::to_string(a.cells), FormatFixed(100.0 * a.over / n, 1) + " %",
                      FormatFixed(a.excess / n, 2), FormatFixed(a.risk_excess / n, 2),
                      FormatFixed(a.distance_excess / n, 2), FormatFixed(a.cell / m, 3),
                      FormatFixed(a.prior / m, 3)});
    }
  }
  return "\n\nWhere the risk heuristic overestimates (overestimate.csv): along each query's "
         "optimal "
         "path (exact A*), the cost still to go from a cell is its suffix's cost. Per path cell, "
         "split by whether the cell is known: the share where the eq. 5.8 heuristic exceeds it, "
         "the mean excess, the excess of its risk term over the suffix's risk cost and of its "
         "distance term over the suffix's distance cost (never above 0), and, over the cells the "
         "path enters, their mean lambda * r against the lambda * p_prior of their layer that the "
         "heuristic charges per cell still to go.\n\n" +
         MarkdownTable(
             {"known within", "path cell", "cells", "overestimated", "excess", "risk term excess",
              "distance term excess", "lambda r per cell", "lambda p_prior per cell"},
             rows) +
         "\nAt each query's start (mean over the queries): the optimal cost to go, and the risk "
         "term's excess over the risk "
         "cost still to go, split over the cells the path enters: *layer*, the start layer's "
         "lambda * p_prior, which the heuristic charges for every cell still to go, minus that "
         "of the cell's layer; *known*, the cell's layer's lambda * p_prior minus the cell's "
         "lambda * r; *rest*, the path's cell count against h_d - 1 and the target's term.\n\n" +
         MarkdownTable({"known within", "queries", "cost to go", "risk term excess", "layer",
                        "known", "rest"},
                       split_rows);
}

SummaryOutput SummariseHeuristics(const SummaryInput& input) {
  SummaryOutput out;
  const CsvTable& t = input.tables.at("searches");
  const std::vector<double> run = t.Numbers("run");
  const std::vector<double> radius = t.Numbers("known_radius_m");
  const std::vector<std::string> config = t.Strings("config");
  const std::vector<std::string> status = t.Strings("status");
  const std::vector<double> cost = t.Numbers("cost");
  const std::vector<double> expansions = t.Numbers("expansions");
  std::vector<Sweep> sweeps;
  for (std::size_t i = 0; i < config.size(); ++i) {
    auto it = std::find_if(sweeps.begin(), sweeps.end(),
                           [&](const Sweep& s) { return s.known_radius == radius[i]; });
    if (it == sweeps.end()) {
      sweeps.push_back({});
      sweeps.back().known_radius = radius[i];
      it = sweeps.end() - 1;
    }
    if (std::find(it->names.begin(), it->names.end(), config[i]) == it->names.end())
      it->names.push_back(config[i]);
    ++it->total[config[i]];
    if (status[i] == "solved" && std::isfinite(cost[i]) && cost[i] > 0.0) {
      it->by_config[config[i]][static_cast<int>(run[i])] = {std::max(expansions[i], 1.0), cost[i]};
    }
  }
  out.markdown =
      "World '" + RecordedParameter(input, "world", "default") +
      "', 10-connected cell graph, lambda " + RecordedParameter(input, "lambda", "500") +
      ". Ratios are per query against exact A* (alpha = 1) on the same map: expansions as a "
      "geometric mean, cost as a mean, with 95 % intervals. The knee is the alpha point closest "
      "to the origin on axes normalised over the sweep; it counts when interior (not an end "
      "point, and the sweep's last two points within 5 %: flattened).\n\n";
  std::vector<ClaimCheck> checks;
  std::string knee_arg;
  for (const Sweep& sw : sweeps) {
    const std::string variant = sw.known_radius < 0
                                    ? std::string("everything known")
                                    : "known within " + Short(sw.known_radius) + " m of the start";
    const std::string& base = sw.names.front();  // alpha = 1
    auto ratios = [&](const std::string& name, const std::string& against, bool use_cost) {
      std::vector<double> v;
      if (!sw.by_config.count(name) || !sw.by_config.count(against)) return v;
      const auto& ref = sw.by_config.at(against);
      for (const auto& [r, ec] : sw.by_config.at(name)) {
        const auto it = ref.find(r);
        if (it == ref.end()) continue;
        v.push_back(use_cost ? ec.second / it->second.second : ec.first / it->second.first);
      }
      return v;
    };
    std::vector<std::vector<std::string>> rows;
    std::vector<double> xs, ys;
    std::vector<std::string> curve;
    std::string risk_name;
    for (const std::string& n : sw.names) {
      const std::vector<double> e = ratios(n, base, false), c = ratios(n, base, true);
      const int solved = sw.by_config.count(n) ? static_cast<int>(sw.by_config.at(n).size()) : 0;
      const Interval ge =
          e.empty() ? Interval{std::nan(""), std::nan(""), std::nan("")} : GeometricMeanInterval(e);
      const Interval mc = MeanInterval(c);
      rows.push_back({n, std::to_string(solved) + "/" + std::to_string(sw.total.at(n)),
                      FormatInterval(ge, 3), FormatInterval(mc, 4)});
      if (n == "risk") {
        risk_name = n;
      } else if (!e.empty()) {
        curve.push_back(n);
        xs.push_back(ge.estimate);
        ys.push_back(mc.estimate);
      }
    }
    const SweepKnee knee = OriginKnee(xs, ys, kFlatTolerance);
    const std::string knee_name =
        knee.index >= 0 ? curve[static_cast<std::size_t>(knee.index)] : std::string("none");
    out.markdown +=
        "### " + variant + "\n\n" +
        MarkdownTable({"configuration", "solved", "expansions / A*", "cost / optimal"}, rows) +
        "\nKnee: " + knee_name + " (normalised distance to the origin " + Short(knee.distance) +
        "); " +
        (knee.interior ? "interior"
                       : std::string("not interior: ") +
                             (knee.flattened ? "it is an end point of the sweep"
                                             : "the sweep has not flattened at its "
                                               "end; extend --alphas")) +
        ".\n\n";
    if (knee.index >= 0) {
      knee_arg += (knee_arg.empty() ? "" : ",") + Table::Cell(sw.known_radius) + ":" + knee_name;
    }
    const auto sweep_n =
        static_cast<std::int64_t>(sw.by_config.count(base) ? sw.by_config.at(base).size() : 0);
    ClaimCheck inside = CheckClaim(
        "the alpha sweep contains its knee (fig. 6.8, 6.9), " + variant,
        {knee.interior ? 1.0 : 0.0, knee.interior ? 1.0 : 0.0, knee.interior ? 1.0 : 0.0},
        {1.0, 1.0}, sweep_n, "queries", "", 0);
    inside.measured =
        "knee " + knee_name + " of " + std::to_string(curve.size()) + " alphas" +
        (curve.empty() ? std::string() : " (" + curve.front() + " .. " + curve.back() + ")") +
        (knee.flattened ? ", sweep flattened" : ", sweep not flattened");
    inside.test =
        "exact: the point closest to the origin on normalised axes is neither end of the sweep, "
        "and the last two alphas' expansion and cost ratios are within 5 %";
    checks.push_back(inside);
    // Dominance over the knee's alpha, paired per query.
    Interval de{std::nan(""), std::nan(""), std::nan("")}, dc = de;
    std::int64_t n = 0;
    if (!risk_name.empty() && knee.interior) {
      const std::vector<double> e = ratios(risk_name, knee_name, false);
      const std::vector<double> c = ratios(risk_name, knee_name, true);
      if (!e.empty()) de = GeometricMeanInterval(e);
      dc = MeanInterval(c);
      n = static_cast<std::int64_t>(e.size());
    }
    const std::string against = knee.interior ? knee_name : std::string("no interior knee");
    ClaimCheck fewer = CheckClaim(
        "the risk heuristic without overestimation finds the knee (ch. 6.4.2, fig. 6.9): fewer "
        "expansions than the knee's alpha, " +
            variant,
        de, {-std::numeric_limits<double>::infinity(), 1.0}, n, "queries", "", 3);
    fewer.test = "expansions(risk) / expansions(" + against +
                 ") per query, geometric mean, 95 % interval (normal on the logarithms); holds "
                 "when it lies below 1";
    checks.push_back(fewer);
    ClaimCheck cheaper = CheckClaim(
        "the risk heuristic without overestimation finds the knee (ch. 6.4.2, fig. 6.9): lower "
        "cost than the knee's alpha, " +
            variant,
        dc, {-std::numeric_limits<double>::infinity(), 1.0}, n, "queries", "", 4);
    cheaper.test = "cost(risk) / cost(" + against +
                   ") per query (true path cost F), mean, 95 % interval (normal); holds when it "
                   "lies below 1";
    checks.push_back(cheaper);
  }
  out.markdown += "Dominance holds when both the expansion and the cost rows of the claims hold.";
  out.markdown += OverestimateMarkdown(input) + "\n";
  for (const ClaimCheck& c : checks) out.claims.push_back(AsClaim(c));
  const std::string plot = "heuristics.png", view = "heuristics_expanded.png";
  if (RunPlotScript(
          "heuristics.py",
          {"--searches", t.path, "--picture", input.tables.at("picture").path, "--knees", knee_arg,
           "--out", input.out_dir + "/" + plot, "--view-out", input.out_dir + "/" + view})) {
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
  e.parameters.push_back({"known-radii", T::kString, "10,40",
                          "map variants: ground truth within this radius of the start, m; "
                          "< 0: all (40 m: the mostly-known map of fig. 6.7)"});
  e.parameters.push_back({"alphas", T::kString,
                          "1,1.25,1.5,2,3,4,6,8,12,16,24,32,48,64,96,128,192,256",
                          "overestimation factors, ascending, starting with 1; the sweep must "
                          "flatten at its end for the knee to count"});
  e.parameters.push_back({"max-expansions", T::kInt, "0", "budget per search (0: none)"});
  e.parameters.push_back({"picture-runs", T::kInt, "1", "runs that record expanded vertices"});
  e.parameters.push_back({"picture-alpha", T::kDouble, "4", "alpha drawn besides 1 and risk"});
  e.run = RunHeuristics;
  e.summarise = SummariseHeuristics;
  return e;
}

}  // namespace riskplan::experiments
