#include "planners/risk_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace riskplan {

HeightPrior HeightPrior::Zero() { return HeightPrior{{0.0}, {0.0}}; }

HeightPrior HeightPrior::ThesisFigure51() { return HeightPrior{{0.0, 10.0}, {0.5, 0.2}}; }

HeightPrior HeightPrior::Reference() {
  HeightPrior p;
  p.probability = {1.0, 0.2, 0.1333, 0.1, 0.0833, 0.05, 0.033, 0.025, 0.0166, 0.0125, 0.001};
  p.min_altitude_in_meters.clear();
  for (std::size_t i = 0; i < p.probability.size(); ++i) {
    p.min_altitude_in_meters.push_back(static_cast<double>(i));
  }
  return p;
}

bool HeightPrior::FromPresetName(const std::string& name, HeightPrior* prior, std::string* error) {
  if (name == "zero") {
    *prior = Zero();
  } else if (name == "thesis") {
    *prior = ThesisFigure51();
  } else if (name == "reference") {
    *prior = Reference();
  } else {
    if (error) *error = "unknown height prior '" + name + "' (valid: zero, thesis, reference)";
    return false;
  }
  return true;
}

double HeightPrior::At(double altitude_in_meters) const {
  // Last band whose lower edge is <= altitude; below the first band use the first.
  auto it = std::upper_bound(min_altitude_in_meters.begin(), min_altitude_in_meters.end(),
                             altitude_in_meters);
  const std::size_t i =
      it == min_altitude_in_meters.begin() ? 0 : (it - min_altitude_in_meters.begin()) - 1;
  return probability[i];
}

bool HeightPrior::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (min_altitude_in_meters.empty() || min_altitude_in_meters.size() != probability.size()) {
    msg << "height_prior: min_altitude_in_meters has " << min_altitude_in_meters.size()
        << " entries and probability " << probability.size() << "; need the same, at least one";
  } else {
    for (std::size_t i = 0; i < probability.size(); ++i) {
      if (!(probability[i] >= 0.0 && probability[i] <= 1.0)) {
        msg << "height_prior.probability[" << i << "] = " << probability[i]
            << " is not in [0, 1]";
        break;
      }
      if (!std::isfinite(min_altitude_in_meters[i]) ||
          (i > 0 && !(min_altitude_in_meters[i] > min_altitude_in_meters[i - 1]))) {
        msg << "height_prior.min_altitude_in_meters[" << i << "] = " << min_altitude_in_meters[i]
            << " must be finite and increasing";
        break;
      }
    }
  }
  if (msg.str().empty()) return true;
  if (error) *error = msg.str();
  return false;
}

bool RiskModelOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!(neighbour_risk >= 0.0 && std::isfinite(neighbour_risk))) {
    msg << "neighbour_risk (p_n) = " << neighbour_risk << " must be finite and >= 0";
  } else if (neighbourhood == Neighbourhood::kBall &&
             !(robot_radius_in_meters > 0.0 && std::isfinite(robot_radius_in_meters))) {
    msg << "robot_radius_in_meters = " << robot_radius_in_meters << " must be finite and > 0";
  } else if (!height_prior.IsValid(error)) {
    return false;
  }
  if (msg.str().empty()) return true;
  if (error) *error = msg.str();
  return false;
}

std::vector<Cell> NeighbourhoodOffsets(const RiskModelOptions& options, double resolution) {
  std::vector<Cell> out;
  switch (options.neighbourhood) {
    case Neighbourhood::k6:
      out = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      break;
    case Neighbourhood::k26:
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (dx != 0 || dy != 0 || dz != 0) out.push_back({dx, dy, dz});
      break;
    case Neighbourhood::kBall: {
      const double r = options.robot_radius_in_meters / resolution;
      const int k = static_cast<int>(std::ceil(r));
      for (int dz = -k; dz <= k; ++dz)
        for (int dy = -k; dy <= k; ++dy)
          for (int dx = -k; dx <= k; ++dx)
            if ((dx != 0 || dy != 0 || dz != 0) && dx * dx + dy * dy + dz * dz <= r * r + 1e-9)
              out.push_back({dx, dy, dz});
      break;
    }
  }
  return out;
}

}  // namespace riskplan
