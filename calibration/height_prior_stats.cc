#include "riskplan/calibration/height_prior_stats.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "riskplan/calibration/records.h"

namespace riskplan::calibration {

bool EmpiricalHeightPriorOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (band_min_altitude_in_meters.empty()) {
    msg << "band_min_altitude_in_meters is empty";
  } else if (!(occupied_threshold > 0.0f && occupied_threshold <= 1.0f)) {
    msg << "occupied_threshold = " << occupied_threshold << " is not in (0, 1]";
  } else {
    for (std::size_t i = 0; i < band_min_altitude_in_meters.size(); ++i) {
      const double e = band_min_altitude_in_meters[i];
      if (!std::isfinite(e) || (i > 0 && !(e > band_min_altitude_in_meters[i - 1]))) {
        msg << "band_min_altitude_in_meters[" << i << "] = " << e
            << " must be finite and increasing";
        break;
      }
    }
  }
  if (msg.str().empty()) return true;
  if (error) *error = msg.str();
  return false;
}

bool ComputeMapBandStatistics(const VoxelGrid& grid, const EmpiricalHeightPriorOptions& options,
                              std::vector<MapBandStatistics>* bands, std::string* error) {
  if (!options.IsValid(error)) return false;
  const std::vector<double>& edges = options.band_min_altitude_in_meters;
  bands->assign(edges.size(), MapBandStatistics{});
  for (std::size_t b = 0; b < edges.size(); ++b) (*bands)[b].min_altitude_in_meters = edges[b];
  const GridGeometry& g = grid.geometry();
  for (int z = 0; z < g.nz(); ++z) {
    MapBandStatistics& band = (*bands)[BandOf(edges, (z + 0.5) * g.resolution())];
    for (int y = 0; y < g.ny(); ++y) {
      for (int x = 0; x < g.nx(); ++x) {
        const CellId c = g.Id(x, y, z);
        if (!grid.IsKnown(c)) {
          ++band.unknown_cells;
          continue;
        }
        ++band.known_cells;
        if (grid.IsOccupied(c, options.occupied_threshold)) ++band.occupied_cells;
      }
    }
  }
  for (MapBandStatistics& band : *bands) {
    band.occupied_fraction = band.known_cells > 0
                                 ? static_cast<double>(band.occupied_cells) / band.known_cells
                                 : std::numeric_limits<double>::quiet_NaN();
  }
  return true;
}

bool EmpiricalHeightPrior(const std::vector<MapBandStatistics>& bands, HeightPrior* prior,
                          std::string* error) {
  HeightPrior out;
  out.min_altitude_in_meters.clear();
  out.probability.clear();
  for (std::size_t b = 0; b < bands.size(); ++b) {
    if (bands[b].known_cells == 0) {
      if (error) {
        std::ostringstream msg;
        msg << "band " << b << " (from " << bands[b].min_altitude_in_meters
            << " m) has no observed cell: its occupied fraction is not identifiable";
        *error = msg.str();
      }
      return false;
    }
    out.min_altitude_in_meters.push_back(bands[b].min_altitude_in_meters);
    out.probability.push_back(bands[b].occupied_fraction);
  }
  if (!out.IsValid(error)) return false;
  *prior = out;
  return true;
}

std::string MapBandStatisticsTable(const std::vector<MapBandStatistics>& bands) {
  std::ostringstream out;
  out << "  " << std::left << std::setw(14) << "band from (m)" << std::right << std::setw(12)
      << "known" << std::setw(12) << "occupied" << std::setw(12) << "unknown" << std::setw(16)
      << "occ. fraction"
      << "\n";
  for (const MapBandStatistics& b : bands) {
    out << "  " << std::left << std::setw(14) << b.min_altitude_in_meters << std::right
        << std::setw(12) << b.known_cells << std::setw(12) << b.occupied_cells << std::setw(12)
        << b.unknown_cells << std::setw(16) << std::setprecision(4) << b.occupied_fraction << "\n";
  }
  return out.str();
}

}  // namespace riskplan::calibration
