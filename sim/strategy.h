// Planner strategies as named configurations: the five of the thesis's fig. 6.2, each a risk model
// for the map plus a cost model for the search, built on the reference implementation's effective
// defaults (design.md section 3: up 5, down 1, lambda 500, smooth factor 20, risk ceiling 0.2,
// 1 m cells, maximum altitude 10 m). The search algorithm is chosen separately (sim/replanning.h).
//
//   2d      one layer at 2 m altitude (the layer containing 2 m: cells 2-3 m, flown at 2.5 m);
//           distance only; a cell is illegal when its occupancy exceeds 0.5 (known obstacle).
//   3d      every layer below the maximum altitude (10 m); distance only (c_h 1, c_u 5, c_d 1);
//           occupancy > 0.5 illegal.
//   risk    3d + lambda * R_E (lambda 500) with the neighbourhood term p_n (6-neighbourhood, the
//           ground counts as occupied) and the risk ceiling 0.2; unknown space carries no risk.
//   prior   risk + the reference's height prior for unknown cells (by metre: 1.0, 0.2, 0.133, 0.1,
//           0.083, 0.05, 0.033, 0.025, 0.0166, 0.0125, then 0.001).
//   smooth  prior + turn costs (the reference's: quadratic, f(45 deg) = 20 / 16 ... f(180) = 20,
//           a horizontal/vertical switch as 90 degrees); needs the pose-lifted graph.
//
// p_n. The reference uses p_n = 1, which with its explore penalty (x0.005 on the risk of unknown
// and seen-free cells) leaves observed free space legal. Our risk model has no explore penalty,
// so a free cell's risk is its clamped occupancy plus p_n times that of its neighbours: with
// p_n = 1 every cell beside a barely observed one would exceed the 0.2 ceiling. The default here
// is p_n = 0.1: a cell beside one wall voxel costs about lambda * 0.1 = 50 (a detour of up to 50 m
// is preferred) and stays legal; one in a corner (two walls) does not. The calibration module
// fits p_n from flight logs.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "planners/cost_model.h"
#include "planners/enum_names.h"
#include "planners/planner.h"
#include "planners/risk_model.h"

namespace riskplan::sim {

enum class Strategy { k2D, k3D, kRisk, kPrior, kSmooth };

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
}  // namespace riskplan

namespace riskplan::sim {

// The knobs the strategies share, with the reference's values.
struct StrategyParameters {
  double cell_size_in_meters = 1.0;
  // The planning grid spans [ground, max_altitude); 3-D strategies may use every layer.
  double max_altitude_in_meters = 10.0;
  // The 2d strategy's layer is the one containing this altitude.
  double altitude_2d_in_meters = 2.0;
  double horizontal_cost_per_meter = 1.0;
  double up_cost_per_meter = 5.0;
  double down_cost_per_meter = 1.0;
  double risk_weight = 500.0;                 // lambda
  double neighbour_risk = 0.1;                // p_n (see the file comment)
  double max_cell_risk = 0.2;                 // risk, prior, smooth
  double obstacle_occupancy_threshold = 0.5;  // 2d, 3d: the ceiling on occupancy alone
  // f(45 deg) = smooth_factor / 16, ..., f(180 deg) = smooth_factor (TurnCosts::Quadratic).
  double smooth_factor = 20.0;
  HeightPrior height_prior = HeightPrior::Reference();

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
