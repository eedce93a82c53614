#include "sim/strategy.h"

#include <cmath>
#include <sstream>

namespace riskplan::sim {

bool StrategyParameters::IsValid(std::string* error) const {
  std::ostringstream m;
  auto positive = [&](const char* name, double v) {
    if (m.str().empty() && !(v > 0.0 && std::isfinite(v))) {
      m << name << " = " << v << " must be finite and > 0";
    }
  };
  auto nonneg = [&](const char* name, double v) {
    if (m.str().empty() && !(v >= 0.0 && std::isfinite(v))) {
      m << name << " = " << v << " must be finite and >= 0";
    }
  };
  positive("cell_size_in_meters", cell_size_in_meters);
  positive("max_altitude_in_meters", max_altitude_in_meters);
  nonneg("altitude_2d_in_meters", altitude_2d_in_meters);
  positive("horizontal_cost_per_meter", horizontal_cost_per_meter);
  positive("up_cost_per_meter", up_cost_per_meter);
  positive("down_cost_per_meter", down_cost_per_meter);
  nonneg("risk_weight", risk_weight);
  nonneg("neighbour_risk", neighbour_risk);
  nonneg("smooth_factor", smooth_factor);
  if (m.str().empty() && !(max_cell_risk > 0.0 && max_cell_risk <= 1.0)) {
    m << "max_cell_risk = " << max_cell_risk << " must be in (0, 1]";
  }
  if (m.str().empty() &&
      !(obstacle_occupancy_threshold > 0.0 && obstacle_occupancy_threshold <= 1.0)) {
    m << "obstacle_occupancy_threshold = " << obstacle_occupancy_threshold << " must be in (0, 1]";
  }
  if (m.str().empty() && altitude_2d_in_meters >= max_altitude_in_meters) {
    m << "altitude_2d_in_meters = " << altitude_2d_in_meters
      << " must be below max_altitude_in_meters = " << max_altitude_in_meters;
  }
  if (m.str().empty() && max_altitude_in_meters < cell_size_in_meters) {
    m << "max_altitude_in_meters = " << max_altitude_in_meters
      << " must allow at least one layer of cell_size_in_meters = " << cell_size_in_meters;
  }
  if (!m.str().empty()) {
    if (error) *error = m.str();
    return false;
  }
  std::string prior_error;
  if (!height_prior.IsValid(&prior_error)) {
    if (error) *error = "height_prior: " + prior_error;
    return false;
  }
  return true;
}

StrategyConfig MakeStrategy(Strategy strategy, const StrategyParameters& p) {
  StrategyConfig c;
  c.strategy = strategy;
  c.num_layers = static_cast<int>(std::floor(p.max_altitude_in_meters / p.cell_size_in_meters));
  c.cost.horizontal_cost_per_meter = p.horizontal_cost_per_meter;
  c.cost.up_cost_per_meter = p.up_cost_per_meter;
  c.cost.down_cost_per_meter = p.down_cost_per_meter;
  c.cost.risk_weight = 0.0;
  c.cost.max_cell_risk = p.obstacle_occupancy_threshold;
  c.risk.neighbour_risk = 0.0;
  c.risk.neighbourhood = Neighbourhood::k6;
  c.risk.height_prior = HeightPrior::Zero();
  c.risk.ground_is_occupied = false;
  c.graph = GraphKind::kCell;
  switch (strategy) {
    case Strategy::k2D:
      c.single_layer = true;
      c.layer = static_cast<int>(std::floor(p.altitude_2d_in_meters / p.cell_size_in_meters));
      break;
    case Strategy::k3D:
      break;
    case Strategy::kSmooth:
      c.cost.turn = TurnCosts::Quadratic(p.smooth_factor / 16.0);
      c.graph = GraphKind::kPose;
      [[fallthrough]];
    case Strategy::kPrior:
      c.risk.height_prior = p.height_prior;
      [[fallthrough]];
    case Strategy::kRisk:
      c.cost.risk_weight = p.risk_weight;
      c.cost.max_cell_risk = p.max_cell_risk;
      c.risk.neighbour_risk = p.neighbour_risk;
      c.risk.ground_is_occupied = true;
      break;
  }
  return c;
}

std::string StrategyConfig::Describe() const {
  std::ostringstream s;
  s << EnumToString(strategy) << ": layers " << (single_layer ? 1 : num_layers);
  if (single_layer) s << " (layer " << layer << ")";
  s << ", c_h " << cost.horizontal_cost_per_meter << ", c_u " << cost.up_cost_per_meter << ", c_d "
    << cost.down_cost_per_meter << ", lambda " << cost.risk_weight << ", ceiling "
    << cost.max_cell_risk << ", p_n " << risk.neighbour_risk << ", prior [";
  for (std::size_t i = 0; i < risk.height_prior.probability.size(); ++i) {
    s << (i ? " " : "") << risk.height_prior.probability[i];
  }
  s << "], turn 45/90/135/180 " << cost.turn.deg45 << "/" << cost.turn.deg90 << "/"
    << cost.turn.deg135 << "/" << cost.turn.deg180 << ", graph " << EnumToString(graph);
  return s.str();
}

}  // namespace riskplan::sim
