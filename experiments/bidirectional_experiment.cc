// `riskplan experiment bidirectional`: thesis ch. 6.5, fig. 6.10 and 6.11 — bidirectional A*
// (planners/bidirectional_search.h) against one-way A* with a wall between start and goal.
//
// Run r: a world of `size-x` x `size-y` m with ground, up to `max-altitude`, and one wall 1 m
// thick across the x axis, drawn from the run's seed: its x in the middle third, centred near the
// middle, its height uniform in [wall-min-height, max-altitude] m (a full-height wall must be
// flown around, a lower one may be crossed above). Start and goal are in the `altitude` layer,
// 3-12 m in front of and behind the wall, within 4 m of its centre line, both free and
// enterable. The same placement is planned once per length of `wall-lengths`; length 0 is the
// no-wall control (the same start and goal in the empty world). Everything is known (the ground
// truth). For each alpha of `alphas`, one-way (weighted) A* and bidirectional (weighted) A* on the
// 10-connected cell graph with the `prior` strategy's cost model; the ratios bidirectional /
// one-way of expansions and of search time are the measures. The first `picture-runs` runs record
// both searches' expanded vertices at `picture-alpha` and the longest wall.
//
// Decided before any run, per alpha, with the longest wall of `wall-lengths`:
//   "about twice the expansions" / "about double the time": the geometric mean of the per-
//     placement ratio (95 % interval, normal on the logarithms) lies in [1.5, 2.5];
//   "because of the wall": the per-placement expansion ratio with the wall divided by the same
//     placement's ratio without it, geometric mean, lies in [1.5, 2.5].
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/planning_setup.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/planner.h"

