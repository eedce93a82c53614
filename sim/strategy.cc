#include "riskplan/sim/strategy.h"

#include <cmath>
#include <sstream>

#include "riskplan/core/option_checks.h"

namespace riskplan::sim {
namespace {

// "reference", "thesis" or "occupancy" (2d, 3d), from the formula's switches.
const char* RiskFormulaName(const RiskModelOptions& m) {
  if (m.neighbour_term == NeighbourTerm::kSingleRisk) return "reference";
  if (m.neighbour_risk > 0.0 || m.height_prior.probability != HeightPrior::Zero().probability)
    return "thesis";
  return "occupancy";
}

}  // namespace

bool StrategyParameters::IsValid(std::string* error) const {
  std::ostringstream m;
  RequirePositive(m, "cell_size_in_meters", cell_size_in_meters);
  RequirePositive(m, "max_altitude_in_meters", max_altitude_in_meters);
  RequireNonNegative(m, "altitude_2d_in_meters", altitude_2d_in_meters);
  RequirePositive(m, "horizontal_cost_per_meter", horizontal_cost_per_meter);
  RequirePositive(m, "up_cost_per_meter", up_cost_per_meter);
  RequirePositive(m, "down_cost_per_meter", down_cost_per_meter);
  RequireNonNegative(m, "risk_weight", risk_weight);
  RequireNonNegative(m, "neighbour_risk", neighbour_risk);
  RequirePositive(m, "risk_scale", risk_scale);
  RequireNonNegative(m, "smooth_factor", smooth_factor);
  RequireNonNegative(m, "vertical_switch_cost", vertical_switch_cost);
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
  if (!FinishOptionChecks(m, error)) return false;
  std::string prior_error;
  if (!height_prior.IsValid(&prior_error)) {
    if (error) *error = "height_prior: " + prior_error;
    return false;
  }
  return true;
}

StrategyParameters StrategyParameters::ForPresets(RiskPreset risk, CostPreset cost) {
  StrategyParameters p;
  p.risk_preset = risk;
  p.cost_preset = cost;
  const RiskModelOptions model = RiskModelOptions::ForPreset(risk);
  p.neighbour_risk = model.neighbour_risk;
  p.height_prior = model.height_prior;
  if (cost == CostPreset::kThesisEra) {
    p.up_cost_per_meter = 3.0;
    p.smooth_factor = 10.0;
    p.vertical_switch_cost = 1.0;
  } else {
    p.up_cost_per_meter = 5.0;
    p.smooth_factor = 20.0;
    p.vertical_switch_cost = 3.0;
  }
  return p;
}

RiskModelOptions StrategyParameters::RiskModel() const {
  RiskModelOptions m = RiskModelOptions::ForPreset(risk_preset);
  m.neighbour_risk = neighbour_risk;
  m.height_prior = height_prior;
  m.risk_scale = risk_scale;
  m.obstacle_clearance = obstacle_clearance;
  return m;
}

namespace {

// The mean of the priors own() reads over the layers above the lowest (the ground's layer in
// both presets): `risk`'s prior without altitude dependence.
double FlatPrior(const RiskModelOptions& m, int num_layers, double cell) {
  const CellRiskFormula f(m, GridGeometry(1, 1, num_layers, cell, Point3{0, 0, 0}));
  if (num_layers == 1) return f.PriorOfLayer(0);
  double sum = 0.0;
  for (int z = 1; z < num_layers; ++z) sum += f.PriorOfLayer(z);
  return sum / (num_layers - 1);
}

}  // namespace

StrategyConfig MakeStrategy(Strategy strategy, const StrategyParameters& p) {
  StrategyConfig c;
  c.strategy = strategy;
  c.num_layers = static_cast<int>(std::floor(p.max_altitude_in_meters / p.cell_size_in_meters));
  c.cost.horizontal_cost_per_meter = p.horizontal_cost_per_meter;
  c.cost.up_cost_per_meter = p.up_cost_per_meter;
  c.cost.down_cost_per_meter = p.down_cost_per_meter;
  c.cost.risk_weight = 0.0;
  c.cost.max_cell_risk = p.obstacle_occupancy_threshold;
  c.graph = GraphKind::kCell;
  const RiskModelOptions model = p.RiskModel();
  // 2d, 3d: occupancy alone, obstacles (as the preset defines them) above the ceiling.
  c.risk = RiskModelOptions{};
  c.risk.hits_are_obstacles = model.hits_are_obstacles;
  c.risk.obstacle_floor = true;
  switch (strategy) {
    case Strategy::k2D:
      c.single_layer = true;
      c.layer = static_cast<int>(std::floor(p.altitude_2d_in_meters / p.cell_size_in_meters));
      break;
    case Strategy::k3D:
      break;
    case Strategy::kSmooth:
      c.cost.turn = TurnCosts::Quadratic(p.smooth_factor);
      c.cost.turn.vertical_switch = p.vertical_switch_cost;
      c.graph = GraphKind::kPose;
      [[fallthrough]];
    case Strategy::kPrior:
    case Strategy::kRisk:
      // lambda = crash cost x crash hazard per unit of risk: lambda * r = cost x expected crashes.
      c.cost.risk_weight = p.risk_weight * p.risk_scale;
      c.cost.max_cell_risk = p.max_cell_risk;
      c.risk = model;
      if (strategy == Strategy::kRisk) {
        c.risk.height_prior =
            HeightPrior::Uniform(FlatPrior(model, c.num_layers, p.cell_size_in_meters));
      }
      break;
  }
  return c;
}

std::string StrategyConfig::Describe() const {
  std::ostringstream s;
  s << EnumToString(strategy) << ": risk formula " << RiskFormulaName(risk) << ", layers "
    << (single_layer ? 1 : num_layers);
  if (single_layer) s << " (layer " << layer << ")";
  s << ", c_h " << cost.horizontal_cost_per_meter << ", c_u " << cost.up_cost_per_meter << ", c_d "
    << cost.down_cost_per_meter << ", lambda " << cost.risk_weight << ", ceiling "
    << cost.max_cell_risk << ", p_n " << risk.neighbour_risk << ", explore penalty "
    << risk.explore_penalty << (risk.obstacle_clearance ? ", clearance" : "") << ", prior [";
  for (std::size_t i = 0; i < risk.height_prior.probability.size(); ++i) {
    s << (i ? " " : "") << risk.height_prior.probability[i];
  }
  s << "], turn 45/90/135/180 " << cost.turn.deg45 << "/" << cost.turn.deg90 << "/"
    << cost.turn.deg135 << "/" << cost.turn.deg180 << ", switch " << cost.turn.vertical_switch
    << ", graph " << EnumToString(graph);
  return s.str();
}

}  // namespace riskplan::sim
