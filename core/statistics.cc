#include "riskplan/core/statistics.h"

#include <algorithm>
#include <cmath>

namespace riskplan {
namespace {

std::vector<double> SortedFinite(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  std::sort(values.begin(), values.end());
  return values;
}

}  // namespace

double Percentile(std::vector<double> values, double p) {
  values = SortedFinite(std::move(values));
  if (values.empty()) return std::nan("");
  const double rank = std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size()));
  const std::size_t index = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return values[std::min(index, values.size() - 1)];
}

double Median(std::vector<double> values) {
  values = SortedFinite(std::move(values));
  if (values.empty()) return std::nan("");
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace riskplan
