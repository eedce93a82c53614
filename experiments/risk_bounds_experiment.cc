// `riskplan experiment risk-bounds`: thesis ch. 3.3.2, fig. 3.6 and 3.7.
//
// Table `paths`: random paths (1..max-edges edges, each edge risk uniform in [0, s) with the scale
// s log-uniform in [1e-4, 1)), their R_E, R_P and the bounds of eq. 3.26, to check
// 1 - exp(-R_E) <= R_P <= R_E and |R_E - R_P| < 0.005 while R_E < 0.1.
// Table `grids`: random n x n grids for each n of `grid-sizes`, every edge risk uniform in
// [0, level) with the level drawn log-uniform in [level-min, level-max] per grid, so that the
// chosen paths' R_E spread over several decades; every simple corner-to-corner path enumerated,
// the path minimising R_E against the one minimising R_P, under the risk alone (the thesis's
// comparison) and under L + lambda * R. A run is one batch of paths and grids from the run's seed.
//
// Fig. 3.7 plots the mean difference R_P(P_E) - R_P(P_P) against R_E: the summary bins the grids
// by the R_E of the path minimising R_E (log bins centred on powers of 10^(1/bins-per-decade), so
// one bin is centred on R_E = 0.1), finds where the mean first reaches 1e-6, and judges
//   "the average difference is below 1e-6" in the bin centred on R_E = 0.1 (the thesis's value),
//     3x3 grids, risk objective: the mean's 95 % interval (normal) must lie below 1e-6;
//   "3x3 grids show the greatest average difference" in the same bin: mean(3x3) minus the largest
//     mean of the other sizes, 95 % stratified percentile bootstrap (seed `bootstrap-seed`),
//     must lie above 0.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "riskplan/experiments/experiment_list.h"
#include "riskplan/experiments/planning_setup.h"
#include "riskplan/experiments/risk_paths.h"
#include "riskplan/framework/claim_statistics.h"

