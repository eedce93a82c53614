// Named presets of the cost and risk models, the one place where a preset name given on the
// command line (`riskplan plan --cost / --risk-preset`) or from Python (`riskplan.plan(cost=...,
// risk=...)`) becomes options. Single values are overridden afterwards by the caller.
#pragma once

#include <string>
#include <string_view>

#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan {

// "distance" (unit costs, no risk or turn costs, max cell risk 0.5) or "reference" (PX4
// global_planner: c_u 5, c_d 1, lambda 500, turns 20 k^2 for k steps of 45 degrees, switch 3,
// max cell risk 0.2).
inline constexpr std::string_view kCostPresetNames = "distance, reference";
inline bool CostModelFromPresetName(const std::string& name, CostModelOptions* out,
                                    std::string* error) {
  if (name == "distance") {
    *out = CostModelOptions::Distance();
  } else if (name == "reference") {
    *out = CostModelOptions::Reference();
  } else {
    if (error)
      *error = "unknown cost preset '" + name + "' (valid: " + std::string(kCostPresetNames) + ")";
    return false;
  }
  return true;
}

// "occupancy": a cell's risk is its occupancy probability alone (RiskModelOptions' defaults: no
// neighbourhood term, height prior zero for never-observed cells); "thesis" and "reference": the
// cell-risk formula's presets (planners/risk_model.h, docs/risk_model.md).
inline constexpr std::string_view kRiskPresetNames = "occupancy, thesis, reference";
inline bool RiskModelFromPresetName(const std::string& name, RiskModelOptions* out,
                                    std::string* error) {
  if (name == "occupancy") {
    *out = RiskModelOptions{};
  } else if (name == "thesis") {
    *out = RiskModelOptions::Thesis();
  } else if (name == "reference") {
    *out = RiskModelOptions::Reference();
  } else {
    if (error) {
      *error = "unknown risk preset '" + name + "' (valid: " + std::string(kRiskPresetNames) + ")";
    }
    return false;
  }
  return true;
}

}  // namespace riskplan
