// The calibration fit against known truth: closed-form estimates and standard errors of one-row
// problems, the profile-likelihood limit of a band without crashes, and recovery of synthetic
// parameters with nominal coverage of the 95% intervals.
#include "riskplan/calibration/risk_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "riskplan/calibration/records.h"
#include "riskplan/calibration/synthetic.h"

namespace riskplan::calibration {
namespace {

FitOptions OneBand() {
  FitOptions o;
  o.band_min_altitude_in_meters = {0.0};
  return o;
}

AggregatedRow UnknownRow(int band, std::int64_t survived, std::int64_t crashed) {
  AggregatedRow r;
  r.unknown = true;
  r.band = band;
  r.survived = survived;
  r.crashed = crashed;
  return r;
}

// One unknown row of n traversals with y crashes: the MLE is h = y / n, i.e.
// p = -log(1 - y / n), and the Fisher information of p is n (1 - h) / h
// (h' = exp(-p) = 1 - h, I = n h'^2 / (h (1 - h))), so SE = sqrt(h / (n (1 - h))).
TEST(RiskFit, OneRowEstimateAndStandardErrorMatchClosedForm) {
  const std::vector<AggregatedRow> rows{UnknownRow(0, 970, 30)};
  const FitSummary fit = FitRiskModel(rows, OneBand());
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const ParameterEstimate* p = fit.Find("height_prior[0]");
  ASSERT_NE(p, nullptr);
  const double h = 30.0 / 1000.0;
  EXPECT_EQ(p->status, ParameterStatus::kEstimated);
  EXPECT_NEAR(p->estimate, -std::log(1.0 - h), 1e-7);
  EXPECT_NEAR(p->standard_error, std::sqrt(h / (1000.0 * (1.0 - h))), 1e-6);
  EXPECT_EQ(p->interval_method, "wald-pearson");
  EXPECT_NEAR(p->lower_95, p->estimate - kNormalQuantile975 * p->standard_error, 1e-9);
  // log L = n_s log(1 - h) + n_c log h at the MLE.
  EXPECT_NEAR(fit.log_likelihood, 970.0 * std::log(1.0 - h) + 30.0 * std::log(h), 1e-6);
  EXPECT_NEAR(fit.aic, 2.0 * 1 - 2.0 * fit.log_likelihood, 1e-9);
  // No neighbourhood exposure: p_n is not identifiable, and reported so.
  EXPECT_EQ(fit.Find("neighbour_risk")->status, ParameterStatus::kNotIdentifiable);
}

// A band flown blind n times without a crash, next to one with crashes: its MLE is at the bound
// 0 and its NLL is n p, independent of the other band, so the profile limit solves
// 2 n u = chi2_1(0.95): u = 1.9207 / n.
TEST(RiskFit, BandWithoutCrashesIsAtBoundWithProfileUpperLimit) {
  FitOptions o;
  o.band_min_altitude_in_meters = {0.0, 10.0};
  const std::vector<AggregatedRow> rows{UnknownRow(0, 950, 50), UnknownRow(1, 2000, 0)};
  const FitSummary fit = FitRiskModel(rows, o);
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const ParameterEstimate* p = fit.Find("height_prior[1]");
  EXPECT_EQ(p->status, ParameterStatus::kAtBound) << fit.FullReport();
  EXPECT_EQ(p->estimate, 0.0);
  EXPECT_EQ(p->interval_method, "profile-likelihood");
  EXPECT_EQ(p->lower_95, 0.0);
  EXPECT_NEAR(p->upper_95, 0.5 * kChiSquare1Quantile95 / 2000.0, 1e-7);
  EXPECT_TRUE(std::isnan(p->standard_error));
  EXPECT_EQ(fit.Find("height_prior[0]")->status, ParameterStatus::kEstimated);
  EXPECT_EQ(fit.num_fitted_parameters, 2);
}

TEST(RiskFit, BandNeverFlownIsNotIdentifiableAndNotSet) {
  SyntheticTruth truth;
  truth.band_min_altitude_in_meters = {0.0, 10.0, 20.0};
  truth.height_prior = {0.02, 0.01, 0.005};
  SyntheticOptions so;
  so.seed = 7;
  so.band_weights = {1.0, 1.0, 0.0};  // band 2 never flown
  FitOptions o;
  o.band_min_altitude_in_meters = truth.band_min_altitude_in_meters;
  const FitSummary fit = FitRiskModel(GenerateSyntheticFlights(truth, so), o);
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const ParameterEstimate* p = fit.Find("height_prior[2]");
  EXPECT_EQ(p->status, ParameterStatus::kNotIdentifiable);
  EXPECT_TRUE(std::isnan(p->estimate));
  EXPECT_FALSE(p->note.empty());
  // Converting to planner options keeps the fallback's value and says so.
  RiskModelOptions fallback;
  fallback.height_prior = HeightPrior::ThesisFigure51();
  RiskModelOptions out;
  std::vector<std::string> notes;
  std::string error;
  ASSERT_TRUE(ToRiskModelOptions(fit, fallback, &out, &notes, &error)) << error;
  EXPECT_EQ(out.height_prior.probability[2], 0.2);  // thesis prior from 10 m
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.back().find("height_prior[2] not identifiable"), std::string::npos);
}

TEST(RiskFit, NoCrashesGivesNoEstimate) {
  const FitSummary fit = FitRiskModel({UnknownRow(0, 5000, 0)}, OneBand());
  EXPECT_EQ(fit.status, FitStatus::kNoCrashes);
  EXPECT_FALSE(fit.HasEstimate());
  EXPECT_NE(fit.message.find("no crash"), std::string::npos);
  EXPECT_TRUE(std::isnan(fit.Find("height_prior[0]")->estimate));
  RiskModelOptions out;
  std::string error;
  EXPECT_FALSE(ToRiskModelOptions(fit, RiskModelOptions{}, &out, nullptr, &error));
}

TEST(RiskFit, EmptyRecordsGiveNoEstimate) {
  const FitSummary fit = FitRiskModel(std::vector<TraversalRecord>{}, FitOptions{});
  EXPECT_EQ(fit.status, FitStatus::kNoRecords);
  EXPECT_FALSE(fit.HasEstimate());
  EXPECT_FALSE(fit.message.empty());
}

TEST(RiskFit, NanFeatureIsRejectedNamingTheRecord) {
  std::vector<TraversalRecord> records(3);
  records[1].neighbourhood = std::numeric_limits<double>::quiet_NaN();
  records[2].crashed = true;
  const FitSummary fit = FitRiskModel(records, FitOptions{});
  EXPECT_EQ(fit.status, FitStatus::kInvalidRecords);
  EXPECT_NE(fit.message.find("record 1"), std::string::npos) << fit.message;
  EXPECT_NE(fit.message.find("neighbourhood"), std::string::npos) << fit.message;
}

TEST(RiskFit, IterationLimitGivesNoConvergenceAndNoEstimate) {
  SyntheticOptions so;
  so.seed = 3;
  FitOptions o;
  o.max_num_iterations = 1;
  const FitSummary fit = FitRiskModel(GenerateSyntheticFlights(SyntheticTruth{}, so), o);
  EXPECT_EQ(fit.status, FitStatus::kNoConvergence) << fit.FullReport();
  EXPECT_FALSE(fit.HasEstimate());
  EXPECT_NE(fit.message.find("max_num_iterations"), std::string::npos);
  EXPECT_TRUE(std::isnan(fit.Find("neighbour_risk")->estimate));
}

TEST(RiskFit, InvalidOptionsNameTheField) {
  FitOptions o;
  o.band_min_altitude_in_meters = {0.0, 10.0, 5.0};
  const FitSummary fit = FitRiskModel({UnknownRow(0, 10, 1)}, o);
  EXPECT_EQ(fit.status, FitStatus::kInvalidOptions);
  EXPECT_NE(fit.message.find("band_min_altitude_in_meters[2]"), std::string::npos);
}

TEST(RiskFit, CrashInZeroRiskCellIsReportedNotFitted) {
  AggregatedRow known;  // occupancy 0, no neighbourhood: hazard 0 for every parameter value
  known.survived = 100;
  known.crashed = 2;
  const FitSummary fit = FitRiskModel({known, UnknownRow(0, 900, 20)}, OneBand());
  ASSERT_EQ(fit.status, FitStatus::kConverged);
  EXPECT_EQ(fit.unexplainable_crashes, 2);
  EXPECT_NE(fit.message.find("unexplainable"), std::string::npos);
  EXPECT_NEAR(fit.Find("height_prior[0]")->estimate, -std::log(1.0 - 20.0 / 920.0), 1e-7);
}

TEST(RiskFit, ModelNamesRoundTrip) {
  for (RiskFitModel m : {RiskFitModel::kDefault, RiskFitModel::kScaled, RiskFitModel::kLogistic,
                         RiskFitModel::kPlanner}) {
    RiskFitModel back;
    ASSERT_TRUE(EnumFromString(EnumToString(m), &back, nullptr));
    EXPECT_EQ(back, m);
  }
  RiskFitModel m;
  std::string error;
  EXPECT_FALSE(EnumFromString("logit", &m, &error, "model"));
  EXPECT_EQ(error, "unknown model 'logit' (valid: default, scaled, logistic, planner)");
}

// Data drawn from the scaled model with s = 2: "scaled" recovers s and wins on AIC by far;
// on data from the default model (s = 1) its s interval covers 1.
TEST(RiskFit, ScaledModelDetectsMiscalibratedOccupancy) {
  SyntheticTruth truth;
  truth.occupancy_scale = 2.0;
  SyntheticOptions so;
  so.seed = 11;
  so.num_flights = 3000;
  so.known_occupancies = {0.005, 0.01, 0.03};
  const std::vector<TraversalRecord> records = GenerateSyntheticFlights(truth, so);
  FitOptions o;
  const FitSummary fit_default = FitRiskModel(records, o);
  o.model = RiskFitModel::kScaled;
  const FitSummary fit_scaled = FitRiskModel(records, o);
  ASSERT_TRUE(fit_default.HasEstimate());
  ASSERT_TRUE(fit_scaled.HasEstimate());
  const ParameterEstimate* s = fit_scaled.Find("occupancy_scale");
  EXPECT_LE(s->lower_95, 2.0);
  EXPECT_GE(s->upper_95, 2.0);
  EXPECT_GT(s->lower_95, 1.0) << fit_scaled.FullReport();
  EXPECT_LT(fit_scaled.aic, fit_default.aic - 10.0);
  EXPECT_NE(ModelComparisonReport({fit_default, fit_scaled}).find("lowest AIC: scaled"),
            std::string::npos);
}

// One row with a single crash in 2000 traversals: the estimate (-log(1 - 1/2000)) is below 1.96
// SE, so the interval is the profile one. For one binomial row the profile is the likelihood
// itself: the limits solve 2 (nll(u) - nll(p_hat)) = 3.841, checked here by evaluating it.
TEST(RiskFit, EstimateNearBoundGetsProfileInterval) {
  const std::vector<AggregatedRow> rows{UnknownRow(0, 1999, 1)};
  const FitSummary fit = FitRiskModel(rows, OneBand());
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const ParameterEstimate* p = fit.Find("height_prior[0]");
  EXPECT_EQ(p->status, ParameterStatus::kEstimated);
  EXPECT_EQ(p->interval_method, "profile-likelihood") << fit.FullReport();
  auto nll = [](double r) { return 1999.0 * r - std::log(-std::expm1(-r)); };
  const double p_hat = -std::log1p(-1.0 / 2000.0);
  EXPECT_NEAR(p->estimate, p_hat, 1e-8);
  EXPECT_NEAR(2.0 * (nll(p->upper_95) - nll(p_hat)), kChiSquare1Quantile95, 1e-4);
  EXPECT_GT(p->lower_95, 0.0);
  EXPECT_NEAR(2.0 * (nll(p->lower_95) - nll(p_hat)), kChiSquare1Quantile95, 1e-4);
  EXPECT_LT(p->lower_95, p_hat);
  EXPECT_GT(p->upper_95, p_hat);
}

// Synthetic recovery: 100 seeds of 1000 flights from known parameters (default model). Every
// parameter's 95% interval covers the truth in 88-99 of 100 fits, and the mean estimate is within
// one (mean) standard error of the truth and within 3 standard errors of the mean of it.
TEST(RiskFit, SyntheticRecoveryCoversTruthAtNominalRate) {
  SyntheticTruth truth;
  truth.neighbour_risk = 0.01;
  truth.band_min_altitude_in_meters = {0.0, 10.0, 20.0};
  truth.height_prior = {0.02, 0.008, 0.004};
  const std::vector<double> true_values{truth.neighbour_risk, truth.height_prior[0],
                                        truth.height_prior[1], truth.height_prior[2]};
  const char* names[] = {"neighbour_risk", "height_prior[0]", "height_prior[1]", "height_prior[2]"};
  FitOptions o;
  o.band_min_altitude_in_meters = truth.band_min_altitude_in_meters;
  constexpr int kSeeds = 100;
  std::vector<int> covered(true_values.size(), 0);
  std::vector<double> sum(true_values.size(), 0.0), sum_sq(true_values.size(), 0.0),
      sum_se(true_values.size(), 0.0);
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SyntheticOptions so;
    so.seed = static_cast<std::uint64_t>(seed);
    so.num_flights = 1000;
    const FitSummary fit = FitRiskModel(GenerateSyntheticFlights(truth, so), o);
    ASSERT_EQ(fit.status, FitStatus::kConverged) << "seed " << seed << ": " << fit.FullReport();
    ASSERT_EQ(fit.parameters.size(), true_values.size());
    for (std::size_t p = 0; p < true_values.size(); ++p) {
      const ParameterEstimate& e = fit.parameters[p];
      ASSERT_EQ(e.status, ParameterStatus::kEstimated) << "seed " << seed << ": " << e.name;
      if (e.lower_95 <= true_values[p] && true_values[p] <= e.upper_95) ++covered[p];
      sum[p] += e.estimate;
      sum_sq[p] += e.estimate * e.estimate;
      sum_se[p] += e.standard_error;
    }
  }
  for (std::size_t p = 0; p < true_values.size(); ++p) {
    const double mean = sum[p] / kSeeds;
    const double sd = std::sqrt(std::max(0.0, sum_sq[p] / kSeeds - mean * mean));
    const double mean_se = sum_se[p] / kSeeds;
    SCOPED_TRACE("parameter " + std::to_string(p) + " truth " + std::to_string(true_values[p]) +
                 " mean " + std::to_string(mean) + " sd " + std::to_string(sd) + " mean SE " +
                 std::to_string(mean_se) + " covered " + std::to_string(covered[p]));
    std::printf("%-16s truth %.5f  mean %.5f  sd %.5f  mean SE %.5f  covered %d/%d\n", names[p],
                true_values[p], mean, sd, mean_se, covered[p], kSeeds);
    EXPECT_GE(covered[p], 88);
    EXPECT_LE(covered[p], 99);
    EXPECT_LT(std::abs(mean - true_values[p]), mean_se);
    EXPECT_LT(std::abs(mean - true_values[p]), 3.0 * sd / std::sqrt(kSeeds));
    // The Pearson standard error matches the spread of the estimates (within 25%).
    EXPECT_NEAR(mean_se / sd, 1.0, 0.25);
  }
}

