// Options of the anytime searches (ARA*, Anytime D*): the inflation schedule of the thesis's
// staged pipeline (ch. 5.3, Algorithm 3), run incrementally.
#pragma once

#include <cmath>
#include <cstdint>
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
  // Anytime D* only: after large map changes go back to the first weight of the schedule (a fast
  // bounded repair first, then refinement: the staged pipeline's behaviour); after small ones,
  // and after start moves alone, keep the current weight (after a complete schedule: repair at
  // the final weight directly). Likhachev et al. 2005, Main: "if significant edge cost changes
  // were observed, increase epsilon"; otherwise keep decreasing it. A change is large when at
  // least `restart_min_changed_cells` cells changed since the last Solve; 0 restarts after every
  // change and start move. false never restarts.
  bool restart_schedule_after_changes = true;
  // Going back to the first weight re-keys OPEN at every weight change of the schedule (four
  // times for the default schedule), each costing O(|OPEN|) record loads. On the 3-D
  // unknown-terrain navigation (docs/notes/incremental.md) OPEN holds about 60,000 entries and a
  // camera frame changes 203 cells (median; p99 623, max 752), whose repair at the final weight
  // costs less than one re-key: the default restarts only beyond every frame measured there.
  std::int64_t restart_min_changed_cells = 1000;
  // As DStarLiteOptions::defer_distant_changes (Anytime D* only): a changed cell that stays
  // enterable, and on the pose graph the lookaheads a change raises, wait until the search
  // reaches the least key they can give.
  bool defer_distant_changes = true;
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
    if (msg.str().empty() && restart_min_changed_cells < 0) {
      msg << "restart_min_changed_cells = " << restart_min_changed_cells
          << " must be >= 0 (0: restart after every change)";
    }
    return FinishOptionChecks(msg, error) && stop.IsValid(error);
  }
};

}  // namespace riskplan
