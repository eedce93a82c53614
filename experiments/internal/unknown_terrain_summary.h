// The unknown-terrain experiment's summary step (experiments/unknown_terrain_summary.cc), declared
// for its Experiment entry in unknown_terrain_experiment.cc (experiments-internal).
#pragma once

#include "riskplan/framework/experiment.h"

namespace riskplan::experiments {

SummaryOutput SummariseUnknownTerrain(const SummaryInput& input);

}  // namespace riskplan::experiments
