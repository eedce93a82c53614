// The fitted parameters as a YAML file the planner reads: the calibrated subset of
// RiskModelOptions, plus the fit's metadata under `fit:` (ignored by the loader).
//
//   # comments: how the file was made
//   neighbour_risk: 0.0102
//   obstacle_clearance: true        # written when the planner form has it
//   height_prior:
//     min_altitude_in_meters: [0, 10]
//     probability: [0.0198, 0.0051]
//   fit:
//     model: default
//     status: converged
//     log_likelihood: -1234.5
//     aic: 2475.0
//     parameters:
//       - {name: neighbour_risk, status: estimated, estimate: 0.0102, standard_error: 0.0011,
//          lower_95: 0.0080, upper_95: 0.0124, interval: wald-pearson}
//     ...
#pragma once

#include <string>
#include <vector>

#include "riskplan/calibration/risk_fit.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan::calibration {

inline constexpr int kRiskParamsFormatVersion = 1;

struct RiskParamsProvenance {
  std::string command_line;         // how the fit was run
  std::vector<std::string> inputs;  // log files
  std::string git_revision;
  std::string created_utc;  // ISO 8601
};

// The YAML text; false (and *error) without a usable estimate. Parameters that are not identifiable
// take `fallback`'s values and say so in comments and in fit.parameters[].status.
bool RiskParamsToYaml(const FitSummary& fit, const RiskModelOptions& fallback,
                      const RiskParamsProvenance& provenance, std::string* yaml,
                      std::string* error);

// RiskParamsToYaml, written atomically (temporary + rename). Nothing is written when the fit has
// no usable estimate.
bool WriteRiskParams(const std::string& path, const FitSummary& fit,
                     const RiskModelOptions& fallback, const RiskParamsProvenance& provenance,
                     std::string* error);

// Reads neighbour_risk and height_prior (both optional, at least one present), and the optional
// risk_scale and obstacle_clearance, into *options;
// the other fields of *options are untouched, and *options is untouched on failure. Unknown
// top-level keys (other than `fit`) are errors. Errors name the file and line ("path:line: ...").
bool LoadRiskParams(const std::string& path, RiskModelOptions* options, std::string* error);

}  // namespace riskplan::calibration