// --- Model "planner": the reference preset's own form -------------------------------------------

// Unknown cells at 4.5 m: the reference reads its prior one metre up (0.05 at 5-6 m) and charges
// the explore penalty 0.005, so their hazard is m * 2.5e-4.
std::vector<TraversalRecord> BlindRecords(double altitude, int survived, int crashed) {
  std::vector<TraversalRecord> out;
  for (int i = 0; i < survived + crashed; ++i) {
    TraversalRecord r;
    r.unknown = true;
    r.altitude_in_meters = altitude;
    r.crashed = i < crashed;
    r.flight = i;
    out.push_back(r);
  }
  return out;
}

FitOptions PlannerBands() {
  FitOptions o;
  o.model = RiskFitModel::kPlanner;
  o.band_min_altitude_in_meters = {0.0, 3.0, 7.0};
  return o;
}

// Root of a decreasing function on [lo, hi] by bisection.
template <class F>
double Bisect(F f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(PlannerFit, BlindBandFactorHasTheClosedFormAndKeepsHandSetMetresElsewhere) {
  const FitSummary fit = FitRiskModel(BlindRecords(4.5, 39980, 20), PlannerBands());
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const double c = 0.005 * 0.05;
  const double m = -std::log1p(-20.0 / 40000.0) / c;  // h = y / n
  const ParameterEstimate* p = fit.Find("prior_scale[1]");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->status, ParameterStatus::kEstimated);
  EXPECT_NEAR(p->estimate, m, 1e-5 * m);
  EXPECT_EQ(fit.Find("prior_scale[0]")->status, ParameterStatus::kNotIdentifiable);
  EXPECT_EQ(fit.Find("neighbour_risk")->status, ParameterStatus::kNotIdentifiable);
  // The planner's table: band 1 (prior altitudes 3-7 m) scaled, every other metre hand-set.
  const RiskModelOptions reference = RiskModelOptions::Reference();
  RiskModelOptions out;
  std::vector<std::string> notes;
  std::string error;
  ASSERT_TRUE(ToRiskModelOptions(fit, reference, &out, &notes, &error)) << error;
  for (double a : {0.5, 1.5, 2.5, 7.5, 8.5, 9.5, 12.0}) {
    EXPECT_EQ(out.height_prior.At(a), reference.height_prior.At(a)) << a;
  }
  for (double a : {3.5, 4.5, 5.5, 6.5}) {
    EXPECT_NEAR(out.height_prior.At(a), p->estimate * reference.height_prior.At(a), 1e-15) << a;
  }
  EXPECT_EQ(out.neighbour_risk, reference.neighbour_risk);
  EXPECT_EQ(out.explore_penalty, reference.explore_penalty);
  EXPECT_TRUE(out.obstacle_floor);
}

