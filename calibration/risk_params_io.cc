#include "riskplan/calibration/risk_params_io.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/input_file.h"

namespace riskplan::calibration {
namespace {

// Round-trip precision for values, YAML's .nan for missing ones.
std::string Num(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::string List(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + Num(v[i]);
  return out + "]";
}

// A double-quoted YAML scalar.
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string Where(const std::string& path, const YAML::Mark& mark) {
  return path + ":" + std::to_string(mark.line + 1);
}

// A finite number at `node`; else "path:line: field: 'text' is not a number".
bool ReadNumber(const std::string& path, const YAML::Node& node, const std::string& field,
                double* value, std::string* error) {
  std::string problem;
  if (!node.IsScalar()) {
    problem = "must be a number";
  } else {
    try {
      *value = node.as<double>();
      if (!std::isfinite(*value)) problem = "'" + node.Scalar() + "' must be finite";
    } catch (const YAML::Exception&) {
      problem = "'" + node.Scalar() + "' is not a number";
    }
  }
  if (problem.empty()) return true;
  if (error) *error = Where(path, node.Mark()) + ": " + field + ": " + problem;
  return false;
}

}  // namespace

bool RiskParamsToYaml(const FitSummary& fit, const RiskModelOptions& fallback,
                      const RiskParamsProvenance& provenance, std::string* yaml,
                      std::string* error) {
  RiskModelOptions fitted;
  std::vector<std::string> notes;
  if (!ToRiskModelOptions(fit, fallback, &fitted, &notes, error)) return false;
  std::ostringstream out;
  out << "# riskplan risk-model parameters fitted by maximum likelihood (calibration/README.md).\n"
      << "# Read by calibration::LoadRiskParams; the planner uses neighbour_risk, risk_scale, "
         "obstacle_clearance and height_prior,\n"
      << "# everything under fit: is metadata.\n";
  for (const std::string& n : notes) out << "# NOTE: " << n << "\n";
  out << "neighbour_risk: " << Num(fitted.neighbour_risk) << "\n";
  if (fit.Find("risk_scale") != nullptr) {
    // Crash hazard per unit of risk: the planner flies lambda = crash cost x risk_scale.
    out << "risk_scale: " << Num(fitted.risk_scale) << "\n";
  }
  // The hard rule the fit never touches, written so that the planner flies the parameters with it.
  if (fitted.obstacle_clearance) out << "obstacle_clearance: true\n";
  out << "height_prior:\n";
  out << "  min_altitude_in_meters: " << List(fitted.height_prior.min_altitude_in_meters) << "\n";
  out << "  probability: " << List(fitted.height_prior.probability) << "\n";
  out << "fit:\n";
  out << "  format: " << kRiskParamsFormatVersion << "\n";
  out << "  model: " << EnumToString(fit.options.model) << "\n";
  out << "  status: " << EnumToString(fit.status) << "\n";
  if (!fit.message.empty()) out << "  message: " << Quote(fit.message) << "\n";
  out << "  log_likelihood: " << Num(fit.log_likelihood) << "\n";
  out << "  aic: " << Num(fit.aic) << "\n";
  out << "  log_prior: " << Num(fit.log_prior) << "\n";
  out << "  fitted_parameters: " << fit.num_fitted_parameters << "\n";
  out << "  rows: " << fit.rows << "\n";
  out << "  traversals: " << fit.traversals << "\n";
  out << "  crashes: " << fit.crashes << "\n";
  out << "  unexplainable_crashes: " << fit.unexplainable_crashes << "\n";
  out << "  confidence_level: 0.95\n";
  out << "  parameters:\n";
  for (const ParameterEstimate& p : fit.parameters) {
    out << "    - name: " << Quote(p.name) << "\n";
    out << "      status: " << EnumToString(p.status) << "\n";
    out << "      estimate: " << Num(p.estimate) << "\n";
    out << "      standard_error: " << Num(p.standard_error) << "\n";
    out << "      lower_95: " << Num(p.lower_95) << "\n";
    out << "      upper_95: " << Num(p.upper_95) << "\n";
    out << "      interval: " << Quote(p.interval_method) << "\n";
    if (!p.note.empty()) out << "      note: " << Quote(p.note) << "\n";
  }
  const FitOptions& o = fit.options;
  out << "  options:\n";
  out << "    band_min_altitude_in_meters: " << List(o.band_min_altitude_in_meters) << "\n";
  out << "    max_hazard: " << Num(o.max_hazard) << "\n";
  out << "    prior_log_sd: " << Num(o.prior_log_sd) << "\n";
  out << "    min_crashes: " << o.min_crashes << "\n";
  if (o.model == RiskFitModel::kPlanner) {
    out << "    planner_neighbour_risk: " << Num(o.planner_form.neighbour_risk) << "\n";
    out << "    planner_explore_penalty: " << Num(o.planner_form.explore_penalty) << "\n";
    out << "    planner_height_prior: " << List(o.planner_form.height_prior.probability) << "\n";
  }
  out << "    max_occupancy_scale: " << Num(o.max_occupancy_scale) << "\n";
  out << "    max_num_iterations: " << o.max_num_iterations << "\n";
  out << "    function_tolerance: " << Num(o.function_tolerance) << "\n";
  out << "    gradient_tolerance: " << Num(o.gradient_tolerance) << "\n";
  out << "    parameter_tolerance: " << Num(o.parameter_tolerance) << "\n";
  out << "    at_bound_tolerance: " << Num(o.at_bound_tolerance) << "\n";
  out << "  solver: " << Quote(fit.solver_brief_report) << "\n";
  out << "  provenance:\n";
  out << "    command_line: " << Quote(provenance.command_line) << "\n";
  out << "    git_revision: " << Quote(provenance.git_revision) << "\n";
  out << "    created_utc: " << Quote(provenance.created_utc) << "\n";
  out << "    inputs: [";
  for (std::size_t i = 0; i < provenance.inputs.size(); ++i) {
    out << (i ? ", " : "") << Quote(provenance.inputs[i]);
  }
  out << "]\n";
  *yaml = out.str();
  return true;
}

bool WriteRiskParams(const std::string& path, const FitSummary& fit,
                     const RiskModelOptions& fallback, const RiskParamsProvenance& provenance,
                     std::string* error) {
  std::string yaml;
  if (!RiskParamsToYaml(fit, fallback, provenance, &yaml, error)) {
    if (error) *error = path + ": not written: " + *error;
    return false;
  }
  return WriteFileAtomically(path, yaml, error);
}

bool LoadRiskParams(const std::string& path, RiskModelOptions* options, std::string* error) {
  YAML::Node root;
  try {
    std::string text;
    if (!ReadInputFile(path, &text, error)) return false;
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    if (error) *error = Where(path, e.mark) + ": " + e.msg;
    return false;
  }
  if (!root.IsMap()) {
    if (error) *error = path + ":1: expected a mapping with neighbour_risk and/or height_prior";
    return false;
  }
  RiskModelOptions out = *options;
  bool any = false;
  try {
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      const YAML::Node& value = kv.second;
      if (key == "fit") continue;
      if (key == "neighbour_risk") {
        if (!value.IsScalar()) {
          if (error) *error = Where(path, value.Mark()) + ": neighbour_risk must be a number";
          return false;
        }
        if (!ReadNumber(path, value, "neighbour_risk", &out.neighbour_risk, error)) return false;
        any = true;
      } else if (key == "risk_scale") {
        if (!value.IsScalar()) {
          if (error) *error = Where(path, value.Mark()) + ": risk_scale must be a number";
          return false;
        }
        if (!ReadNumber(path, value, "risk_scale", &out.risk_scale, error)) return false;
        if (!(out.risk_scale > 0.0)) {
          if (error) *error = Where(path, value.Mark()) + ": risk_scale must be > 0";
          return false;
        }
      } else if (key == "obstacle_clearance") {
        bool on = false;
        if (!value.IsScalar() || !YAML::convert<bool>::decode(value, on)) {
          if (error)
            *error = Where(path, value.Mark()) + ": obstacle_clearance must be true or false";
          return false;
        }
        out.obstacle_clearance = on;
      } else if (key == "height_prior") {
        if (!value.IsMap()) {
          if (error) {
            *error = Where(path, value.Mark()) +
                     ": height_prior must be a mapping {min_altitude_in_meters: [...], "
                     "probability: [...]}";
          }
          return false;
        }
        HeightPrior prior;
        prior.min_altitude_in_meters.clear();
        prior.probability.clear();
        bool have_altitudes = false;
        bool have_probability = false;
        for (const auto& field : value) {
          const std::string name = field.first.as<std::string>();
          std::vector<double>* target = nullptr;
          if (name == "min_altitude_in_meters") {
            target = &prior.min_altitude_in_meters;
            have_altitudes = true;
          } else if (name == "probability") {
            target = &prior.probability;
            have_probability = true;
          } else {
            if (error) {
              *error = Where(path, field.first.Mark()) + ": unknown key height_prior." + name +
                       " (valid: min_altitude_in_meters, probability)";
            }
            return false;
          }
          if (!field.second.IsSequence()) {
            if (error)
              *error = Where(path, field.second.Mark()) + ": height_prior." + name +
                       " must be a list of numbers";
            return false;
          }
          for (const auto& v : field.second) {
            double number = 0.0;
            if (!ReadNumber(path, v, "height_prior." + name, &number, error)) return false;
            target->push_back(number);
          }
        }
        if (!have_altitudes || !have_probability) {
          if (error) {
            *error = Where(path, value.Mark()) +
                     ": height_prior needs both min_altitude_in_meters and probability";
          }
          return false;
        }
        std::string why;
        if (!prior.IsValid(&why)) {
          if (error) *error = Where(path, value.Mark()) + ": " + why;
          return false;
        }
        out.height_prior = prior;
        any = true;
      } else {
        if (error) {
          *error = Where(path, kv.first.Mark()) + ": unknown key '" + key +
                   "' (valid: neighbour_risk, risk_scale, obstacle_clearance, height_prior, fit)";
        }
        return false;
      }
    }
  } catch (const YAML::Exception& e) {
    if (error) *error = Where(path, e.mark) + ": " + e.msg;
    return false;
  }
  if (!any) {
    if (error) *error = path + ":1: neither neighbour_risk nor height_prior is set";
    return false;
  }
  std::string why;
  if (!out.IsValid(&why)) {
    if (error) *error = path + ": " + why;
    return false;
  }
  *options = out;
  return true;
}

}  // namespace riskplan::calibration
