// Observations for the calibration fit: one record per planning cell a flight traversed, with the
// features the planner saw when it entered the cell and whether the flight crashed there.
//
// Survival reading of a flight (thesis ch. 3, eq. 3.12/3.26: risk as a per-cell hazard). A flight
// that traverses cells c_1..c_k and crashes in c_k contributes
//   P = prod_{i<k} exp(-r(c_i)) * (1 - exp(-r(c_k))),
// and a flight that ends without a crash contributes prod_i exp(-r(c_i)): it is a censored
// observation (all its records survived), never discarded. The product factorises over records,
// so the likelihood only needs per-record (features, crashed) pairs, and records with identical
// features can be aggregated into counts (AggregatedRow) before fitting. A log cut short (a
// truncated file) is censoring at the cut: its complete records remain valid observations.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace riskplan::calibration {

struct TraversalRecord {
  // Occupancy probability of the cell as the planner saw it, in [0, 1]. Ignored when `unknown`
  // (the planner prices an unobserved cell with the height prior instead).
  double occupancy = 0.0;
  // Sum of the occupancy probabilities of the known neighbours (the planner's neighbourhood
  // term, centre excluded, planners/risk_model.h), >= 0.
  double neighbourhood = 0.0;
  // The cell was never observed when the planner entered it.
  bool unknown = false;
  // Altitude of the cell centre above the grid origin, metres; selects the height-prior band.
  double altitude_in_meters = 0.0;
  // The flight crashed in this cell (at most the last record of a flight).
  bool crashed = false;
  // Which flight the record belongs to; only used for reports (flights, censored flights).
  std::int64_t flight = 0;
};

// Records with identical features, counted. band is the index into the band edges used by
// AggregateRecords (HeightPrior semantics: band i covers [edge_i, edge_{i+1}), the last extends
// upwards, altitudes below the first edge use band 0).
struct AggregatedRow {
  double occupancy = 0.0;  // 0 for unknown rows
  double neighbourhood = 0.0;
  bool unknown = false;
  int band = 0;
  std::int64_t survived = 0;  // traversals that did not crash
  std::int64_t crashed = 0;   // traversals that crashed
  std::int64_t traversals() const { return survived + crashed; }
};

struct RecordStatistics {
  std::int64_t records = 0;
  std::int64_t crashes = 0;
  std::int64_t flights = 0;           // distinct flight ids
  std::int64_t censored_flights = 0;  // flights with no crash record
  std::int64_t unknown_records = 0;
};

// Band index of an altitude under `band_min_altitude_in_meters` (increasing, non-empty), with
// planners' HeightPrior::At semantics.
int BandOf(const std::vector<double>& band_min_altitude_in_meters, double altitude_in_meters);

// Checks every record (finite features, occupancy in [0, 1], neighbourhood >= 0); on failure names
// the first bad record by index and field.
bool ValidateRecords(const std::vector<TraversalRecord>& records, std::string* error);

// Groups records by (occupancy, neighbourhood, unknown, band) with exact equality of the features
// (simulated OctoMap occupancies take few distinct values, so this compresses well), sorted by key.
// Returns false (and no rows) if a record is invalid or the band edges are not increasing.
bool AggregateRecords(const std::vector<TraversalRecord>& records,
                      const std::vector<double>& band_min_altitude_in_meters,
                      std::vector<AggregatedRow>* rows, std::string* error);

RecordStatistics ComputeStatistics(const std::vector<TraversalRecord>& records);

}  // namespace riskplan::calibration
