// Changed cells whose processing the incremental searches defer (planners-internal; used by
// internal/incremental_core.h, which explains when a cell may wait and why the result stays
// exact): each waiting cell with a lower bound of the key of every vertex its change can make
// inconsistent, kept in a min-heap so that the search loop can process a cell as soon as its
// bound reaches the top of the queue or the start.
//
// Per cell: the bound while it waits (its record's stamp is the current generation), +infinity
// otherwise. A cell deferred again keeps the lower of its two bounds. The heap holds (bound, cell)
// pairs with lazy deletion: a pair whose bound is not the cell's current one is skipped.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/internal/stamped_array.h"

namespace riskplan::internal {

class DeferredChanges {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  // Forgets every waiting cell; `num_cells`: the map's cell count. The per-cell records are
  // allocated at the first deferral (on the open 2-D maps few changes ever wait).
  void Begin(std::size_t num_cells) {
    num_cells_ = num_cells;
    if (bounds_.size() == num_cells) {
      bounds_.Begin(num_cells);
    } else {
      bounds_.Release();
    }
    heap_.clear();
    waiting_ = 0;
  }
  void Release() {
    bounds_.Release();
    num_cells_ = 0;
    heap_ = {};
    waiting_ = 0;
  }

  std::size_t Waiting() const { return waiting_; }
  bool IsWaiting(CellId c) const { return BoundOf(c) < kInf; }
  double BoundOf(CellId c) const {
    if (waiting_ == 0) return kInf;  // touches no record: most changes never wait
    const Record& r = bounds_[static_cast<std::size_t>(c)];
    return r.stamp == bounds_.generation() ? r.bound : kInf;
  }

  // Cell c waits with `bound` (finite), or with its current bound if that is lower.
  void Defer(CellId c, double bound) {
    if (bounds_.size() != num_cells_) bounds_.Begin(num_cells_);
    Record& r = bounds_[static_cast<std::size_t>(c)];
    if (r.stamp != bounds_.generation()) {
      r = Record{kInf, bounds_.generation()};
    }
    if (!(bound < r.bound)) return;
    if (r.bound == kInf) ++waiting_;
    r.bound = bound;
    heap_.emplace_back(bound, c);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>{});
  }
  // Cell c is processed now (it changed again and cannot wait): it no longer waits.
  void Cancel(CellId c) {
    if (waiting_ == 0) return;
    Record& r = bounds_[static_cast<std::size_t>(c)];
    if (r.stamp != bounds_.generation() || r.bound == kInf) return;
    r.bound = kInf;
    --waiting_;
  }

  // The least bound of a waiting cell, +infinity when none waits.
  double MinBound() {
    DropStale();
    return heap_.empty() ? kInf : heap_.front().first;
  }
  // Takes every waiting cell with bound <= limit out of the set, appending it to `out`.
  void TakeUpTo(double limit, std::vector<CellId>* out) {
    for (DropStale(); !heap_.empty() && heap_.front().first <= limit; DropStale()) {
      const CellId c = heap_.front().second;
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>{});
      heap_.pop_back();
      Cancel(c);
      out->push_back(c);
    }
  }
  // Replaces every waiting cell's bound by bound_of(c) (after the keys were rebuilt with k_m reset:
  // the old bounds may lie above the new keys). bound_of returns +infinity for a cell that no
  // longer needs to wait.
  template <class F>
  void Rebound(F&& bound_of) {
    std::vector<std::pair<double, CellId>> old;
    old.swap(heap_);
    for (const auto& [b, c] : old) {
      if (BoundOf(c) != b) continue;  // stale, or a duplicate of a lowered bound
      Cancel(c);
      const double nb = bound_of(c);
      if (nb < kInf) Defer(c, nb);
    }
  }
  // Calls f(c) for every waiting cell.
  template <class F>
  void ForEachWaiting(F&& f) const {
    for (const auto& [b, c] : heap_) {
      if (BoundOf(c) == b) f(c);
    }
  }

 private:
  struct Record {
    double bound;
    std::uint32_t stamp;
  };
  void DropStale() {
    while (!heap_.empty() && BoundOf(heap_.front().second) != heap_.front().first) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>{});
      heap_.pop_back();
    }
  }

  StampedArray<Record> bounds_;
  std::vector<std::pair<double, CellId>> heap_;
  std::size_t waiting_ = 0;
  std::size_t num_cells_ = 0;
};

}  // namespace riskplan::internal
