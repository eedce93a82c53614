// Planner strategies as named configurations: the five of the thesis's fig. 6.2, each a risk model
// for the map plus a cost model for the search. The search algorithm is chosen separately
// (sim/replanning.h). Two presets set the numbers (docs/risk_model.md):
//
//   risk preset  reference (default): PX4-Avoidance global_planner's per-cell risk (p_n 1, explore
//                penalty 0.005, posterior with the prior, cells ever hit are obstacles, centre +
//                6 faces, the ground at risk 1) with its sensor model (hit 0.9, miss 0.45,
//                clamping 0.01-0.99);
//                thesis: ch. 5.1.3 literally (occupancy + p_n 0.1 x the neighbours' occupancy, the
//                prior for unknown cells) with OctoMap's default sensor model.
//   cost preset  2017 (default): c_u 5, smooth factor 20, horizontal/vertical switch 3 (the
//                reference's effective defaults); thesis-era: c_u 3, smooth factor 10, switch 1.
//                Both: c_h 1, c_d 1, lambda 500, risk ceiling 0.2, 1 m cells, up to 10 m.
//
//   2d      one layer at 2 m altitude (the layer containing 2 m: cells 2-3 m, flown at 2.5 m);
//           distance only; a cell is illegal when it is an obstacle (occupancy > 0.5, or ever hit
//           under the reference preset).
//   3d      every layer below the maximum altitude; distance only (c_h, c_u, c_d); obstacles
//           illegal.
//   risk    3d + lambda * R_E with the preset's cell risk and the risk ceiling; every unknown cell
//           has the same prior, the preset's height prior averaged over the layers above the
//           ground: no altitude dependence.
//   prior   risk with the height prior by altitude.
//   smooth  prior + turn costs: f(k x 45 deg) = smooth_factor k^2 (20, 80, 180, 320 at factor 20)
//           and the horizontal/vertical switch; needs the pose-lifted graph.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "riskplan/core/enum_names.h"
#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/planner.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan::sim {

enum class Strategy { k2D, k3D, kRisk, kPrior, kSmooth };
enum class CostPreset { kThesisEra, k2017 };

}  // namespace riskplan::sim

namespace riskplan {
template <>
struct EnumNames<sim::Strategy> {
  static constexpr std::array<std::pair<sim::Strategy, std::string_view>, 5> kNames{
      {{sim::Strategy::k2D, "2d"},
       {sim::Strategy::k3D, "3d"},
       {sim::Strategy::kRisk, "risk"},
       {sim::Strategy::kPrior, "prior"},
       {sim::Strategy::kSmooth, "smooth"}}};
};
template <>
struct EnumNames<sim::CostPreset> {
  static constexpr std::array<std::pair<sim::CostPreset, std::string_view>, 2> kNames{
      {{sim::CostPreset::kThesisEra, "thesis-era"}, {sim::CostPreset::k2017, "2017"}}};
};
}  // namespace riskplan

namespace riskplan::sim {

// The knobs the strategies share; the defaults are ForPresets(kReference, k2017).
struct StrategyParameters {
  RiskPreset risk_preset = RiskPreset::kReference;
  CostPreset cost_preset = CostPreset::k2017;
  double cell_size_in_meters = 1.0;
  // The planning grid spans [ground, max_altitude); 3-D strategies may use every layer.
  double max_altitude_in_meters = 10.0;
  // The 2d strategy's layer is the one containing this altitude.
  double altitude_2d_in_meters = 2.0;
  double horizontal_cost_per_meter = 1.0;
  double up_cost_per_meter = 5.0;
  double down_cost_per_meter = 1.0;
  // The stated cost of one crash, in cost units (metres of flight): lambda at risk_scale 1.
  double risk_weight = 500.0;
  // Crash hazard per unit of cell risk (RiskModelOptions::risk_scale, e.g. fitted). The risk
  // strategies fly lambda = risk_weight * risk_scale: a cell of risk r costs risk_weight times
  // its expected crashes. The ceiling and the obstacle floor act on r and ignore it.
  double risk_scale = 1.0;
  double neighbour_risk = 1.0;                // p_n
  double max_cell_risk = 0.2;                 // risk, prior, smooth
  double obstacle_occupancy_threshold = 0.5;  // 2d, 3d: the ceiling on occupancy alone
  // risk, prior, smooth: RiskModelOptions::obstacle_clearance, whatever the preset says.
  bool obstacle_clearance = false;
  // f(k x 45 deg) = smooth_factor k^2 (TurnCosts::Quadratic).
  double smooth_factor = 20.0;
  double vertical_switch_cost = 3.0;
  HeightPrior height_prior = HeightPrior::Reference();

  // The presets' values (file comment); every field above is set.
  static StrategyParameters ForPresets(RiskPreset risk, CostPreset cost);
  // The cell-risk formula these parameters give for the map (before the strategy's choices).
  RiskModelOptions RiskModel() const;
  bool IsValid(std::string* error) const;
};

struct StrategyConfig {
  Strategy strategy = Strategy::kSmooth;
  RiskModelOptions risk;  // for the map (maps::RiskOcTree)
  CostModelOptions cost;  // for the search
  // The graph non-staged planners search: kPose when turns cost something, else kCell (10 moves).
  GraphKind graph = GraphKind::kCell;
  // 2d: plan on this single layer only (a one-layer view of the map).
  bool single_layer = false;
  int layer = 0;
  int num_layers = 10;  // of the planning grid

  std::string Describe() const;  // one line, for logs
};

StrategyConfig MakeStrategy(Strategy strategy, const StrategyParameters& parameters);

}  // namespace riskplan::sim
