#include "riskplan/planners/search_summary.h"

#include <cmath>
#include <sstream>

#include "riskplan/core/option_checks.h"
#include "riskplan/planners/search_options.h"

namespace riskplan {

std::string SearchSummary::BriefReport() const {
  std::ostringstream s;
  s << "status " << EnumToString(status);
  if (solved()) {
    s << ", cost " << cost << " (" << EnumToString(quality);
    if (quality == ResultQuality::kBoundedSuboptimal) s << " within " << suboptimality_bound;
    s << "), " << path.size() << " cells";
  } else if (!message.empty()) {
    s << ": " << message;
  }
  s << ", " << expansions << " expansions, " << time_in_seconds * 1e3 << " ms";
  return s.str();
}

std::string SearchSummary::FullReport() const {
  std::ostringstream s;
  s << BriefReport() << "\n";
  if (solved()) s << "  cost breakdown: " << breakdown.ToString() << "\n";
  s << "  expansions " << expansions << ", generated " << generated << ", heap pushes "
    << heap_pushes << ", heap pops " << heap_pops << ", reopened " << reopened << "\n";
  if (heap_updates > 0 || key_updates > 0 || rhs_updates > 0 || changed_cells > 0 ||
      reinitialized) {
    s << "  heap updates " << heap_updates << ", key updates " << key_updates << ", rhs updates "
      << rhs_updates << ", changed cells " << changed_cells;
    if (deferred_cells > 0 || deferred_processed > 0 || deferred_lookaheads > 0) {
      s << " (" << deferred_cells << " deferred, " << deferred_lookaheads
        << " lookahead cells deferred, " << deferred_processed
        << " batches of waiting cells processed)";
    }
    s << (reinitialized ? ", re-initialised" : "") << "\n";
  }
  if (weight_changes > 0) {
    s << "  weight changes " << weight_changes << ", OPEN entries re-keyed " << rekeyed << "\n";
  }
  if (!note.empty()) s << "  note: " << note << "\n";
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const StageSummary& st = stages[i];
    s << "  stage " << i << ": graph " << st.graph << ", alpha " << st.heuristic_weight << ", "
      << EnumToString(st.status) << ", cost " << st.cost << ", " << st.expansions << " expansions, "
      << st.time_in_seconds * 1e3 << " ms";
    if (st.rekeyed > 0) s << ", " << st.rekeyed << " re-keyed";
    s << "\n";
  }
  return s.str();
}

bool StopCondition::IsValid(std::string* error) const {
  // Valid options return before a stream is built: the replanners check at every Solve, and the
  // stream cost ~2,000 instructions there (1 % of a D* Lite navigation on lak303d).
  if (max_expansions >= 0 && max_time_in_seconds >= 0.0 && poll_interval_in_expansions >= 1) {
    return true;
  }
  std::ostringstream msg;
  if (max_expansions < 0) {
    msg << "stop.max_expansions = " << max_expansions << " must be >= 0 (0: no limit)";
  } else if (!(max_time_in_seconds >= 0.0) || std::isnan(max_time_in_seconds)) {
    msg << "stop.max_time_in_seconds = " << max_time_in_seconds << " must be >= 0 (0: no limit)";
  } else if (poll_interval_in_expansions < 1) {
    msg << "stop.poll_interval_in_expansions = " << poll_interval_in_expansions << " must be >= 1";
  }
  return FinishOptionChecks(msg, error);
}

bool SearchOptions::IsValid(std::string* error) const {
  if (!(heuristic_weight >= 1.0) || !std::isfinite(heuristic_weight)) {
    if (error) {
      std::ostringstream msg;
      msg << "heuristic_weight (alpha) = " << heuristic_weight << " must be finite and >= 1";
      *error = msg.str();
    }
    return false;
  }
  return stop.IsValid(error);
}

HeuristicOptions SearchOptions::Heuristic() const {
  HeuristicOptions h;
  switch (algorithm) {
    case SearchAlgorithm::kDijkstra:
      h.distance_weight = 0.0;
      h.smoothness = false;
      h.risk = false;
      return h;
    case SearchAlgorithm::kAStar:
      h.distance_weight = 1.0;
      break;
    case SearchAlgorithm::kWeightedAStar:
    case SearchAlgorithm::kGreedy:
      h.distance_weight = heuristic_weight;
      break;
  }
  h.smoothness = smoothness_heuristic;
  h.risk = risk_heuristic;
  return h;
}

}  // namespace riskplan