TEST(PlannerFit, LogNormalPriorKeepsARarelyFlownBandNearItsHandSetValue) {
  std::vector<TraversalRecord> records = BlindRecords(4.5, 39980, 20);
  // Four blind traversals at 8.5 m (prior read at 9-10 m: 0.0125), none crashing.
  for (TraversalRecord r : BlindRecords(8.5, 4, 0)) {
    r.flight += 100000;
    records.push_back(r);
  }
  FitOptions mle = PlannerBands();
  const FitSummary without = FitRiskModel(records, mle);
  ASSERT_EQ(without.status, FitStatus::kConverged) << without.FullReport();
  EXPECT_EQ(without.Find("prior_scale[2]")->status, ParameterStatus::kAtBound);
  EXPECT_EQ(without.Find("prior_scale[2]")->estimate, 0.0);

  FitOptions map = PlannerBands();
  map.prior_log_sd = 1.0;
  const FitSummary with = FitRiskModel(records, map);
  ASSERT_EQ(with.status, FitStatus::kConverged) << with.FullReport();
  // Stationarity of NLL + (log m)^2 / (2 sd^2): n c + log(m) / (sd^2 m) = 0 for the crash-free
  // band, and n_s c - n_c c e^{-cm} / (1 - e^{-cm}) + log(m) / m = 0 for the other.
  const double c2 = 4 * 0.005 * 0.0125;
  const double m2 = Bisect([&](double m) { return -(c2 + std::log(m) / m); }, 0.5, 2.0);
  EXPECT_NEAR(with.Find("prior_scale[2]")->estimate, m2, 1e-6);
  EXPECT_GT(m2, 0.99);
  const double c1 = 0.005 * 0.05;
  const double m1 = Bisect(
      [&](double m) {
        return -(39980 * c1 - 20 * c1 * std::exp(-c1 * m) / -std::expm1(-c1 * m) + std::log(m) / m);
      },
      0.5, 4.0);
  EXPECT_NEAR(with.Find("prior_scale[1]")->estimate, m1, 1e-5 * m1);
  // The prior pulls towards 1: the regularised factor lies between 1 and the MLE.
  EXPECT_LT(m1, without.Find("prior_scale[1]")->estimate);
  EXPECT_GT(m1, 1.0);
  EXPECT_LT(with.log_prior, 0.0);
}

