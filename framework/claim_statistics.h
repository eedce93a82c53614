// Statistics behind the claim verdicts of the planner-only thesis experiments (`risk-bounds`,
// `altitude`, `heuristics`, `bidirectional`): intervals for rank and trend tests, the percentile
// bootstrap, binning by a measured value, and the knee rule of an alpha sweep. The verdict itself
// is verdict.h's rule (the 95 % interval inside the range the thesis's words name).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "riskplan/framework/experiment.h"
#include "riskplan/framework/verdict.h"

namespace riskplan::experiments {

// A ClaimCheck as a row of the summary's claims table: the measured figure carries the sample
// and the test, the verdict is VerdictName().
Claim AsClaim(const ClaimCheck& check);

// Spearman's rho with a 95 % interval from Fisher's z = atanh(rho) with the standard error
// sqrt((1 + rho^2 / 2) / (n - 3)) of Bonett & Wright (2000), which holds for rank correlations.
// NaN interval with fewer than 4 points or a constant series; rho = +-1 gives [rho, rho].
Interval SpearmanInterval(const std::vector<double>& x, const std::vector<double>& y);

// Stratified percentile bootstrap (95 %) of a statistic of independent groups: `statistic`
// gets, per group, the indices of its members (0..group_sizes[g]-1). The estimate is the
// statistic of the whole sample; each of `resamples` resamples draws every group's indices with
// replacement within the group (std::mt19937_64 seeded with `seed`, groups in order), and the
// interval is the nearest-rank 2.5 % and 97.5 % quantiles of the resampled statistics.
// Resamples giving a non-finite value are dropped; an empty group gives a NaN interval.
using GroupIndices = std::vector<std::vector<std::size_t>>;
Interval BootstrapInterval(const std::vector<std::size_t>& group_sizes,
                           const std::function<double(const GroupIndices&)>& statistic,
                           std::uint64_t seed, int resamples);

// Bins of a measured value on a log scale, `bins_per_decade` bins per factor of 10, centred on
// the powers 10^(k / bins_per_decade) (so 0.1 is always a centre): bin k covers
// [10^((k - 1/2) / bins_per_decade), 10^((k + 1/2) / bins_per_decade)). Values <= 0 get no bin.
// Bins are returned in ascending order, only those with members.
struct LogBin {
  int index = 0;
  double low = 0.0, high = 0.0, centre = 0.0;  // centre: the geometric centre 10^(k/per)
  std::vector<std::size_t> members;            // indices into the binned values
};
std::vector<LogBin> LogBins(const std::vector<double>& values, int bins_per_decade);

// Where a curve (x_i, y_i), x ascending, first crosses `level` from below: linear interpolation
// in log x between the last point below and the first point at or above it. NaN if it never
// crosses; x of the first point if that one is already at or above.
double FirstCrossing(const std::vector<double>& x, const std::vector<double>& y, double level);

// The knee rule of an alpha sweep (fig. 6.8/6.9): points (expansions_i, cost_i) in alpha order,
// both axes normalised to [0, 1] by their range over the sweep, the point closest to the origin
// (the thesis: "choose alpha such that we are closest to the origin"). It is interior when it is
// neither the first nor the last point and the sweep goes on far enough beyond it for the curve
// to have flattened: the last point's expansions and cost each lie within `flat_tolerance`
// (relative) of the point before it, so that more alphas would not move the normalisation (the
// ranges) and with it the knee. Index -1 with fewer than 3 points.
struct SweepKnee {
  int index = -1;
  double distance = 0.0;  // normalised distance to the origin
  bool interior = false;
  bool flattened = false;  // the last two points within flat_tolerance
};
SweepKnee OriginKnee(const std::vector<double>& expansions, const std::vector<double>& cost,
                     double flat_tolerance);

// Spearman's rank correlation (average ranks for ties); NaN with fewer than 2 points or a
// constant series.
double SpearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y);

// The knee of a curve (x_i, y_i), i in order: both axes normalised to [0, 1] by their range, the
// point farthest from the chord between the first and the last point. Returns its index and
// distance; index -1 with fewer than 3 points.
struct Knee {
  int index = -1;
  double distance = 0.0;
};
Knee ChordKnee(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace riskplan::experiments
