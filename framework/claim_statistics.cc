#include "riskplan/framework/claim_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace riskplan::experiments {

namespace {
std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = average;
    i = j + 1;
  }
  return rank;
}
}  // namespace

double SpearmanCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.size() != y.size() || x.size() < 2) return nan;
  const std::vector<double> rx = Ranks(x), ry = Ranks(y);
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / n;
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  if (sxx == 0.0 || syy == 0.0) return nan;
  return sxy / std::sqrt(sxx * syy);
}

Knee ChordKnee(const std::vector<double>& x, const std::vector<double>& y) {
  Knee knee;
  if (x.size() != y.size() || x.size() < 3) return knee;
  // Plain locals, not structured bindings: clang 14 (the fuzz build) cannot capture those.
  const auto x_range = std::minmax_element(x.begin(), x.end());
  const auto y_range = std::minmax_element(y.begin(), y.end());
  const double xmin = *x_range.first, xmax = *x_range.second;
  const double ymin = *y_range.first, ymax = *y_range.second;
  const double xr = xmax - xmin > 0.0 ? xmax - xmin : 1.0;
  const double yr = ymax - ymin > 0.0 ? ymax - ymin : 1.0;
  auto nx = [&](std::size_t i) { return (x[i] - xmin) / xr; };
  auto ny = [&](std::size_t i) { return (y[i] - ymin) / yr; };
  const std::size_t last = x.size() - 1;
  const double cx = nx(last) - nx(0), cy = ny(last) - ny(0);
  const double length = std::hypot(cx, cy);
  for (std::size_t i = 1; i < last; ++i) {
    const double px = nx(i) - nx(0), py = ny(i) - ny(0);
    const double d = length > 0.0 ? std::abs(cx * py - cy * px) / length : std::hypot(px, py);
    if (d > knee.distance) {
      knee.distance = d;
      knee.index = static_cast<int>(i);
    }
  }
  return knee;
}

Claim AsClaim(const ClaimCheck& check) {
  return {check.claim, check.measured, VerdictName(check.verdict), check.Sample(), check.test};
}

Interval SpearmanInterval(const std::vector<double>& x, const std::vector<double>& y) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rho = SpearmanCorrelation(x, y);
  if (!std::isfinite(rho) || x.size() < 4) return {rho, nan, nan};
  if (std::abs(rho) >= 1.0) return {rho, rho, rho};
  const double n = static_cast<double>(x.size());
  const double se = std::sqrt((1.0 + rho * rho / 2.0) / (n - 3.0));
  const double z = std::atanh(rho);
  return {rho, std::tanh(z - 1.959964 * se), std::tanh(z + 1.959964 * se)};
}

Interval BootstrapInterval(const std::vector<std::size_t>& group_sizes,
                           const std::function<double(const GroupIndices&)>& statistic,
                           std::uint64_t seed, int resamples) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GroupIndices all(group_sizes.size());
  for (std::size_t g = 0; g < group_sizes.size(); ++g) {
    if (group_sizes[g] == 0) return {nan, nan, nan};
    for (std::size_t i = 0; i < group_sizes[g]; ++i) all[g].push_back(i);
  }
  Interval out{statistic(all), nan, nan};
  if (resamples < 2) return out;
  std::mt19937_64 rng(seed);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(resamples));
  GroupIndices sample = all;
  for (int b = 0; b < resamples; ++b) {
    for (std::size_t g = 0; g < group_sizes.size(); ++g) {
      std::uniform_int_distribution<std::size_t> pick(0, group_sizes[g] - 1);
      for (std::size_t& i : sample[g]) i = pick(rng);
    }
    const double v = statistic(sample);
    if (std::isfinite(v)) values.push_back(v);
  }
  if (values.size() < 2) return out;
  std::sort(values.begin(), values.end());
  auto quantile = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::min(values.size() - 1, k > 0 ? k - 1 : 0)];
  };
  out.low = quantile(0.025);
  out.high = quantile(0.975);
  return out;
}

std::vector<LogBin> LogBins(const std::vector<double>& values, int bins_per_decade) {
  std::vector<LogBin> bins;
  if (bins_per_decade < 1) return bins;
  const double per = static_cast<double>(bins_per_decade);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] > 0.0) || !std::isfinite(values[i])) continue;
    const int k = static_cast<int>(std::floor(std::log10(values[i]) * per + 0.5));
    auto it = std::find_if(bins.begin(), bins.end(), [k](const LogBin& b) { return b.index == k; });
    if (it == bins.end()) {
      LogBin b;
      b.index = k;
      b.low = std::pow(10.0, (k - 0.5) / per);
      b.high = std::pow(10.0, (k + 0.5) / per);
      b.centre = std::pow(10.0, k / per);
      bins.push_back(b);
      it = bins.end() - 1;
    }
    it->members.push_back(i);
  }
  std::sort(bins.begin(), bins.end(),
            [](const LogBin& a, const LogBin& b) { return a.index < b.index; });
  return bins;
}

double FirstCrossing(const std::vector<double>& x, const std::vector<double>& y, double level) {
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(y[i] >= level)) continue;
    if (i == 0) return x[0];
    const double y0 = y[i - 1], y1 = y[i];
    const double t = y1 > y0 ? (level - y0) / (y1 - y0) : 1.0;
    return std::exp(std::log(x[i - 1]) + t * (std::log(x[i]) - std::log(x[i - 1])));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

SweepKnee OriginKnee(const std::vector<double>& expansions, const std::vector<double>& cost,
                     double flat_tolerance) {
  SweepKnee knee;
  const std::size_t n = expansions.size();
  if (n != cost.size() || n < 3) return knee;
  const auto [xmin, xmax] = std::minmax_element(expansions.begin(), expansions.end());
  const auto [ymin, ymax] = std::minmax_element(cost.begin(), cost.end());
  const double xr = *xmax - *xmin > 0.0 ? *xmax - *xmin : 1.0;
  const double yr = *ymax - *ymin > 0.0 ? *ymax - *ymin : 1.0;
  knee.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::hypot((expansions[i] - *xmin) / xr, (cost[i] - *ymin) / yr);
    if (d < knee.distance) {
      knee.distance = d;
      knee.index = static_cast<int>(i);
    }
  }
  auto close = [flat_tolerance](double a, double b) {
    return std::abs(a - b) <= flat_tolerance * std::max(std::abs(a), std::abs(b));
  };
  knee.flattened = close(expansions[n - 1], expansions[n - 2]) && close(cost[n - 1], cost[n - 2]);
  knee.interior = knee.index > 0 && knee.index < static_cast<int>(n) - 1 && knee.flattened;
  return knee;
}

}  // namespace riskplan::experiments