TEST(PlannerFit, ObstacleCellsKeepTheFloorAndDoNotMoveTheFit) {
  std::vector<TraversalRecord> records = BlindRecords(4.5, 39980, 20);
  const FitSummary base = FitRiskModel(records, PlannerBands());
  for (int i = 0; i < 50; ++i) {
    TraversalRecord r;
    r.occupancy = 0.9;  // an observed obstacle: risk 1 whatever the parameters
    r.neighbourhood = 2.0;
    r.altitude_in_meters = 4.5;
    r.crashed = i < 30;
    r.flight = 200000 + i;
    records.push_back(r);
  }
  const FitSummary with = FitRiskModel(records, PlannerBands());
  ASSERT_EQ(with.status, FitStatus::kConverged) << with.FullReport();
  EXPECT_NEAR(with.Find("prior_scale[1]")->estimate, base.Find("prior_scale[1]")->estimate, 1e-9);
  EXPECT_EQ(with.Find("neighbour_risk")->status, ParameterStatus::kNotIdentifiable);
}

// With the risk scale, the hard-rule cells (observed obstacles: risk 1) identify s alone, and the
// band factor the planner flies is the blind cells' hazard divided by s: closed forms.
TEST(PlannerFit, RiskScaleComesFromHardRuleCellsAndTheBandFactorIsRelativeToIt) {
  std::vector<TraversalRecord> records = BlindRecords(4.5, 39980, 20);
  for (int i = 0; i < 1000; ++i) {
    TraversalRecord r;
    r.occupancy = 0.9;  // an observed obstacle: risk 1 whatever p_n and m_b
    r.altitude_in_meters = 4.5;
    r.crashed = i < 300;
    r.flight = 300000 + i;
    records.push_back(r);
  }
  FitOptions o = PlannerBands();
  o.fit_risk_scale = true;
  const FitSummary fit = FitRiskModel(records, o);
  ASSERT_EQ(fit.status, FitStatus::kConverged) << fit.FullReport();
  const double s = -std::log1p(-300.0 / 1000.0);
  const double c = -std::log1p(-20.0 / 40000.0) / (0.005 * 0.05);  // s * m_1
  ASSERT_NE(fit.Find("risk_scale"), nullptr);
  EXPECT_EQ(fit.Find("risk_scale")->status, ParameterStatus::kEstimated);
  EXPECT_NEAR(fit.Find("risk_scale")->estimate, s, 1e-6 * s);
  EXPECT_NEAR(fit.Find("prior_scale[1]")->estimate, c, 1e-5 * c);
  // SE of s: the binomial closed form sqrt(h / (n (1 - h))) of one row.
  const double h = 0.3;
  EXPECT_NEAR(fit.Find("risk_scale")->standard_error, std::sqrt(h / (1000 * (1 - h))), 1e-4);
  RiskModelOptions out;
  std::string error;
  const RiskModelOptions reference = RiskModelOptions::Reference();
  ASSERT_TRUE(ToRiskModelOptions(fit, reference, &out, nullptr, &error)) << error;
  EXPECT_NEAR(out.risk_scale, s, 1e-6 * s);
  for (double a : {3.5, 4.5, 5.5, 6.5}) {  // m_1 = c / s = 5.6: every metre stays below 1
    EXPECT_NEAR(out.height_prior.At(a), c / s * reference.height_prior.At(a), 1e-5) << a;
  }
  EXPECT_EQ(out.neighbour_risk, reference.neighbour_risk);  // not identifiable: hand-set
  // The hard rule does not move: the flown options still floor obstacles above the ceiling.
  EXPECT_TRUE(out.obstacle_floor);
  EXPECT_EQ(out.hits_are_obstacles, reference.hits_are_obstacles);
  // The fit's crash probability of an obstacle traversal is 1 - exp(-s), of a blind one at 4.5 m
  // 1 - exp(-s m_1 e prior0).
  std::vector<AggregatedRow> rows;
  ASSERT_TRUE(AggregateRecords(records, AggregationEdges(fit.options), &rows, &error)) << error;
  for (const AggregatedRow& row : rows) {
    const double expected = row.unknown ? 20.0 / 40000.0 : 0.3;
    EXPECT_NEAR(PredictedCrashProbability(fit, row), expected, 1e-6) << row.unknown;
  }
}

