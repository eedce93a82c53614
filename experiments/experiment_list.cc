// The registry of `riskplan experiment` (experiment_list.h).
#include "riskplan/experiments/experiment_list.h"

#include <algorithm>

namespace riskplan::experiments {

const std::vector<Experiment>& AllExperiments() {
  static const std::vector<Experiment> all = [] {
    std::vector<Experiment> list{
        MakeSelfTestExperiment(),       MakeCalibrationExperiment(), MakeRiskBoundsExperiment(),
        MakeAltitudeExperiment(),       MakeHeuristicsExperiment(),  MakeBidirectionalExperiment(),
        MakeStrategiesExperiment(),     MakeLatencyExperiment(),     MakeVisualExperiment(),
        MakeUnknownTerrainExperiment(),
    };
    std::sort(list.begin(), list.end(),
              [](const Experiment& a, const Experiment& b) { return a.name < b.name; });
    return list;
  }();
  return all;
}

const Experiment* FindExperiment(const std::string& name) {
  for (const Experiment& experiment : AllExperiments()) {
    if (experiment.name == name) return &experiment;
  }
  return nullptr;
}

}  // namespace riskplan::experiments
