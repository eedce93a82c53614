// Options of the anytime searches (ARA*, Anytime D*): the inflation schedule of the thesis's
// staged pipeline (ch. 5.3, Algorithm 3), run incrementally.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "riskplan/core/option_checks.h"
#include "riskplan/planners/search_options.h"

namespace riskplan {

struct AnytimeOptions {
  // The heuristic weights alpha of the successive stages, strictly decreasing, each >= 1. The
  // default is the reference implementation's schedule (design.md section 3) completed by an
  // exact last stage.
  std::vector<double> weight_schedule{2.0, 1.25, 1.0625, 1.0};
  // Inflate only the distance term, as eq. 5.9 does (f = g + alpha * h_d + h_s); false inflates
  // the whole heuristic (f = g + alpha * (h_d + h_s)), as ARA* is usually stated. Either keeps
  // the alpha bound: alpha * h_d + h_s <= alpha * (h_d + h_s).
  bool inflate_distance_only = true;
  // Add the smoothness lower bound where the graph models headings (forward searches only; the
  // reverse heuristic has no smoothness term).
  bool smoothness_heuristic = true;
  // Anytime D* only: after map changes or a start move, go back to the first weight of the
  // schedule (a fast bounded repair first, then refinement: the staged pipeline's behaviour), or
  // keep the current weight (after a complete schedule: repair at the final weight directly).
  bool restart_schedule_after_changes = true;
  // Shared by all stages of one Solve (the pipeline's total budget).
  StopCondition stop;

  bool IsValid(std::string* error) const {
    std::ostringstream msg;
    if (weight_schedule.empty()) {
      msg << "weight_schedule is empty: give at least one weight >= 1";
    } else {
      for (std::size_t i = 0; i < weight_schedule.size(); ++i) {
        const double w = weight_schedule[i];
        if (!std::isfinite(w) || w < 1.0) {
          msg << "weight_schedule[" << i << "] = " << w << " must be finite and >= 1";
          break;
        }
        if (i > 0 && !(w < weight_schedule[i - 1])) {
          msg << "weight_schedule[" << i << "] = " << w << " must be below weight_schedule["
              << i - 1 << "] = " << weight_schedule[i - 1] << " (strictly decreasing)";
          break;
        }
      }
    }
    return FinishOptionChecks(msg, error) && stop.IsValid(error);
  }
};

}  // namespace riskplan