namespace riskplan::experiments {
namespace {

constexpr double kClaimExpected = 0.1;     // "R_E < 0.1" and "when R_E = 0.1" of ch. 3.3.2
constexpr double kClaimGap = 0.005;        // "|R_E - R_P| < 0.005"
constexpr double kClaimDifference = 1e-6;  // "less than 10^-6"
constexpr int kClaimGridSize = 3;          // "3x3 grids"

void RunRiskBounds(ExperimentContext& ctx) {
  const int max_edges = static_cast<int>(ctx.Int("max-edges"));
  const int paths_per_run = static_cast<int>(ctx.Int("paths"));
  const std::vector<double> grid_counts = ParseDoubleList("grids", ctx.String("grids"));
  const double level_min = ctx.Double("level-min"), level_max = ctx.Double("level-max");
  const double lambda = ctx.Double("lambda");
  const std::vector<double> sizes = ParseDoubleList("grid-sizes", ctx.String("grid-sizes"));
  if (max_edges < 1) throw ExperimentError("--max-edges must be >= 1");
  if (paths_per_run < 1) throw ExperimentError("--paths must be >= 1");
  for (double n : sizes) {
    if (!(n >= 2 && n <= 5) || n != std::floor(n)) {
      throw ExperimentError("--grid-sizes: each must be an integer in [2, 5]");
    }
  }
  if (grid_counts.size() != sizes.size()) {
    throw ExperimentError("--grids must give one count per --grid-sizes entry");
  }
  for (double c : grid_counts) {
    if (!(c >= 1 && c <= 1e6) || c != std::floor(c)) {
      throw ExperimentError("--grids: each count must be an integer in [1, 1000000]");
    }
  }
  if (!(lambda > 0.0) || !std::isfinite(lambda)) throw ExperimentError("--lambda must be > 0");
  if (!(level_min > 0.0 && level_min <= level_max && level_max <= 1.0)) {
    throw ExperimentError("--level-min and --level-max must satisfy 0 < min <= max <= 1");
  }
  if (ctx.Int("bootstrap-resamples") < 100) {
    throw ExperimentError("--bootstrap-resamples must be >= 100");
  }
  std::vector<std::vector<std::vector<int>>> grid_paths;
  for (double n : sizes) grid_paths.push_back(CornerToCornerSimplePaths(static_cast<int>(n)));
  Table& paths = ctx.table("paths", {{"path"},
                                     {"edges"},
                                     {"risk_scale"},
                                     {"expected_failures"},
                                     {"failure_probability"},
                                     {"lower_bound"},
                                     {"gap"},
                                     {"within_bounds"}});
  Table& grids = ctx.table("grids", {{"objective"},
                                     {"grid_size"},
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
    const double log_span = std::log(level_max / level_min);
    for (std::size_t s = 0; s < sizes.size(); ++s) {
      const int n = static_cast<int>(sizes[s]);
      std::vector<double> edge_risk(static_cast<std::size_t>(GridEdgeCount(n)));
      const int count = static_cast<int>(grid_counts[s]);
      for (int g = 0; g < count; ++g) {
        const double level = level_min * std::exp(log_span * unit(rng));
        for (double& r : edge_risk) r = level * unit(rng);
        for (GridObjective objective : {GridObjective::kRisk, GridObjective::kDistanceAndRisk}) {
          const ObjectiveComparison c =
              CompareObjectives(grid_paths[s], edge_risk, objective, lambda);
          AddRunRow(grids, run,
                    {Table::Cell(
                         std::string(objective == GridObjective::kRisk ? "risk" : "distance+risk")),
                     Table::Cell(n), Table::Cell(level), Table::Cell(g),
                     Table::Cell(static_cast<int>(grid_paths[s].size())),
                     Table::Cell(c.expected_path == c.probability_path ? 1 : 0),
                     Table::Cell(c.expected_path_re), Table::Cell(c.expected_path_rp),
                     Table::Cell(c.probability_path_rp), Table::Cell(c.probability_difference),
                     Table::Cell(c.objective_regret)});
        }
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    AddRunRow(timing, run,
              {Table::Cell(paths_per_run),
               Table::Cell(static_cast<std::int64_t>(
                   std::accumulate(grid_counts.begin(), grid_counts.end(), 0.0))),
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

// The risk-objective grids of one size, binned by the R_E of the path minimising R_E.
struct SizeCurve {
  int size = 0;
  std::vector<LogBin> bins;
  std::vector<double> differences;  // per grid, in the order the bins index
  std::vector<Interval> means;      // per bin
  int claim = -1;                   // index of the bin centred on R_E = 0.1, -1 if empty
  const LogBin* ClaimBin() const {
    return claim >= 0 ? &bins[static_cast<std::size_t>(claim)] : nullptr;
  }
  const Interval* ClaimMean() const {
    return claim >= 0 ? &means[static_cast<std::size_t>(claim)] : nullptr;
  }
};

SummaryOutput SummariseRiskBounds(const SummaryInput& input) {
  SummaryOutput out;
  const CsvTable& paths = input.tables.at("paths");
  const CsvTable& grids = input.tables.at("grids");
  const int per_decade = std::stoi(RecordedParameter(input, "bins-per-decade", "10"));
  const std::uint64_t boot_seed = std::stoull(RecordedParameter(input, "bootstrap-seed", "1"));
  const int resamples = std::stoi(RecordedParameter(input, "bootstrap-resamples", "2000"));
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
  std::vector<ClaimCheck> checks;
  {
    // An exact statement: the interval is the larger of the analytic supremum and the sampled
    // maximum, degenerate.
    const double worst = std::max(analytic, max_gap_low);
    ClaimCheck c =
        CheckClaim("|R_E - R_P| < 0.005 when R_E < 0.1 (ch. 3.3.2, eq. 3.26, fig. 3.6)",
                   {worst, worst, worst}, {-std::numeric_limits<double>::infinity(), kClaimGap},
                   static_cast<std::int64_t>(re.size()), "paths",
                   "exact: sup of R_E - (1 - exp(-R_E)) over R_E < 0.1 is " + Sci(analytic) +
                       "; sampled max " + Sci(max_gap_low) + " over " + std::to_string(low_risk) +
                       " paths with R_E < 0.1; " + std::to_string(inside) + "/" +
                       std::to_string(re.size()) + " paths inside the bounds (all must be)",
                   4);
    if (inside != static_cast<std::int64_t>(re.size())) c.verdict = Verdict::kDoesNotHold;
    checks.push_back(c);
  }
  // Fig. 3.7, binned by R_E.
  const std::vector<std::string> objective = grids.Strings("objective");
  const std::vector<double> size = grids.Numbers("grid_size");
  const std::vector<double> diff = grids.Numbers("probability_difference");
  const std::vector<double> same = grids.Numbers("same_path");
  const std::vector<double> chosen_re = grids.Numbers("expected_path_re");
  std::vector<int> sizes;
  for (double s : size) {
    if (std::find(sizes.begin(), sizes.end(), static_cast<int>(s)) == sizes.end())
      sizes.push_back(static_cast<int>(s));
  }
  std::sort(sizes.begin(), sizes.end());
  const int claim_bin_index =
      static_cast<int>(std::lround(std::log10(kClaimExpected) * per_decade));
  std::vector<SizeCurve> curves;
  std::vector<std::vector<std::string>> rows;
  for (int n : sizes) {
    SizeCurve curve;
    curve.size = n;
    std::vector<double> values;
    std::int64_t same_count = 0;
    for (std::size_t i = 0; i < size.size(); ++i) {
      if (objective[i] != "risk" || static_cast<int>(size[i]) != n) continue;
      values.push_back(chosen_re[i]);
      curve.differences.push_back(diff[i]);
      same_count += same[i] > 0.5 ? 1 : 0;
    }
    curve.bins = LogBins(values, per_decade);
    for (const LogBin& b : curve.bins) {
      std::vector<double> d;
      for (std::size_t m : b.members) d.push_back(curve.differences[m]);
      curve.means.push_back(MeanInterval(d));
    }
    for (std::size_t k = 0; k < curve.bins.size(); ++k) {
      if (curve.bins[k].index == claim_bin_index) curve.claim = static_cast<int>(k);
    }
    curves.push_back(std::move(curve));
    // Summary row per size: all grids, and the claim bin.
    const SizeCurve& c = curves.back();
    std::vector<double> xs, ys;
    for (std::size_t k = 0; k < c.bins.size(); ++k) {
      xs.push_back(c.bins[k].centre);
      ys.push_back(c.means[k].estimate);
    }
    const double crossing = FirstCrossing(xs, ys, kClaimDifference);
    std::string at_claim = "no grids";
    if (c.ClaimBin() != nullptr) {
      at_claim =
          SciInterval(*c.ClaimMean()) + " (" + std::to_string(c.ClaimBin()->members.size()) + ")";
    }
    rows.push_back(
        {std::to_string(n) + "x" + std::to_string(n), std::to_string(c.differences.size()),
         FormatInterval(
             ProportionInterval(same_count, static_cast<std::int64_t>(c.differences.size())), 3),
         SciInterval(MeanInterval(c.differences)), at_claim,
         std::isfinite(crossing) ? Sci(crossing) : "not within the sampled R_E"});
  }
  out.markdown +=
      "Random n x n grids, edge risks uniform in [0, level) with the level log-uniform in [" +
      RecordedParameter(input, "level-min", "?") + ", " +
      RecordedParameter(input, "level-max", "?") +
      "]; risk objective; difference = R_P(path minimising R_E) - R_P(path minimising R_P), "
      "binned by the R_E of the path minimising R_E (" +
      std::to_string(per_decade) +
      " log bins per decade, one centred on 0.1). Mean differences with 95 % intervals (normal); "
      "the crossing of 1e-6 interpolates the bin means in log R_E.\n\n";
  out.markdown += MarkdownTable({"grid", "grids", "same path [95 %]", "mean difference, all grids",
                                 "mean difference at R_E = 0.1 (grids)", "crosses 1e-6 at R_E"},
                                rows);
  // Per-bin table of the thesis's size.
  std::vector<std::vector<std::string>> bin_rows;
  const SizeCurve* claim_curve = nullptr;
  for (const SizeCurve& c : curves) {
    if (c.size == kClaimGridSize) claim_curve = &c;
  }
  if (claim_curve != nullptr) {
    for (std::size_t k = 0; k < claim_curve->bins.size(); ++k) {
      const LogBin& b = claim_curve->bins[k];
      bin_rows.push_back({Sci(b.centre), "[" + Sci(b.low) + ", " + Sci(b.high) + ")",
                          std::to_string(b.members.size()), SciInterval(claim_curve->means[k])});
    }
    out.markdown +=
        "\n3x3 grids by R_E (fig. 3.7):\n\n" +
        MarkdownTable({"R_E (bin centre)", "bin", "grids", "mean difference [95 %]"}, bin_rows);
  }
  // Claim: below 1e-6 at R_E = 0.1, 3x3.
  {
    Interval at{std::nan(""), std::nan(""), std::nan("")};
    std::int64_t n = 0;
    std::string where = "no 3x3 grids in the bin centred on R_E = 0.1";
    if (claim_curve != nullptr && claim_curve->ClaimBin() != nullptr) {
      const LogBin& b = *claim_curve->ClaimBin();
      at = *claim_curve->ClaimMean();
      n = static_cast<std::int64_t>(b.members.size());
      where = "3x3 grids whose R_E-minimising path has R_E in [" + Sci(b.low) + ", " + Sci(b.high) +
              ")";
    }
    ClaimCheck c = CheckClaim(
        "the average R_P difference of minimising R_E instead of R_P on random 3x3 grids is "
        "below 1e-6 at R_E = 0.1 (ch. 3.3.2, fig. 3.7)",
        at, {-std::numeric_limits<double>::infinity(), kClaimDifference}, n, "grids", "", 8);
    c.measured = SciInterval(at);
    c.test = "mean over " + where + ", 95 % interval (normal); holds when it lies below 1e-6";
    checks.push_back(c);
  }
  // Claim: 3x3 has the greatest average difference, at R_E = 0.1.
  {
    std::vector<std::vector<double>> groups;  // the claim size first
    std::vector<int> group_size_label;
    for (int pass = 0; pass < 2; ++pass) {
      for (const SizeCurve& c : curves) {
        if ((pass == 0) != (c.size == kClaimGridSize) || c.ClaimBin() == nullptr) continue;
        std::vector<double> d;
        for (std::size_t m : c.ClaimBin()->members) d.push_back(c.differences[m]);
        groups.push_back(std::move(d));
        group_size_label.push_back(c.size);
      }
    }
    Interval margin{std::nan(""), std::nan(""), std::nan("")};
    std::int64_t n = 0;
    std::string others;
    if (groups.size() >= 2 && group_size_label.front() == kClaimGridSize) {
      std::vector<std::size_t> group_sizes;
      for (const auto& g : groups) {
        group_sizes.push_back(g.size());
        n += static_cast<std::int64_t>(g.size());
      }
      margin = BootstrapInterval(
          group_sizes,
          [&](const GroupIndices& idx) {
            auto mean = [&](std::size_t g) {
              double s = 0.0;
              for (std::size_t i : idx[g]) s += groups[g][i];
              return s / static_cast<double>(idx[g].size());
            };
            double best_other = -std::numeric_limits<double>::infinity();
            for (std::size_t g = 1; g < idx.size(); ++g) best_other = std::max(best_other, mean(g));
            return mean(0) - best_other;
          },
          boot_seed, resamples);
      for (std::size_t g = 1; g < group_size_label.size(); ++g) {
        others += (g > 1 ? ", " : "") + std::to_string(group_size_label[g]) + "x" +
                  std::to_string(group_size_label[g]);
      }
    }
    ClaimCheck c = CheckClaim(
        "3x3 grids show the greatest average difference (ch. 3.3.2, fig. 3.7), at R_E = 0.1",
        margin, {0.0, std::numeric_limits<double>::infinity()}, n, "grids", "", 8);
    c.measured = SciInterval(margin);
    c.test = "mean difference of 3x3 minus the largest mean of " +
             (others.empty() ? std::string("no other size") : others) +
             " in the bin centred on R_E = 0.1; 95 % stratified percentile bootstrap, " +
             std::to_string(resamples) + " resamples, seed " + std::to_string(boot_seed) +
             "; holds when it lies above 0";
    checks.push_back(c);
  }
  for (const ClaimCheck& c : checks) out.claims.push_back(AsClaim(c));
  double crossing = std::nan("");
  if (claim_curve != nullptr) {
    std::vector<double> xs, ys;
    for (std::size_t k = 0; k < claim_curve->bins.size(); ++k) {
      xs.push_back(claim_curve->bins[k].centre);
      ys.push_back(claim_curve->means[k].estimate);
    }
    crossing = FirstCrossing(xs, ys, kClaimDifference);
  }
  const std::string plot = "risk_bounds.png";
  if (RunPlotScript("risk_bounds.py",
                    {"--paths", paths.path, "--grids", grids.path, "--bins-per-decade",
                     std::to_string(per_decade), "--crossing", Table::Cell(crossing), "--out",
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
      "thesis fig. 3.6/3.7: bounds of R_P for a given R_E; R_P vs R_E minimisation on random "
      "grids by R_E";
  e.default_runs = 100;
  e.quick_runs = 2;
  using T = ParameterSpec::Type;
  e.parameters = {
      {"paths", T::kInt, "100", "random paths per run"},
      {"max-edges", T::kInt, "50", "edges of a random path: uniform in [1, max-edges]"},
      {"grids", T::kString, "2000,4000,2000,200",
       "random grids per run, one count per grid size (5x5 grids cost about 5 ms each)"},
      {"grid-sizes", T::kString, "2,3,4,5", "vertices per side of the grids, each 2..5"},
      {"level-min", T::kDouble, "0.01", "edge risks uniform in [0, level), level log-uniform"},
      {"level-max", T::kDouble, "0.5", "... in [level-min, level-max]"},
      {"lambda", T::kDouble, "20", "cost of a failure in edge lengths, for L + lambda * R"},
      {"bins-per-decade", T::kInt, "10", "log bins of R_E per factor of 10 (summary)"},
      {"bootstrap-seed", T::kInt, "1", "seed of the summary's bootstrap intervals"},
      {"bootstrap-resamples", T::kInt, "2000", "resamples of the summary's bootstrap"},
  };
  e.run = RunRiskBounds;
  e.summarise = SummariseRiskBounds;
  return e;
}

}  // namespace riskplan::experiments
