// Polls a StopCondition from a search loop (planners-internal): the expansion budget on every
// call, cancel and time every `poll_interval_in_expansions` calls. Every search uses it, so the
// statuses and messages are the same everywhere.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::internal {

class StopChecker {
 public:
  StopChecker(const StopCondition& stop, const StopWatch& watch)
      : stop_(&stop),
        watch_(&watch),
        budget_(stop.max_expansions > 0 ? stop.max_expansions
                                        : std::numeric_limits<std::int64_t>::max()),
        until_poll_(stop.poll_interval_in_expansions) {}

  // Before the first expansion: only a cancel already requested stops ("returns at once").
  bool CancelledAtStart(SearchSummary* s) const {
    if (stop_->cancel == nullptr || !stop_->cancel->load(std::memory_order_relaxed)) return false;
    s->status = SearchStatus::kCancelled;
    s->message = "cancelled before the first expansion";
    return true;
  }

  // Call before each expansion with the expansions done so far; true (and the status set) when
  // the search must stop. Inline fast path: one decrement and one compare per expansion.
  bool ShouldStop(std::int64_t expansions, SearchSummary* s) {
    if (--until_poll_ > 0 && expansions < budget_) return false;
    return Poll(expansions, s);
  }

 private:
  [[gnu::noinline]] bool Poll(std::int64_t expansions, SearchSummary* s) {
    if (stop_->max_expansions > 0 && expansions >= stop_->max_expansions) {
      s->status = SearchStatus::kBudgetExhausted;
      s->message = "expansion budget of " + std::to_string(stop_->max_expansions) + " used up";
      return true;
    }
    if (until_poll_ > 0) return false;
    until_poll_ = stop_->poll_interval_in_expansions;
    if (stop_->cancel != nullptr && stop_->cancel->load(std::memory_order_relaxed)) {
      s->status = SearchStatus::kCancelled;
      s->message = "cancelled";
      return true;
    }
    if (stop_->max_time_in_seconds > 0.0 && watch_->Seconds() >= stop_->max_time_in_seconds) {
      s->status = SearchStatus::kTimeLimit;
      s->message = "time limit of " + std::to_string(stop_->max_time_in_seconds) + " s reached";
      return true;
    }
    return false;
  }

 private:
  const StopCondition* stop_;
  const StopWatch* watch_;
  std::int64_t budget_;  // max_expansions, or the largest value when unlimited
  int until_poll_;
};

}  // namespace riskplan::internal