// Without a crash in the cells that identify the scale, p_n = q / s and m_b = c_b / s are
// unbounded: no estimate.
TEST(PlannerFit, RiskScaleWithoutHardRuleCrashesIsTooFewCrashes) {
  std::vector<TraversalRecord> records = BlindRecords(4.5, 39980, 20);
  for (int i = 0; i < 1000; ++i) {
    TraversalRecord r;
    r.occupancy = 0.9;
    r.altitude_in_meters = 4.5;
    r.flight = 300000 + i;
    records.push_back(r);
  }
  FitOptions o = PlannerBands();
  o.fit_risk_scale = true;
  const FitSummary fit = FitRiskModel(records, o);
  EXPECT_EQ(fit.status, FitStatus::kTooFewCrashes) << fit.FullReport();
  EXPECT_NE(fit.message.find("risk_scale"), std::string::npos) << fit.message;
}

// One crash in one cell with a neighbourhood: the likelihood grows with p_n up to its bound, so
// the fit must not call that an estimate.
TEST(PlannerFit, ASingleCrashRowGivesTooFewCrashesNotAnEstimateAtTheBound) {
  TraversalRecord r;
  r.occupancy = 0.2;
  r.neighbourhood = 0.5;
  r.altitude_in_meters = 4.5;
  r.crashed = true;
  for (RiskFitModel model : {RiskFitModel::kDefault, RiskFitModel::kPlanner}) {
    FitOptions o = PlannerBands();
    o.model = model;
    const FitSummary fit = FitRiskModel(std::vector<TraversalRecord>{r}, o);
    EXPECT_EQ(fit.status, FitStatus::kTooFewCrashes) << fit.FullReport();
    EXPECT_FALSE(fit.HasEstimate());
    EXPECT_NE(fit.message.find("neighbour_risk ends at its upper bound"), std::string::npos)
        << fit.message;
    RiskModelOptions out;
    std::string error;
    EXPECT_FALSE(ToRiskModelOptions(fit, RiskModelOptions::Reference(), &out, nullptr, &error));
  }
  FitOptions o = PlannerBands();
  o.min_crashes = 5;
  const FitSummary fit = FitRiskModel(BlindRecords(4.5, 1000, 3), o);
  EXPECT_EQ(fit.status, FitStatus::kTooFewCrashes);
  EXPECT_NE(fit.message.find("fewer than min_crashes = 5"), std::string::npos) << fit.message;
}

