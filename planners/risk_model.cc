#include "riskplan/planners/risk_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "riskplan/core/option_checks.h"

namespace riskplan {

HeightPrior HeightPrior::Zero() { return HeightPrior{{0.0}, {0.0}}; }

HeightPrior HeightPrior::Uniform(double probability) { return HeightPrior{{0.0}, {probability}}; }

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
        msg << "height_prior.probability[" << i << "] = " << probability[i] << " is not in [0, 1]";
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
  return FinishOptionChecks(msg, error);
}

RiskModelOptions RiskModelOptions::Thesis() {
  RiskModelOptions o;
  o.neighbour_risk = 0.1;
  o.neighbourhood = Neighbourhood::k6;
  o.height_prior = HeightPrior::Reference();
  o.ground_is_occupied = true;
  o.obstacle_floor = true;
  return o;
}

RiskModelOptions RiskModelOptions::Reference() {
  RiskModelOptions o;
  o.neighbour_risk = 1.0;
  o.neighbourhood = Neighbourhood::k6;
  o.height_prior = HeightPrior::Reference();
  o.ground_is_occupied = true;
  o.neighbourhood_includes_centre = true;
  o.neighbour_term = NeighbourTerm::kSingleRisk;
  o.explore_penalty = 0.005;
  o.prior_as_evidence = true;
  o.hits_are_obstacles = true;
  o.ground_clearance_in_meters = 1.0;
  o.prior_layer_shift = 1;
  o.obstacle_floor = true;
  return o;
}

RiskModelOptions RiskModelOptions::ForPreset(RiskPreset preset) {
  return preset == RiskPreset::kReference ? Reference() : Thesis();
}

bool RiskModelOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!(neighbour_risk >= 0.0 && std::isfinite(neighbour_risk))) {
    msg << "neighbour_risk (p_n) = " << neighbour_risk << " must be finite and >= 0";
  } else if (!(explore_penalty > 0.0 && explore_penalty <= 1.0)) {
    msg << "explore_penalty = " << explore_penalty << " must be in (0, 1]";
  } else if (!(risk_scale > 0.0 && std::isfinite(risk_scale))) {
    msg << "risk_scale = " << risk_scale << " must be finite and > 0";
  } else if (!(ground_clearance_in_meters >= 0.0 && std::isfinite(ground_clearance_in_meters))) {
    msg << "ground_clearance_in_meters = " << ground_clearance_in_meters
        << " must be finite and >= 0";
  } else if (prior_layer_shift < -1000 || prior_layer_shift > 1000) {
    msg << "prior_layer_shift = " << prior_layer_shift << " must be within +-1000 layers";
  } else if (neighbourhood == Neighbourhood::kBall &&
             !(robot_radius_in_meters > 0.0 && robot_radius_in_meters <= kMaxRobotRadiusInMeters)) {
    msg << "robot_radius_in_meters = " << robot_radius_in_meters << " must be in (0, "
        << kMaxRobotRadiusInMeters << "] m";
  } else if (!height_prior.IsValid(error)) {
    return false;
  }
  return FinishOptionChecks(msg, error);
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
  if (options.neighbourhood_includes_centre) out.insert(out.begin(), Cell{0, 0, 0});
  return out;
}

CellRiskFormula::CellRiskFormula(const RiskModelOptions& options, const GridGeometry& grid)
    : options_(options), grid_(grid), offsets_(NeighbourhoodOffsets(options, grid.resolution())) {
  const int nz = grid_.nz();
  prior_by_layer_.resize(static_cast<std::size_t>(nz));
  unknown_risk_.resize(static_cast<std::size_t>(nz));
  for (int z = 0; z < nz; ++z) prior_by_layer_[static_cast<std::size_t>(z)] = PriorOfLayer(z);
  // A cell of layer z among unobserved cells, with the x-y position taken inside the grid so
  // that only the vertical neighbours can lie beyond it (the ground below, the sky above).
  const CellEvidence unknown;
  for (int z = 0; z < nz; ++z) {
    const double own = OwnTerm(unknown, z);
    double sum = 0.0;
    if (HasNeighbourhood()) {
      for (const Cell& d : offsets_) {
        const Cell n{d.x, d.y, z + d.z};
        sum += n.z >= 0 && n.z < nz ? NeighbourTerm(unknown, n.z) : OutsideTerm({0, 0, n.z});
      }
    }
    unknown_risk_[static_cast<std::size_t>(z)] = Combine(unknown, own, sum);
  }
}

bool CellRiskFormula::DependsOnOwnEvidenceOnly() const {
  if (HasNeighbourhood()) return false;
  for (std::size_t z = 0; z < prior_by_layer_.size(); ++z) {
    if (prior_by_layer_[z] != prior_by_layer_.front()) return false;
    if (IsGroundLayer(static_cast<int>(z))) return false;
  }
  return true;
}

double CellRiskFormula::PriorOfLayer(int z) const {
  return options_.height_prior.At(grid_.origin().z +
                                  (z + options_.prior_layer_shift + 0.5) * grid_.resolution());
}

bool CellRiskFormula::IsGroundLayer(int z) const {
  return options_.ground_clearance_in_meters > 0.0 &&
         grid_.origin().z + (z + 0.5) * grid_.resolution() < options_.ground_clearance_in_meters;
}

double CellRiskFormula::OwnTermWithPrior(const CellEvidence& e, double prior, bool ground) const {
  if (ground) return 1.0;
  const double penalty = options_.explore_penalty;
  if (!e.known) return penalty == 1.0 ? prior : penalty * prior;
  const double p = e.occupancy;
  double v = p;
  if (options_.prior_as_evidence) {
    v = prior * p / (prior * p + (1.0 - prior) * (1.0 - p) + 1e-4);
  }
  return IsObstacle(e) || penalty == 1.0 ? v : penalty * v;
}

double CellRiskFormula::OwnTerm(const CellEvidence& e, int z) const {
  return OwnTermWithPrior(e, prior_by_layer_[static_cast<std::size_t>(z)], IsGroundLayer(z));
}

float CellRiskFormula::NeighbourTerm(const CellEvidence& e, int z) const {
  if (options_.neighbour_term == NeighbourTerm::kSingleRisk) {
    return static_cast<float>(OwnTerm(e, z));
  }
  return e.known ? e.occupancy : 0.0f;
}

float CellRiskFormula::OutsideTerm(const Cell& n) const {
  const bool column_inside = n.x >= 0 && n.y >= 0 && n.x < grid_.nx() && n.y < grid_.ny();
  if (n.z < 0 && options_.ground_is_occupied && column_inside) return 1.0f;
  if (options_.neighbour_term == NeighbourTerm::kOccupancy) return 0.0f;
  return static_cast<float>(
      OwnTermWithPrior(CellEvidence{}, PriorOfLayer(n.z), n.z < 0 || IsGroundLayer(n.z)));
}

float CellRiskFormula::Combine(const CellEvidence& e, double own, double neighbour_sum,
                               bool obstacle_in_neighbourhood) const {
  double r = own;
  if (options_.neighbour_risk > 0.0) r += options_.neighbour_risk * neighbour_sum;
  if (options_.obstacle_floor && IsObstacle(e)) r = std::max(r, 1.0);
  if (options_.obstacle_clearance && obstacle_in_neighbourhood) r = std::max(r, 1.0);
  return static_cast<float>(r);
}

}  // namespace riskplan
