// Shared by the strategies experiment's runs (strategies_experiment.cc) and its summary
// (strategies_summary.cc) (experiments-internal).
#pragma once

#include "riskplan/framework/experiment.h"
#include "riskplan/sim/strategy.h"

namespace riskplan::experiments {

// The five strategies of thesis fig. 6.2, in the order of its bars.
inline constexpr sim::Strategy kStrategies[] = {sim::Strategy::k2D, sim::Strategy::k3D,
                                                sim::Strategy::kRisk, sim::Strategy::kPrior,
                                                sim::Strategy::kSmooth};

SummaryOutput SummariseStrategies(const SummaryInput& input);

}  // namespace riskplan::experiments
