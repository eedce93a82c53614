#include "riskplan/maps/sensor_model.h"

#include <octomap/OcTree.h>

#include <sstream>

#include "riskplan/core/option_checks.h"

namespace riskplan::maps {

SensorModelOptions SensorModelOptions::OctoMapDefault() { return SensorModelOptions{}; }

SensorModelOptions SensorModelOptions::Reference() {
  SensorModelOptions o;
  o.probability_hit = 0.9;
  o.probability_miss = 0.45;
  o.clamping_min = 0.01;
  o.clamping_max = 0.99;
  return o;
}

SensorModelOptions SensorModelOptions::GroundTruth() {
  SensorModelOptions o;
  o.clamping_min = 0.001;
  o.clamping_max = 0.999;
  return o;
}

bool SensorModelOptions::FromPresetName(const std::string& name, SensorModelOptions* out,
                                        std::string* error) {
  if (name == "octomap") {
    *out = OctoMapDefault();
  } else if (name == "reference") {
    *out = Reference();
  } else if (name == "ground-truth") {
    *out = GroundTruth();
  } else {
    if (error) {
      *error = "unknown sensor model '" + name + "' (valid: octomap, reference, ground-truth)";
    }
    return false;
  }
  return true;
}

bool SensorModelOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  auto open_unit = [](double p) { return p > 0.0 && p < 1.0; };
  if (!open_unit(probability_hit) || !(probability_hit > 0.5)) {
    msg << "probability_hit = " << probability_hit << " must be in (0.5, 1)";
  } else if (!open_unit(probability_miss) || !(probability_miss < 0.5)) {
    msg << "probability_miss = " << probability_miss << " must be in (0, 0.5)";
  } else if (!open_unit(clamping_min)) {
    msg << "clamping_min = " << clamping_min << " must be in (0, 1)";
  } else if (!open_unit(clamping_max) || !(clamping_max > clamping_min)) {
    msg << "clamping_max = " << clamping_max << " must be in (clamping_min, 1)";
  } else if (!open_unit(occupancy_threshold)) {
    msg << "occupancy_threshold = " << occupancy_threshold << " must be in (0, 1)";
  }
  return FinishOptionChecks(msg, error);
}

void SensorModelOptions::ApplyTo(octomap::OcTree* tree) const {
  tree->setProbHit(probability_hit);
  tree->setProbMiss(probability_miss);
  tree->setClampingThresMin(clamping_min);
  tree->setClampingThresMax(clamping_max);
  tree->setOccupancyThres(occupancy_threshold);
}

}  // namespace riskplan::maps