namespace riskplan::experiments {
namespace {

constexpr double kTwiceLow = 1.5, kTwiceHigh = 2.5;  // "about twice", "about double"

struct Placement {
  maps::World world;
  Point3 start, goal;
};

// The placement with the wall at its longest length; WithWallLength() rebuilds it per length.
Placement DrawPlacement(std::mt19937_64& rng, double sx, double sy, double top, double altitude,
                        double length, double min_height) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Placement p;
  p.world.name = "wall";
  p.world.bounds = {{0.0, 0.0, 0.0}, {sx, sy, top}};
  p.world.ground.present = true;
  // Whole metres, so the wall occupies whole cells.
  const double wx = std::floor(sx / 3.0 + unit(rng) * sx / 3.0);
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

// The same placement with the wall `length` m long (0: no wall), the centre kept.
maps::World WithWallLength(const Placement& p, double length, double sy) {
  maps::World w = p.world;
  if (length <= 0.0) {
    w.boxes.clear();
  } else {
    w.boxes.front().size.y = std::min(length, sy - 2.0);
  }
  return w;
}

void RunBidirectional(ExperimentContext& ctx) {
  const PlanningModel model = ModelFromContext(ctx);
  const std::vector<double> alphas = ParseDoubleList("alphas", ctx.String("alphas"));
  for (double a : alphas) {
    if (!(a >= 1.0)) throw ExperimentError("--alphas: each alpha must be >= 1");
  }
  const double sx = ctx.Double("size-x"), sy = ctx.Double("size-y");
  const double top = ctx.Double("max-altitude"), altitude = ctx.Double("altitude");
  std::vector<double> lengths = ParseDoubleList("wall-lengths", ctx.String("wall-lengths"));
  std::sort(lengths.begin(), lengths.end());
  const double min_height = ctx.Double("wall-min-height");
  const double picture_alpha = ctx.Double("picture-alpha");
  const int picture_runs = static_cast<int>(ctx.Int("picture-runs"));
  if (!(sx >= 30.0 && sx <= 500.0) || !(sy >= 12.0 && sy <= 500.0)) {
    throw ExperimentError("--size-x must be in [30, 500] m and --size-y in [12, 500] m");
  }
  if (!(top > altitude + 1.0) || !(altitude >= 1.0) || !(top <= 100.0)) {
    throw ExperimentError("--altitude must be >= 1 m and --max-altitude above it, <= 100 m");
  }
  for (double l : lengths) {
    if (!(l == 0.0 || (l >= 1.0 && l <= 500.0)) || l != std::floor(l)) {
      throw ExperimentError("--wall-lengths: each must be 0 (no wall) or whole metres in [1, 500]");
    }
  }
  if (!(lengths.back() >= 1.0)) throw ExperimentError("--wall-lengths needs one wall (>= 1 m)");
  if (!(min_height >= 1.0 && min_height <= top)) {
    throw ExperimentError("--wall-min-height must be in [1, --max-altitude]");
  }
  Table& results = ctx.table("searches", {{"alpha"},
                                          {"search"},
                                          {"status"},
                                          {"cost"},
                                          {"expansions"},
                                          {"forward_expansions"},
                                          {"first_meet_expansions"},
                                          {"last_meet_expansions"},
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
    std::vector<VoxelGrid> grids(lengths.size());
    SearchQuery q;
    bool ok = false;
    for (int attempt = 0; attempt < 100 && !ok; ++attempt) {
      p = DrawPlacement(rng, sx, sy, top, altitude, lengths.back(), min_height);
      ok = true;
      for (std::size_t k = 0; k < lengths.size() && ok; ++k) {
        grids[k] =
            GroundTruthGrid(WithWallLength(p, lengths[k], sy), model.cell_size_in_meters, top);
        const DenseRiskMap probe(grids[k], model.risk);
        const GridGeometry& g = grids[k].geometry();
        ok = g.CellAt(p.start, &q.start) && g.CellAt(p.goal, &q.goal) &&
             model.cost.AllowsCellRisk(probe.Risk(g.Id(q.start))) &&
             model.cost.AllowsCellRisk(probe.Risk(g.Id(q.goal)));
      }
    }
    if (!ok) throw ExperimentError("no enterable start and goal found around the wall");
    const maps::Box& wall = p.world.boxes.front();
    const bool pictured = run < picture_runs;
    for (std::size_t k = 0; k < lengths.size(); ++k) {
      const DenseRiskMap map(grids[k], model.risk);
      const GridGeometry& g = map.geometry();
      const double length = lengths[k] > 0.0 ? std::min(lengths[k], sy - 2.0) : 0.0;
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
          const bool draw = pictured && alpha == picture_alpha && k + 1 == lengths.size();
          po.search.record_expanded = draw;
          Planner<DenseRiskMap> planner(map, po);
          const SearchSummary r = planner.Solve(q);
          const std::string name = bidirectional ? "bidirectional" : "one-way";
          AddRunRow(results, run,
                    {Table::Cell(alpha), Table::Cell(name),
                     Table::Cell(std::string(EnumToString(r.status))),
                     Table::Cell(r.solved() ? r.cost : std::nan("")), Table::Cell(r.expansions),
                     Table::Cell(r.forward_expansions), Table::Cell(r.expansions_at_first_meet),
                     Table::Cell(r.expansions_at_last_meet), Table::Cell(wall.center.x - 0.5),
                     Table::Cell(length), Table::Cell(wall.size.z), Table::Cell(ToString(q.start)),
                     Table::Cell(ToString(q.goal)), Table::Cell(r.time_in_seconds)});
          if (draw) {
            AddPictureExpanded(picture, run, name, GraphKind::kCell, g, r.expanded);
            AddPicturePath(picture, run, name, g, r.path);
          }
        }
      }
      if (pictured && k + 1 == lengths.size()) AddPictureObstacles(picture, run, grids[k]);
    }
    ctx.UnitDone();
  }
}

// Per placement (run), alpha and wall length: the two searches' expansions and times.
struct Pair {
  double one_way_expansions = 0.0, bidirectional_expansions = 0.0;
  double one_way_seconds = 0.0, bidirectional_seconds = 0.0;
  double forward = 0.0, first_meet = 0.0, last_meet = 0.0;  // bidirectional's, when recorded
  int found = 0;                                            // 2 when both searches solved
};

SummaryOutput SummariseBidirectional(const SummaryInput& input) {
  SummaryOutput out;
  const CsvTable& t = input.tables.at("searches");
  const std::vector<double> run = t.Numbers("run");
  const std::vector<double> alpha = t.Numbers("alpha");
  const std::vector<double> length = t.Numbers("wall_length_m");
  const std::vector<std::string> search = t.Strings("search");
  const std::vector<std::string> status = t.Strings("status");
  const std::vector<double> expansions = t.Numbers("expansions");
  const std::vector<double> seconds = t.Numbers("seconds");
  const bool sides = t.ColumnIndex("forward_expansions") >= 0;  // absent in older records
  const std::vector<double> forward = sides ? t.Numbers("forward_expansions") : expansions,
                            first_meet = sides ? t.Numbers("first_meet_expansions") : expansions,
                            last_meet = sides ? t.Numbers("last_meet_expansions") : expansions;
  // (alpha, length) -> run -> pair.
  std::map<std::pair<double, double>, std::map<int, Pair>> pairs;
  std::map<std::pair<double, double>, int> unsolved;
  for (std::size_t i = 0; i < run.size(); ++i) {
    Pair& p = pairs[{alpha[i], length[i]}][static_cast<int>(run[i])];
    const double e = std::max(expansions[i], 1.0);
    const double sec = std::max(seconds[i], 1e-7);  // below the clock's resolution
    if (search[i] == "bidirectional") {
      p.bidirectional_expansions = e;
      p.bidirectional_seconds = sec;
      p.forward = forward[i];
      p.first_meet = first_meet[i];
      p.last_meet = last_meet[i];
    } else {
      p.one_way_expansions = e;
      p.one_way_seconds = sec;
    }
    if (status[i] == "solved") {
      ++p.found;
    } else {
      ++unsolved[{alpha[i], length[i]}];
    }
  }
  std::vector<double> alphas, lengths;
  for (const auto& [key, unused] : pairs) {
    if (std::find(alphas.begin(), alphas.end(), key.first) == alphas.end())
      alphas.push_back(key.first);
    if (std::find(lengths.begin(), lengths.end(), key.second) == lengths.end())
      lengths.push_back(key.second);
  }
  std::sort(alphas.begin(), alphas.end());
  std::sort(lengths.begin(), lengths.end());
  const double longest = lengths.empty() ? 0.0 : lengths.back();
  const bool control = !lengths.empty() && lengths.front() == 0.0;
  auto ratios = [&](double a, double l, bool time) {
    std::map<int, double> r;
    for (const auto& [run_index, p] : pairs[{a, l}]) {
      if (p.found < 2) continue;
      r[run_index] = time ? p.bidirectional_seconds / p.one_way_seconds
                          : p.bidirectional_expansions / p.one_way_expansions;
    }
    return r;
  };
  auto values = [](const std::map<int, double>& m) {
    std::vector<double> v;
    for (const auto& [k, x] : m) v.push_back(x);
    return v;
  };
  std::vector<std::vector<std::string>> rows;
  std::vector<ClaimCheck> checks;
  const Interval none{std::nan(""), std::nan(""), std::nan("")};
  for (double a : alphas) {
    const std::map<int, double> base = control ? ratios(a, 0.0, false) : std::map<int, double>{};
    for (double l : lengths) {
      const std::map<int, double> e = ratios(a, l, false), tm = ratios(a, l, true);
      std::vector<double> effect;
      for (const auto& [r, x] : e) {
        const auto it = base.find(r);
        if (it != base.end()) effect.push_back(x / it->second);
      }
      const Interval ge = e.empty() ? none : GeometricMeanInterval(values(e));
      const Interval gt = tm.empty() ? none : GeometricMeanInterval(values(tm));
      const Interval gw = effect.empty() || l == 0.0 ? none : GeometricMeanInterval(effect);
      rows.push_back({Short(a), l == 0.0 ? std::string("none") : Short(l) + " m",
                      std::to_string(e.size()), FormatInterval(ge, 3), FormatInterval(gt, 3),
                      l == 0.0 ? std::string("(control)") : FormatInterval(gw, 3),
                      std::to_string(unsolved[{a, l}])});
      if (l != longest) continue;
      const auto n = static_cast<std::int64_t>(e.size());
      const std::string at = "alpha " + Short(a) + ", wall " + Short(l) + " m";
      ClaimCheck ce = CheckClaim(
          "bidirectional search expands about twice as many vertices as one-way search with a "
          "wall between start and goal (ch. 6.5, fig. 6.10, 6.11); " +
              at,
          ge, {kTwiceLow, kTwiceHigh}, n, "placements", "", 3);
      ce.test =
          "expansions bidirectional / one-way per placement, geometric mean, 95 % interval "
          "(normal on the logarithms); holds when it lies in [1.5, 2.5]";
      checks.push_back(ce);
      ClaimCheck ct = CheckClaim(
          "bidirectional search takes about double the time of one-way search with a wall "
          "(ch. 6.5); " +
              at,
          gt, {kTwiceLow, kTwiceHigh}, static_cast<std::int64_t>(tm.size()), "placements", "", 3);
      ct.test =
          "search time bidirectional / one-way per placement (wall clock, this machine), "
          "geometric mean, 95 % interval; holds when it lies in [1.5, 2.5]";
      checks.push_back(ct);
      ClaimCheck cw = CheckClaim(
          "the doubling is caused by the wall (ch. 6.5: 'the search will expand a lot of "
          "vertices in front of the wall'); " +
              at + " against no wall",
          gw, {kTwiceLow, kTwiceHigh}, static_cast<std::int64_t>(effect.size()), "placements", "",
          3);
      cw.test = control ? "per placement: expansion ratio with the wall / the same placement's "
                          "ratio without it, geometric mean, 95 % interval; holds when it lies in "
                          "[1.5, 2.5]"
                        : "no no-wall control in --wall-lengths (add 0)";
      checks.push_back(cw);
    }
  }
  out.markdown =
      "Walls (1 m thick) between start and goal, everything known, 10-connected cell graph, "
      "lambda " +
      RecordedParameter(input, "lambda", "500") +
      ". Each placement is planned with every wall length; 'none' is the no-wall control with the "
      "same start and goal. Ratios per placement, bidirectional / one-way, geometric means with "
      "95 % intervals; 'wall effect' divides each placement's expansion ratio by its no-wall "
      "ratio. Times are wall-clock search times on this machine.\n\n" +
      MarkdownTable({"alpha", "wall", "placements", "expansion ratio", "time ratio",
                     "wall effect (expansion ratio / no wall)", "unsolved searches"},
                    rows);
  if (sides) {
    // Where bidirectional's expansions go: per placement, its expansions when the two sides
    // first met and when the returned path was found (mu's last improvement), and its total,
    // each over one-way's expansions; and the forward side's share of its expansions.
    std::vector<std::vector<std::string>> side_rows;
    for (double a : alphas) {
      for (double l : lengths) {
        std::vector<double> first, last, total, share;
        for (const auto& [r, p] : pairs[{a, l}]) {
          if (p.found < 2) continue;
          first.push_back(std::max(p.first_meet, 1.0) / p.one_way_expansions);
          last.push_back(std::max(p.last_meet, 1.0) / p.one_way_expansions);
          total.push_back(p.bidirectional_expansions / p.one_way_expansions);
          share.push_back(p.forward / p.bidirectional_expansions);
        }
        if (first.empty()) continue;
        side_rows.push_back({Short(a), l == 0.0 ? std::string("none") : Short(l) + " m",
                             std::to_string(first.size()),
                             FormatInterval(GeometricMeanInterval(first), 3),
                             FormatInterval(GeometricMeanInterval(last), 3),
                             FormatInterval(GeometricMeanInterval(total), 3),
                             FormatInterval(MeanInterval(share), 3)});
      }
    }
    out.markdown +=
        "\nWhere bidirectional's expansions go: per placement, its expansions when the two "
        "sides first met, when it found the path it returns (mu's last improvement) and in all "
        "(it stops once mu <= max(min f forward, min f backward)), each over one-way A*'s "
        "expansions (geometric means), and the forward side's share of its expansions (mean); "
        "95 % intervals.\n\n" +
        MarkdownTable({"alpha", "wall", "placements", "first meeting / one-way",
                       "path found / one-way", "all / one-way", "forward share"},
                      side_rows);
  }
  for (const ClaimCheck& c : checks) out.claims.push_back(AsClaim(c));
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
  e.parameters.push_back({"wall-lengths", T::kString, "0,10,20,30",
                          "wall lengths planned per placement, m; 0: the no-wall control"});
  e.parameters.push_back({"wall-min-height", T::kDouble, "5", "m (the maximum: max-altitude)"});
  e.parameters.push_back({"picture-runs", T::kInt, "1", "runs that record expanded vertices"});
  e.parameters.push_back({"picture-alpha", T::kDouble, "2", "alpha of the pictured searches"});
  e.run = RunBidirectional;
  e.summarise = SummariseBidirectional;
  return e;
}

}  // namespace riskplan::experiments