// No crash where the hand-set values predict about 10: evidence that they are too high, but with
// or without the log-normal prior no parameter is estimated (its mode would be set by the prior's
// width alone); the fit reports the hand-set prediction and the common factor's upper limit.
TEST(PlannerFit, NoCrashWhereTheHandSetValuesPredictTenGivesNoEstimateButTheirUpperLimit) {
  const int n = 40000;
  const double c = 0.005 * 0.05;  // hand-set hazard of a blind cell at 4.5 m
  for (double sd : {0.0, 1.0}) {
    FitOptions o = PlannerBands();
    o.prior_log_sd = sd;
    const FitSummary fit = FitRiskModel(BlindRecords(4.5, n, 0), o);
    EXPECT_EQ(fit.status, FitStatus::kNoCrashes) << fit.FullReport();
    EXPECT_FALSE(fit.HasEstimate());
    for (const ParameterEstimate& p : fit.parameters) EXPECT_TRUE(std::isnan(p.estimate));
    EXPECT_NEAR(fit.hand_set_predicted_crashes, n * -std::expm1(-c), 1e-9 * n * c);
    // exp(-k n c) = 0.05.
    EXPECT_NEAR(fit.common_factor_upper_95, std::log(20.0) / (n * c), 1e-12);
    EXPECT_LT(fit.common_factor_upper_95, 1.0);
    EXPECT_NE(fit.message.find("predict 10 crash(es)"), std::string::npos) << fit.message;
    EXPECT_NE(fit.message.find("no single parameter is estimated"), std::string::npos);
    RiskModelOptions out;
    std::string error;
    EXPECT_FALSE(ToRiskModelOptions(fit, RiskModelOptions::Reference(), &out, nullptr, &error));
  }
  // Crashes only on observed obstacles (risk 1 whatever the parameters): still none in the
  // parameter-dependent cells, so too few crashes, with the same evidence.
  std::vector<TraversalRecord> records = BlindRecords(4.5, n, 0);
  TraversalRecord wall;
  wall.occupancy = 0.9;
  wall.altitude_in_meters = 4.5;
  wall.crashed = true;
  records.push_back(wall);
  const FitSummary fit = FitRiskModel(records, PlannerBands());
  EXPECT_EQ(fit.status, FitStatus::kTooFewCrashes) << fit.FullReport();
  EXPECT_NEAR(fit.common_factor_upper_95, std::log(20.0) / (n * c), 1e-12);
  // Other models have no hand-set values to compare with.
  FitOptions d = PlannerBands();
  d.model = RiskFitModel::kDefault;
  EXPECT_TRUE(std::isnan(FitRiskModel(BlindRecords(4.5, n, 0), d).common_factor_upper_95));
}

}  // namespace
}  // namespace riskplan::calibration
