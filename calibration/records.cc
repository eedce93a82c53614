#include "riskplan/calibration/records.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace riskplan::calibration {

int BandOf(const std::vector<double>& edges, double altitude_in_meters) {
  const auto it = std::upper_bound(edges.begin(), edges.end(), altitude_in_meters);
  return it == edges.begin() ? 0 : static_cast<int>(it - edges.begin()) - 1;
}

bool ValidateRecords(const std::vector<TraversalRecord>& records, std::string* error) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    const TraversalRecord& r = records[i];
    std::ostringstream msg;
    if (!std::isfinite(r.occupancy) || r.occupancy < 0.0 || r.occupancy > 1.0) {
      msg << "record " << i << ": occupancy = " << r.occupancy << " is not in [0, 1]";
    } else if (!std::isfinite(r.neighbourhood) || r.neighbourhood < 0.0) {
      msg << "record " << i << ": neighbourhood = " << r.neighbourhood
          << " must be finite and >= 0";
    } else if (!std::isfinite(r.altitude_in_meters)) {
      msg << "record " << i << ": altitude_in_meters = " << r.altitude_in_meters
          << " is not finite";
    } else {
      continue;
    }
    if (error) *error = msg.str();
    return false;
  }
  return true;
}

bool AggregateRecords(const std::vector<TraversalRecord>& records, const std::vector<double>& edges,
                      std::vector<AggregatedRow>* rows, std::string* error) {
  rows->clear();
  if (edges.empty()) {
    if (error) *error = "band_min_altitude_in_meters is empty";
    return false;
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (!std::isfinite(edges[i]) || (i > 0 && !(edges[i] > edges[i - 1]))) {
      std::ostringstream msg;
      msg << "band_min_altitude_in_meters[" << i << "] = " << edges[i]
          << " must be finite and increasing";
      if (error) *error = msg.str();
      return false;
    }
  }
  if (!ValidateRecords(records, error)) return false;

  using Key = std::tuple<bool, int, double, double>;  // unknown, band, occupancy, neighbourhood
  std::map<Key, std::size_t> index;
  for (const TraversalRecord& r : records) {
    const double occ = r.unknown ? 0.0 : r.occupancy;
    const Key key{r.unknown, BandOf(edges, r.altitude_in_meters), occ, r.neighbourhood};
    auto [it, inserted] = index.try_emplace(key, rows->size());
    if (inserted) {
      AggregatedRow row;
      row.unknown = r.unknown;
      row.band = std::get<1>(key);
      row.occupancy = occ;
      row.neighbourhood = r.neighbourhood;
      rows->push_back(row);
    }
    AggregatedRow& row = (*rows)[it->second];
    (r.crashed ? row.crashed : row.survived) += 1;
  }
  // Sorted by key, so the fit is independent of record order.
  std::vector<AggregatedRow> sorted;
  sorted.reserve(rows->size());
  for (const auto& [key, i] : index) sorted.push_back((*rows)[i]);
  rows->swap(sorted);
  return true;
}

RecordStatistics ComputeStatistics(const std::vector<TraversalRecord>& records) {
  RecordStatistics s;
  std::unordered_map<std::int64_t, bool> crashed_by_flight;
  for (const TraversalRecord& r : records) {
    ++s.records;
    if (r.crashed) ++s.crashes;
    if (r.unknown) ++s.unknown_records;
    auto [it, inserted] = crashed_by_flight.try_emplace(r.flight, false);
    it->second = it->second || r.crashed;
  }
  s.flights = static_cast<std::int64_t>(crashed_by_flight.size());
  for (const auto& [flight, crashed] : crashed_by_flight) {
    if (!crashed) ++s.censored_flights;
  }
  return s;
}

}  // namespace riskplan::calibration
