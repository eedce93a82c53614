// Every experiment of `riskplan experiment`, one factory per experiments/<name>_experiment.cc.
// Add a line here and one in experiment_list.cc.
#pragma once

#include "riskplan/framework/experiment.h"

namespace riskplan::experiments {

Experiment MakeSelfTestExperiment();        // selftest_experiment.cc: the framework's own check
Experiment MakeCalibrationExperiment();     // calibration_experiment.cc: closing the loop
Experiment MakeRiskBoundsExperiment();      // risk_bounds_experiment.cc: thesis fig. 3.6, 3.7
Experiment MakeAltitudeExperiment();        // altitude_experiment.cc: thesis fig. 6.3
Experiment MakeHeuristicsExperiment();      // heuristics_experiment.cc: thesis fig. 6.7-6.9
Experiment MakeBidirectionalExperiment();   // bidirectional_experiment.cc: thesis fig. 6.10, 6.11
Experiment MakeStrategiesExperiment();      // strategies_experiment.cc: thesis fig. 6.2
Experiment MakeLatencyExperiment();         // latency_experiment.cc: replanning latency
Experiment MakeVisualExperiment();          // visual_experiment.cc: thesis fig. 6.4-6.6
Experiment MakeUnknownTerrainExperiment();  // unknown_terrain_experiment.cc: unknown terrain

}  // namespace riskplan::experiments
