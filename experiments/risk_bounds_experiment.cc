// `riskplan experiment risk-bounds`: thesis ch. 3.3.2, fig. 3.6 and 3.7.
//
// Table `paths`: random paths (1..max-edges edges, each edge risk uniform in [0, s) with the scale
// s log-uniform in [1e-4, 1)), their R_E, R_P and the bounds of eq. 3.26, to check
// 1 - exp(-R_E) <= R_P <= R_E and |R_E - R_P| < 0.005 while R_E < 0.1.
// Table `grids`: random grid-size x grid-size grids (edge risks uniform in [0, level) for each risk
// level), every simple corner-to-corner path enumerated, the path minimising R_E against the one
// minimising R_P, under the risk alone (the thesis's comparison) and under L + lambda * R.
// A run is one batch of paths and grids drawn from the run's seed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "experiments/experiment_list.h"
#include "experiments/planning_setup.h"
#include "experiments/risk_paths.h"

namespace riskplan::experiments {
namespace {

constexpr double kClaimExpected = 0.1;  // "R_E < 0.1" of ch. 3.3.2

void RunRiskBounds(ExperimentContext& ctx) {
  const int max_edges = static_cast<int>(ctx.Int("max-edges"));
  const int paths_per_run = static_cast<int>(ctx.Int("paths"));
  const int grids_per_level = static_cast<int>(ctx.Int("grids"));
  const int grid_size = static_cast<int>(ctx.Int("grid-size"));
  const double lambda = ctx.Double("lambda");
  const std::vector<double> levels = ParseDoubleList("levels", ctx.String("levels"));
  if (max_edges < 1) throw ExperimentError("--max-edges must be >= 1");
  if (paths_per_run < 1) throw ExperimentError("--paths must be >= 1");
  if (grids_per_level < 1) throw ExperimentError("--grids must be >= 1");
  if (grid_size < 2 || grid_size > 5) throw ExperimentError("--grid-size must be in [2, 5]");
  if (!(lambda > 0.0) || !std::isfinite(lambda)) throw ExperimentError("--lambda must be > 0");
  for (double level : levels) {
    if (!(level > 0.0 && level <= 1.0)) throw ExperimentError("--levels: each must be in (0, 1]");
  }
  const std::vector<std::vector<int>> grid_paths = CornerToCornerSimplePaths(grid_size);
  Table& paths = ctx.table("paths", {{"path"},
                                     {"edges"},
                                     {"risk_scale"},
                                     {"expected_failures"},
                                     {"failure_probability"},
                                     {"lower_bound"},
                                     {"gap"},
                                     {"within_bounds"}});
  Table& grids = ctx.table("grids", {{"objective"},
                                     {"level"},
                                     {"grid"},
                                     {"simple_paths"},
                                     {"same_path"},
                                     {"expected_path_re"},
                                     {"expected_path_rp"},
                                     {"probability_path_rp"},
                                     {"probability_difference"},
                                     {"objective_regret"}});
  Table& timing = ctx.table("timing", {{"paths"}, {"grids"}, {"seconds", true}});
  for (int run : ctx.MyRuns()) {
    const auto start = std::chrono::steady_clock::now();
    std::mt19937_64 rng(ctx.RunSeed(run));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> edge_count(1, max_edges);
    std::vector<double> risks;
    for (int p = 0; p < paths_per_run; ++p) {
      const int n = edge_count(rng);
      const double scale = std::pow(10.0, -4.0 + 4.0 * unit(rng));
      risks.assign(static_cast<std::size_t>(n), 0.0);
      for (double& r : risks) r = scale * unit(rng);
      const double re = ExpectedFailures(risks);
      const double rp = FailureProbability(risks);
      const double lower = FailureProbabilityLowerBound(re);
      // Rounding slack: both sides are computed to about 1e-15 relative.
      const double slack = 1e-12 * std::max(1.0, re);
      const bool within = lower <= rp + slack && rp <= re + slack;
      AddRunRow(
          paths, run,
          {Table::Cell(p), Table::Cell(n), Table::Cell(scale), Table::Cell(re), Table::Cell(rp),
           Table::Cell(lower), Table::Cell(re - rp), Table::Cell(within ? 1 : 0)});
    }
    std::vector<double> edge_risk(static_cast<std::size_t>(GridEdgeCount(grid_size)));
    for (double level : levels) {
      for (int g = 0; g < grids_per_level; ++g) {
        for (double& r : edge_risk) r = level * unit(rng);
        for (GridObjective objective : {GridObjective::kRisk, GridObjective::kDistanceAndRisk}) {
          const ObjectiveComparison c = CompareObjectives(grid_paths, edge_risk, objective, lambda);
          AddRunRow(
              grids, run,
              {Table::Cell(
                   std::string(objective == GridObjective::kRisk ? "risk" : "distance+risk")),
               Table::Cell(level), Table::Cell(g), Table::Cell(static_cast<int>(grid_paths.size())),
               Table::Cell(c.expected_path == c.probability_path ? 1 : 0),
               Table::Cell(c.expected_path_re), Table::Cell(c.expected_path_rp),
               Table::Cell(c.probability_path_rp), Table::Cell(c.probability_difference),
               Table::Cell(c.objective_regret)});
        }
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    AddRunRow(
        timing, run,
        {Table::Cell(paths_per_run), Table::Cell(grids_per_level * static_cast<int>(levels.size())),
         Table::Cell(seconds)});
    ctx.UnitDone();
  }
}

std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
std::string SciInterval(const Interval& i) {
  return Sci(i.estimate) + " [" + Sci(i.low) + ", " + Sci(i.high) + "]";
}

SummaryOutput SummariseRiskBounds(const SummaryInput& input) {
  SummaryOutput out;
  const CsvTable& paths = input.tables.at("paths");
  const CsvTable& grids = input.tables.at("grids");
  // Fig. 3.6 / eq. 3.26.
  const std::vector<double> re = paths.Numbers("expected_failures");
  const std::vector<double> gap = paths.Numbers("gap");
  const std::vector<double> within = paths.Numbers("within_bounds");
  std::int64_t inside = 0, low_risk = 0;
  double max_gap_low = 0.0;
  for (std::size_t i = 0; i < re.size(); ++i) {
    inside += within[i] > 0.5 ? 1 : 0;
    if (re[i] < kClaimExpected) {
      ++low_risk;
      max_gap_low = std::max(max_gap_low, std::abs(gap[i]));
    }
  }
  // The worst case below R_E = 0.1 is the supremum of R_E - (1 - exp(-R_E)), at R_E -> 0.1.
  const double analytic = kClaimExpected - FailureProbabilityLowerBound(kClaimExpected);
  out.markdown += "Random paths: " + std::to_string(re.size()) + ", of which " +
                  std::to_string(inside) + " satisfy 1 - exp(-R_E) <= R_P <= R_E; " +
                  std::to_string(low_risk) +
                  " have R_E < 0.1, with max |R_E - R_P| = " + Sci(max_gap_low) +
                  " (analytic worst case " + Sci(analytic) + ").\n\n";
  out.claims.push_back(
      {"|R_E - R_P| < 0.005 when R_E < 0.1 (ch. 3.3.2, eq. 3.26, fig. 3.6)",
       "analytic bound " + Sci(analytic) + "; sampled max " + Sci(max_gap_low) + " over " +
           std::to_string(low_risk) + " paths; " + std::to_string(inside) + "/" +
           std::to_string(re.size()) + " paths inside the bounds",
       (analytic < 0.005 && max_gap_low < 0.005 && inside == static_cast<std::int64_t>(re.size()))
           ? "holds"
           : "does not hold"});
  // Fig. 3.7: average difference per objective and level.
  const std::vector<std::string> objective = grids.Strings("objective");
  const std::vector<double> level = grids.Numbers("level");
  const std::vector<double> diff = grids.Numbers("probability_difference");
  const std::vector<double> regret = grids.Numbers("objective_regret");
  const std::vector<double> same = grids.Numbers("same_path");
  const std::vector<double> chosen_re = grids.Numbers("expected_path_re");
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> low_levels, failing;
  for (const std::string obj : {"risk", "distance+risk"}) {
    std::vector<double> levels;
    for (std::size_t i = 0; i < level.size(); ++i) {
      if (objective[i] == obj && std::find(levels.begin(), levels.end(), level[i]) == levels.end())
        levels.push_back(level[i]);
    }
    std::sort(levels.begin(), levels.end());
    for (double l : levels) {
      std::vector<double> d, rg, r;
      std::int64_t same_count = 0;
      for (std::size_t i = 0; i < level.size(); ++i) {
        if (objective[i] != obj || level[i] != l) continue;
        d.push_back(diff[i]);
        rg.push_back(regret[i]);
        r.push_back(chosen_re[i]);
        same_count += same[i] > 0.5 ? 1 : 0;
      }
      const Interval md = MeanInterval(d);
      const double mean_re = MeanInterval(r).estimate;
      rows.push_back(
          {obj, Sci(l), std::to_string(d.size()), Sci(mean_re), SciInterval(md),
           SciInterval(MeanInterval(rg)),
           FormatInterval(ProportionInterval(same_count, static_cast<std::int64_t>(d.size())), 3)});
      if (obj == "risk" && mean_re < kClaimExpected) {
        low_levels.push_back(Sci(l) + ": " + SciInterval(md));
        if (!(md.estimate < 1e-6)) failing.push_back(Sci(l));
      }
    }
  }
  out.markdown +=
      "Mean over random grids of R_P(path minimising R_E) - R_P(path minimising R_P), "
      "edge risks uniform in [0, level):\n\n";
  out.markdown +=
      MarkdownTable({"objective", "level", "grids", "mean R_E of P_E", "mean R_P difference [95 %]",
                     "mean regret in F_P [95 %]", "same path [95 %]"},
                    rows);
  std::string measured = "risk objective, levels whose mean R_E < 0.1 (level: mean difference): ";
  for (std::size_t i = 0; i < low_levels.size(); ++i) {
    measured += (i ? "; " : "") + low_levels[i];
  }
  std::string verdict = "not testable here (no level with mean R_E < 0.1)";
  if (!low_levels.empty()) {
    if (failing.empty()) {
      verdict = "holds";
    } else if (failing.size() < low_levels.size()) {
      verdict = "partly: above 1e-6 at levels " + [&] {
        std::string s;
        for (const auto& f : failing) s += (s.empty() ? "" : ", ") + f;
        return s;
      }() + " (the difference grows about as level^3; the thesis's levels are not stated)";
    } else {
      verdict = "does not hold at these levels";
    }
  }
  out.claims.push_back(
      {"average R_P difference of minimising R_E instead of R_P on random 3x3 grids is below "
       "1e-6 (ch. 3.3.2, fig. 3.7)",
       measured, verdict});
  const std::string plot = "risk_bounds.png";
  if (RunPlotScript("risk_bounds.py", {"--paths", paths.path, "--grids", grids.path, "--out",
                                       input.out_dir + "/" + plot})) {
    out.plots.push_back(plot);
  }
  return out;
}

}  // namespace

Experiment MakeRiskBoundsExperiment() {
  Experiment e;
  e.name = "risk-bounds";
  e.description =
      "thesis fig. 3.6/3.7: bounds of R_P for a given R_E; R_P vs R_E minimisation on 3x3 grids";
  e.default_runs = 100;
  e.quick_runs = 2;
  using T = ParameterSpec::Type;
  e.parameters = {
      {"paths", T::kInt, "100", "random paths per run"},
      {"max-edges", T::kInt, "50", "edges of a random path: uniform in [1, max-edges]"},
      {"grids", T::kInt, "50", "random grids per run and level"},
      {"grid-size", T::kInt, "3", "vertices per side of the grids, 2..5"},
      {"levels", T::kString, "0.001,0.002,0.005,0.01,0.02,0.05,0.1,0.2,0.5",
       "risk levels: edge risks uniform in [0, level)"},
      {"lambda", T::kDouble, "20", "cost of a failure in edge lengths, for L + lambda * R"},
  };
  e.run = RunRiskBounds;
  e.summarise = SummariseRiskBounds;
  return e;
}

}  // namespace riskplan::experiments
