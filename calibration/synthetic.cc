#include "riskplan/calibration/synthetic.h"

#include <cmath>
#include <functional>
#include <random>

namespace riskplan::calibration {

namespace {

// Draws flights; `crash_probability(record, band)` gives the truth's probability for a record.
std::vector<TraversalRecord> Generate(
    const std::vector<double>& band_min_altitude_in_meters, const SyntheticOptions& o,
    const std::function<double(const TraversalRecord&, int)>& crash_probability) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::size_t bands = band_min_altitude_in_meters.size();
  std::vector<double> weights = o.band_weights;
  if (weights.empty()) weights.assign(bands, 1.0);
  std::discrete_distribution<int> band_of(weights.begin(), weights.end());
  std::uniform_int_distribution<std::size_t> occupancy_of(0, o.known_occupancies.size() - 1);
  std::discrete_distribution<int> neighbours_of(o.occupied_neighbour_weights.begin(),
                                                o.occupied_neighbour_weights.end());
  std::vector<TraversalRecord> records;
  records.reserve(static_cast<std::size_t>(o.num_flights) * o.cells_per_flight);
  for (int f = 0; f < o.num_flights; ++f) {
    for (int i = 0; i < o.cells_per_flight; ++i) {
      TraversalRecord r;
      r.flight = f;
      r.unknown = uniform(rng) < o.unknown_fraction;
      const int band = band_of(rng);
      // Half a metre into the band: a cell centre above the band's lower edge.
      r.altitude_in_meters = band_min_altitude_in_meters[band] + 0.5;
      r.occupancy = r.unknown ? 0.0 : o.known_occupancies[occupancy_of(rng)];
      r.neighbourhood = neighbours_of(rng) * o.occupied_neighbour_occupancy;
      r.crashed = uniform(rng) < crash_probability(r, band);
      records.push_back(r);
      if (r.crashed) break;
    }
  }
  return records;
}

}  // namespace

std::vector<TraversalRecord> GenerateSyntheticFlights(const SyntheticTruth& truth,
                                                      const SyntheticOptions& o) {
  return Generate(truth.band_min_altitude_in_meters, o, [&](const TraversalRecord& r, int band) {
    const double hazard =
        truth.neighbour_risk * r.neighbourhood +
        (r.unknown ? truth.height_prior[band] : truth.occupancy_scale * r.occupancy);
    return -std::expm1(-hazard);
  });
}

std::vector<TraversalRecord> GenerateSyntheticFlights(const LogisticTruth& truth,
                                                      const SyntheticOptions& o) {
  return Generate(truth.band_min_altitude_in_meters, o, [&](const TraversalRecord& r, int band) {
    const double eta = truth.neighbour_slope * r.neighbourhood +
                       (r.unknown ? truth.band_intercept[band]
                                  : truth.known_intercept + truth.occupancy_slope * r.occupancy);
    return 1.0 / (1.0 + std::exp(-eta));
  });
}

}  // namespace riskplan::calibration
