// The calibration fit on 10^5 and 10^6 synthetic records (calibration/synthetic.h, seeded):
// aggregation into rows, then the Ceres fit with standard errors (and profiles, if any parameter
// sits at its bound). Counters: records, aggregated rows, solver iterations. The third argument is
// the model: 0 default, 2 logistic (calibration/internal/logistic_fit.h).
//
//   build-calib/bin/calibration_fit_benchmark --benchmark_counters_tabular=true
//
// "continuous" draws the known occupancies from 1000 distinct values, so aggregation compresses
// far less (rows in the thousands) — closer to a fit on raw, unquantised logs.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/calibration/risk_fit.h"
#include "riskplan/calibration/synthetic.h"

namespace {

using riskplan::calibration::AggregatedRow;
using riskplan::calibration::AggregateRecords;
using riskplan::calibration::FitOptions;
using riskplan::calibration::FitRiskModel;
using riskplan::calibration::FitSummary;
using riskplan::calibration::GenerateSyntheticFlights;
using riskplan::calibration::SyntheticOptions;
using riskplan::calibration::SyntheticTruth;
using riskplan::calibration::TraversalRecord;

std::vector<TraversalRecord> Records(std::int64_t n, bool continuous) {
  SyntheticTruth truth;
  truth.band_min_altitude_in_meters = {0.0, 10.0, 20.0};
  truth.height_prior = {0.02, 0.008, 0.004};
  SyntheticOptions so;
  so.seed = 42;
  so.cells_per_flight = 60;
  if (continuous) {
    so.known_occupancies.clear();
    for (int i = 0; i < 1000; ++i) so.known_occupancies.push_back(0.001 + 0.019 * i / 999.0);
  }
  // Mean flight length is below cells_per_flight (crashes end flights): draw until n records.
  std::vector<TraversalRecord> out;
  while (static_cast<std::int64_t>(out.size()) < n) {
    so.num_flights = static_cast<int>((n - static_cast<std::int64_t>(out.size())) / 30 + 1);
    std::vector<TraversalRecord> more = GenerateSyntheticFlights(truth, so);
    for (TraversalRecord& r : more) r.flight += static_cast<std::int64_t>(so.seed) << 32;
    out.insert(out.end(), more.begin(), more.end());
    ++so.seed;
  }
  out.resize(static_cast<std::size_t>(n));
  return out;
}

void BM_Fit(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const bool continuous = state.range(1) != 0;
  const std::vector<TraversalRecord> records = Records(n, continuous);
  FitOptions options;
  options.model = state.range(2) == 2 ? riskplan::calibration::RiskFitModel::kLogistic
                                      : riskplan::calibration::RiskFitModel::kDefault;
  options.band_min_altitude_in_meters = {0.0, 10.0, 20.0};
  FitSummary fit;
  for (auto _ : state) {
    fit = FitRiskModel(records, options);
    benchmark::DoNotOptimize(fit.log_likelihood);
  }
  if (!fit.HasEstimate()) state.SkipWithError(fit.message.c_str());
  state.counters["records"] = static_cast<double>(n);
  state.counters["rows"] = static_cast<double>(fit.rows);
  state.counters["iterations"] = fit.solver_iterations;
  state.counters["records/s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(std::string(continuous ? "continuous occupancy" : "quantised occupancy") +
                 (state.range(2) == 2 ? ", logistic" : ", default"));
}
BENCHMARK(BM_Fit)
    ->ArgsProduct({{100000, 1000000}, {0, 1}, {0, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_Aggregate(benchmark::State& state) {
  const std::vector<TraversalRecord> records = Records(state.range(0), state.range(1) != 0);
  std::vector<AggregatedRow> rows;
  for (auto _ : state) {
    AggregateRecords(records, {0.0, 10.0, 20.0}, &rows, nullptr);
    benchmark::DoNotOptimize(rows.data());
  }
  state.counters["rows"] = static_cast<double>(rows.size());
}
BENCHMARK(BM_Aggregate)
    ->ArgsProduct({{1000000}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
