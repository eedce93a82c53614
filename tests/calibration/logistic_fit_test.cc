// Model "logistic" (calibration/internal/logistic_fit.h) against known truth: closed-form
// estimate and standard error of a one-row problem, the one-sided profile limit of a crash-free
// band, recovery of synthetic logistic parameters with nominal coverage, and AIC choosing the
// generating model (logistic vs the hazard models) on data drawn from each.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/calibration/risk_fit.h"
#include "riskplan/calibration/risk_params_io.h"
#include "riskplan/calibration/synthetic.h"

namespace riskplan::calibration {
namespace {

AggregatedRow UnknownRow(int band, std::int64_t survived, std::int64_t crashed) {
  AggregatedRow r;
  r.unknown = true;
  r.band = band;
  r.survived = survived;
  r.crashed = crashed;
  return r;
}

FitOptions Logistic(std::vector<double> bands) {
  FitOptions o;
  o.model = RiskFitModel::kLogistic;
  o.band_min_altitude_in_meters = std::move(bands);
  return o;
}

// One row of n traversals with y crashes: the MLE of its intercept is logit(y / n), and the
// Fisher information is n p (1 - p), so SE = 1 / sqrt(n p (1 - p)). The slopes and the known
// intercept have no exposure and are reported so.
TEST(LogisticFit, OneRowEstimateAndStandardErrorMatchClosedForm) {
  const FitSummary fit =
      FitRiskModel(std::vector<AggregatedRow>{UnknownRow(0, 970, 30)}, Logistic({0.0}));
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const ParameterEstimate* b = fit.Find("band_intercept[0]");
  ASSERT_NE(b, nullptr);
  const double p = 0.03;
  EXPECT_EQ(b->status, ParameterStatus::kEstimated);
  EXPECT_NEAR(b->estimate, std::log(p / (1.0 - p)), 1e-6);
  EXPECT_NEAR(b->standard_error, 1.0 / std::sqrt(1000.0 * p * (1.0 - p)), 1e-6);
  EXPECT_NEAR(b->upper_95, b->estimate + kNormalQuantile975 * b->standard_error, 1e-9);
  // The saturated binomial likelihood, the same as the hazard model's on this row.
  EXPECT_NEAR(fit.log_likelihood, 970.0 * std::log(1.0 - p) + 30.0 * std::log(p), 1e-6);
  EXPECT_NEAR(fit.aic, 2.0 - 2.0 * fit.log_likelihood, 1e-9);
  for (const char* name : {"known_intercept", "occupancy_slope", "neighbour_slope"}) {
    EXPECT_EQ(fit.Find(name)->status, ParameterStatus::kNotIdentifiable) << name;
  }
  EXPECT_NEAR(PredictedCrashProbability(fit, UnknownRow(0, 1, 0)), p, 1e-7);
  // The planner cannot use it.
  RiskModelOptions out;
  std::string error;
  EXPECT_FALSE(ToRiskModelOptions(fit, RiskModelOptions{}, &out, nullptr, &error));
  EXPECT_NE(error.find("no planner form"), std::string::npos) << error;
}

// A band flown n times without a crash: its intercept runs to the lower bound, and its NLL is
// n log(1 + e^u), independent of the other band, so the profile limit solves
// 2 n log(1 + e^u) = chi2_1(0.95): u = log(exp(1.9207 / n) - 1).
TEST(LogisticFit, CrashFreeBandIsAtBoundWithOneSidedProfileLimit) {
  const std::vector<AggregatedRow> rows{UnknownRow(0, 950, 50), UnknownRow(1, 2000, 0)};
  const FitSummary fit = FitRiskModel(rows, Logistic({0.0, 10.0}));
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const ParameterEstimate* b = fit.Find("band_intercept[1]");
  EXPECT_EQ(b->status, ParameterStatus::kAtBound) << fit.FullReport();
  EXPECT_EQ(b->interval_method, "profile-likelihood");
  EXPECT_NEAR(b->lower_95, -fit.options.max_logistic_intercept, 1e-3);
  EXPECT_NEAR(b->upper_95, std::log(std::expm1(0.5 * kChiSquare1Quantile95 / 2000.0)), 1e-6);
  EXPECT_TRUE(std::isnan(b->standard_error));
  EXPECT_EQ(fit.Find("band_intercept[0]")->status, ParameterStatus::kEstimated);
  EXPECT_EQ(fit.num_fitted_parameters, 2);
}

TEST(LogisticFit, NoCrashesGivesNoEstimate) {
  const FitSummary fit =
      FitRiskModel(std::vector<AggregatedRow>{UnknownRow(0, 500, 0)}, Logistic({0.0}));
  EXPECT_EQ(fit.status, FitStatus::kNoCrashes);
  EXPECT_FALSE(fit.HasEstimate());
}

// A fit stopped by its iteration limit has no estimate, and nothing is written from it.
TEST(LogisticFit, IterationLimitGivesNoConvergenceAndNothingWritten) {
  SyntheticOptions so;
  so.num_flights = 300;
  FitOptions o = Logistic(LogisticTruth{}.band_min_altitude_in_meters);
  o.max_num_iterations = 1;
  const FitSummary fit = FitRiskModel(GenerateSyntheticFlights(LogisticTruth{}, so), o);
  EXPECT_EQ(fit.status, FitStatus::kNoConvergence) << fit.FullReport();
  EXPECT_NE(fit.message.find("max_num_iterations"), std::string::npos) << fit.message;
  EXPECT_FALSE(fit.HasEstimate());
  const std::string path = ::testing::TempDir() + "/logistic_no_convergence.yaml";
  std::remove(path.c_str());
  std::string error;
  EXPECT_FALSE(WriteRiskParams(path, fit, RiskModelOptions{}, {}, &error));
  EXPECT_FALSE(std::ifstream(path).good());
}

// 100 seeds of 1000 flights from the logistic truth: each 95% interval covers the truth in 88-99
// fits, and the mean estimate is within one mean standard error of it.
TEST(LogisticFit, SyntheticRecoveryCoversTruthAtNominalRate) {
  const LogisticTruth truth;
  const std::vector<double> true_values{truth.known_intercept, truth.occupancy_slope,
                                        truth.neighbour_slope, truth.band_intercept[0],
                                        truth.band_intercept[1]};
  const FitOptions o = Logistic(truth.band_min_altitude_in_meters);
  constexpr int kSeeds = 100;
  const std::size_t k = true_values.size();
  std::vector<int> covered(k, 0);
  std::vector<double> sum(k, 0.0), sum_sq(k, 0.0), sum_se(k, 0.0);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SyntheticOptions so;
    so.seed = static_cast<std::uint64_t>(seed);
    so.num_flights = 1000;
    const FitSummary fit = FitRiskModel(GenerateSyntheticFlights(truth, so), o);
    ASSERT_EQ(fit.status, FitStatus::kConverged) << "seed " << seed << ": " << fit.FullReport();
    ASSERT_EQ(fit.parameters.size(), k);
    for (std::size_t p = 0; p < k; ++p) {
      const ParameterEstimate& e = fit.parameters[p];
      ASSERT_EQ(e.status, ParameterStatus::kEstimated) << "seed " << seed << ": " << e.name;
      if (e.lower_95 <= true_values[p] && true_values[p] <= e.upper_95) ++covered[p];
      sum[p] += e.estimate;
      sum_sq[p] += e.estimate * e.estimate;
      sum_se[p] += e.standard_error;
    }
  }
  for (std::size_t p = 0; p < k; ++p) {
    const double mean = sum[p] / kSeeds;
    const double sd = std::sqrt(std::max(0.0, sum_sq[p] / kSeeds - mean * mean));
    const double mean_se = sum_se[p] / kSeeds;
    std::printf(
        "logistic parameter %zu: truth %.4f  mean %.4f  sd %.4f  mean SE %.4f  covered %d\n", p,
        true_values[p], mean, sd, mean_se, covered[p]);
    SCOPED_TRACE("parameter " + std::to_string(p));
    EXPECT_GE(covered[p], 88);
    EXPECT_LE(covered[p], 99);
    EXPECT_LT(std::abs(mean - true_values[p]), mean_se);
    EXPECT_NEAR(mean_se / sd, 1.0, 0.25);
  }
}

// AIC picks the generating model in most seeds: on logistic data the logistic model beats both
// hazard models; on data from the default hazard model one of the hazard models beats logistic.
TEST(LogisticFit, AicPicksTheGeneratingModelInMostSeeds) {
  constexpr int kSeeds = 20;
  int logistic_wins_on_logistic = 0, hazard_wins_on_hazard = 0;
  const LogisticTruth logistic_truth;
  SyntheticTruth hazard_truth;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SyntheticOptions so;
    so.seed = static_cast<std::uint64_t>(1000 + seed);
    so.num_flights = 1000;
    auto aic = [&](const std::vector<TraversalRecord>& records, RiskFitModel model) {
      FitOptions o;
      o.model = model;
      o.compute_uncertainty = false;
      const FitSummary fit = FitRiskModel(records, o);
      EXPECT_TRUE(fit.HasEstimate()) << fit.FullReport();
      return fit.aic;
    };
    const std::vector<TraversalRecord> from_logistic = GenerateSyntheticFlights(logistic_truth, so);
    const double l = aic(from_logistic, RiskFitModel::kLogistic);
    if (l < aic(from_logistic, RiskFitModel::kDefault) &&
        l < aic(from_logistic, RiskFitModel::kScaled)) {
      ++logistic_wins_on_logistic;
    }
    const std::vector<TraversalRecord> from_hazard = GenerateSyntheticFlights(hazard_truth, so);
    const double h =
        std::min(aic(from_hazard, RiskFitModel::kDefault), aic(from_hazard, RiskFitModel::kScaled));
    if (h < aic(from_hazard, RiskFitModel::kLogistic)) ++hazard_wins_on_hazard;
  }
  std::printf("AIC: logistic wins on logistic data %d/%d, hazard wins on hazard data %d/%d\n",
              logistic_wins_on_logistic, kSeeds, hazard_wins_on_hazard, kSeeds);
  EXPECT_GE(logistic_wins_on_logistic, 16);
  EXPECT_GE(hazard_wins_on_hazard, 16);
}

}  // namespace
}  // namespace riskplan::calibration
