// Synthetic flights drawn from known risk-model parameters, for recovery tests, benchmarks and
// demonstrations of the fit. Seeded: the same options give the same records.
//
// A flight is `cells_per_flight` traversals; before each, the cell's features are drawn (unknown
// with probability unknown_fraction; a band by band_weights; a known occupancy from
// known_occupancies; k occupied neighbours with probability occupied_neighbour_weights[k], each
// contributing occupied_neighbour_occupancy to the neighbourhood sum), then the flight crashes
// there with probability 1 - exp(-r) under the truth (calibration/risk_fit.h). A crash ends the
// flight; a flight that reaches its last cell is censored.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "riskplan/calibration/records.h"

namespace riskplan::calibration {

struct SyntheticTruth {
  double occupancy_scale = 1.0;  // 1 = the planner's formula (model "default")
  double neighbour_risk = 0.01;
  std::vector<double> band_min_altitude_in_meters{0.0, 10.0};
  std::vector<double> height_prior{0.02, 0.005};  // per-traversal hazard of an unknown cell
};

struct SyntheticOptions {
  std::uint64_t seed = 1;
  int num_flights = 1000;
  int cells_per_flight = 60;
  double unknown_fraction = 0.3;
  // Relative frequency of each band (empty: uniform); a 0 means the band is never flown.
  std::vector<double> band_weights;
  std::vector<double> known_occupancies{0.001, 0.005, 0.01, 0.02};
  std::vector<double> occupied_neighbour_weights{0.6, 0.25, 0.1, 0.05};
  double occupied_neighbour_occupancy = 0.97;
};

std::vector<TraversalRecord> GenerateSyntheticFlights(const SyntheticTruth& truth,
                                                      const SyntheticOptions& options);

// The truth of model "logistic" (calibration/internal/logistic_fit.h): crash probability
// 1 / (1 + exp(-eta)), eta = known_intercept + occupancy_slope * occ + neighbour_slope * neigh for
// a known cell, band_intercept[band] + neighbour_slope * neigh for an unknown one.
struct LogisticTruth {
  double known_intercept = -6.0;
  double occupancy_slope = 50.0;
  double neighbour_slope = 1.2;
  std::vector<double> band_min_altitude_in_meters{0.0, 10.0};
  std::vector<double> band_intercept{-4.0, -5.5};
};

// The same draws of features as above, crashes drawn from the logistic truth.
std::vector<TraversalRecord> GenerateSyntheticFlights(const LogisticTruth& truth,
                                                      const SyntheticOptions& options);

}  // namespace riskplan::calibration
