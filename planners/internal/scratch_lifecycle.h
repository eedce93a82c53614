// The lifecycle of the replanning searches that search from scratch on every Solve (ARA*, the
// repeated-search baseline; planners-internal): D* Lite's interface with nothing to repair. It
// holds the query and the options, follows start moves, and counts the changed cells reported
// between two Solves, which the next Summary reports as changed_cells. Derived classes add
// Solve, ResetCostModel, ResetGraph and Clear.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "riskplan/planners/internal/endpoints.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::internal {

template <class Options>
class ScratchLifecycle {
 public:
  void Initialize(const SearchQuery& query, const Options& options) {
    query_ = query;
    options_ = options;
    initialized_ = true;
  }
  void MoveStart(const Cell& cell, int heading = kAnyHeading) {
    query_.start = cell;
    query_.start_heading = heading;
  }
  // Nothing to repair: the next search reads the current map. Only counted.
  void NotifyCellsChanged(std::span<const CellId> cells) {
    pending_changed_cells_ += static_cast<std::int64_t>(cells.size());
  }
  void NotifyCellsChanged(const std::vector<CellId>& cells) {
    NotifyCellsChanged(std::span<const CellId>(cells));
  }
  const SearchQuery& query() const { return query_; }

 protected:
  // Initialize was called and the options are valid; else false, with s saying why.
  bool ValidateSetup(SearchSummary* s) const {
    return internal::ValidateSetup(initialized_, options_, s);
  }
  // The number of changed cells reported since the last call.
  std::int64_t TakeChangedCells() { return std::exchange(pending_changed_cells_, 0); }

  SearchQuery query_;
  Options options_;

 private:
  bool initialized_ = false;
  std::int64_t pending_changed_cells_ = 0;
};

}  // namespace riskplan::internal
