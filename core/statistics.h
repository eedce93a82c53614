// The summary statistics every report uses, one definition each.
//
// Percentile is the nearest-rank percentile: the smallest value with at least a fraction p of
// the values at or below it (Hyndman and Fan's definition 1). It is always an observed value --
// a p95 latency is a latency that some replan really took -- and it needs no interpolation rule.
// Median is the usual one: the middle value, or the mean of the two middle values.
// Both ignore non-finite values and return NaN when no finite value is left.
#pragma once

#include <vector>

namespace riskplan {

double Percentile(std::vector<double> values, double p);  // p in [0, 1], clamped
double Median(std::vector<double> values);

}  // namespace riskplan
