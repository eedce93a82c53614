#include <cmath>
#include <sstream>

#include "riskplan/core/option_checks.h"
#include "riskplan/planners/staged_pipeline.h"

namespace riskplan {

bool PipelineOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (alpha_schedule.empty()) {
    msg << "alpha_schedule is empty; give at least one alpha >= 1";
  }
  for (std::size_t i = 0; i < alpha_schedule.size() && msg.str().empty(); ++i) {
    const double a = alpha_schedule[i];
    if (!(std::isfinite(a) && a >= 1.0)) {
      msg << "alpha_schedule[" << i << "] = " << a << " must be finite and >= 1";
    } else if (i > 0 && !(a < alpha_schedule[i - 1])) {
      msg << "alpha_schedule[" << i << "] = " << a << " must be below the previous "
          << alpha_schedule[i - 1] << " (the schedule decreases)";
    }
  }
  if (msg.str().empty() && !(std::isfinite(pose_graph_max_alpha) && pose_graph_max_alpha >= 1.0)) {
    msg << "pose_graph_max_alpha = " << pose_graph_max_alpha << " must be finite and >= 1";
  }
  if (msg.str().empty() && max_total_expansions < 0) {
    msg << "max_total_expansions = " << max_total_expansions << " must be >= 0 (0: no limit)";
  }
  if (msg.str().empty() && fallback_max_expansions < 0) {
    msg << "fallback_max_expansions = " << fallback_max_expansions << " must be >= 0";
  }
  if (msg.str().empty() && !(max_time_in_seconds >= 0.0)) {
    msg << "max_time_in_seconds = " << max_time_in_seconds << " must be >= 0 (0: no limit)";
  }
  return FinishOptionChecks(msg, error);
}

}  // namespace riskplan
