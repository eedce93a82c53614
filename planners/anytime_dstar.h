// Anytime D* (Likhachev, Ferguson, Gordon, Stentz & Thrun, "Anytime Dynamic A*: An Anytime,
// Replanning Algorithm", ICAPS 2005; procedures key, UpdateState, ComputeOrImprovePath and Main
// of its figure 3): D* Lite's backward repair (planners/dstar_lite.h) combined with ARA*'s
// inflation schedule (planners/ara_star.h), so the thesis's staged pipeline (ch. 5.3) runs
// incrementally -- across alpha stages and across map updates.
//
//   key(s) = [rhs(s) + alpha * h(s_start, s) + k_m ; rhs(s)]   if g(s) > rhs(s) (overconsistent)
//            [g(s) + h(s_start, s) + k_m ; g(s)]               otherwise (underconsistent)
//
// Underconsistent vertices are keyed without inflation, so cost increases propagate before the
// inflated, overconsistent ones that depend on them (the paper's section 4). Within an iteration
// (one weight) a vertex is expanded as overconsistent at most once: when it becomes inconsistent
// again after that it goes to INCONS, not OPEN. An iteration ends as D* Lite's does (the virtual
// start vertex's key, see dstar_lite.h); then g(s*) <= alpha * optimum, and the path that follows
// the successor minimising c(s, s') + g(s') is reported with bound alpha.
//
// Main's loop per Solve(): if the map changed or the start moved since the last Solve, go back to
// the first weight when the changes were large (AnytimeOptions::restart_schedule_after_changes
// and restart_min_changed_cells, the paper's "significant edge cost changes"; else keep the
// current one), then run the remaining weights of the schedule: before each iteration INCONS
// moves into OPEN, CLOSED is emptied and, when the weight fell, OPEN is re-keyed (O(|OPEN|), as
// the paper does; k_m is then reset; a weight that rose keeps the keys as lower bounds, see
// BeginIteration). The Summary counts those weight changes and the entries
// re-keyed (weight_changes, rekeyed; per stage in stages[i].rekeyed). Within an unchanged weight a
// start move is absorbed by k_m, as in D* Lite: k_m += alpha * h(s_last, s_start) keeps every key
// in OPEN a lower bound. The stop condition is shared by the iterations of one Solve; when it
// interrupts one, the Summary carries the last path completed in this Solve (the anytime answer)
// and the next Solve continues.
//
// Positive edge costs are assumed, as for D* Lite. Interface as D* Lite's.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "riskplan/planners/anytime_options.h"
#include "riskplan/planners/internal/incremental_core.h"
#include "riskplan/planners/internal/stage_recorder.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan {

namespace internal {

struct AnytimeNode {
  double g;
  double rhs;
  std::int32_t heap;
  VertexId bp;           // a successor achieving rhs, as in D* Lite
  std::uint32_t closed;  // iteration in which it was expanded as overconsistent
  std::uint32_t incons;  // iteration in which it was put into INCONS
  std::uint32_t stamp;
  static void Init(AnytimeNode& n) {
    n.g = std::numeric_limits<double>::infinity();
    n.rhs = std::numeric_limits<double>::infinity();
    n.heap = -1;
    n.bp = kInvalidVertex;
    n.closed = 0;
    n.incons = 0;
  }
};

}  // namespace internal

// The lifecycle is internal::IncrementalCore's (shared with D* Lite); this class supplies the
// two key forms, CLOSED and INCONS, and Main's weight schedule.
template <class Graph>
class AnytimeDStar : public internal::IncrementalCore<AnytimeDStar<Graph>, Graph,
                                                      internal::AnytimeNode, AnytimeOptions> {
  using Core =
      internal::IncrementalCore<AnytimeDStar<Graph>, Graph, internal::AnytimeNode, AnytimeOptions>;
  friend Core;

 public:
  explicit AnytimeDStar(const Graph& graph) : Core(graph) {}

  void Clear() {
    incons_ = {};
    Core::Clear();
  }

  // The weight of the last iteration run.
  double weight() const { return alpha_; }

 private:
  using Node = internal::AnytimeNode;
  using Core::graph_, Core::options_, Core::records_, Core::heap_, Core::k_m_, Core::rhs_start_,
      Core::start_underconsistent_, Core::start_cell_, Core::start_dirty_;

  // Policy members of internal::IncrementalCore.
  // Solve's body: Main's loop over the remaining weights (file comment).
  void Search(const StopWatch& watch, bool seeded, SearchSummary* s) {
    const std::vector<double>& schedule = options_.weight_schedule;
    if (!seeded && changed_) {
      if (options_.restart_schedule_after_changes &&
          s->changed_cells >= options_.restart_min_changed_cells) {
        stage_ = 0;
      }
      BeginIteration(schedule[stage_], s);
    }
    changed_ = false;
    SearchSummary best;  // the last path completed in this Solve
    bool have_best = false;
    for (;;) {
      if (completed_) {
        if (stage_ + 1 >= schedule.size()) break;
        ++stage_;
        BeginIteration(schedule[stage_], s);
      }
      const internal::StageRecorder stage(Graph::kName, alpha_, *s);
      const bool ok = this->ComputeShortestPath(s, watch);
      stage.Record(ok, rhs_start_, s);
      s->stages.back().rekeyed = stage_rekeyed_;
      stage_rekeyed_ = 0;
      if (!ok) break;
      completed_ = true;
      if (std::isinf(rhs_start_)) break;
      best = SearchSummary{};
      have_best = this->ExtractPathAlong(&best);
      if (have_best) {
        best.suboptimality_bound = alpha_;
        best.quality = alpha_ <= 1.0 ? ResultQuality::kExact : ResultQuality::kBoundedSuboptimal;
      }
    }
    if (completed_ && !have_best && std::isfinite(rhs_start_)) {  // nothing left to improve
      have_best = this->ExtractPathAlong(&best);
      best.suboptimality_bound = alpha_;
      best.quality = alpha_ <= 1.0 ? ResultQuality::kExact : ResultQuality::kBoundedSuboptimal;
    }
    if (have_best) {
      if (s->status != SearchStatus::kSolved) {
        s->note = "stopped at weight " + std::to_string(alpha_) + " (" + s->message +
                  "): answer of the last completed weight";
        s->message.clear();
      }
      s->status = SearchStatus::kSolved;
      s->path = std::move(best.path);
      s->vertices = std::move(best.vertices);
      s->breakdown = best.breakdown;
      s->cost = best.cost;
      s->quality = best.quality;
      s->suboptimality_bound = best.suboptimality_bound;
    } else if (s->status == SearchStatus::kSolved) {
      s->status = SearchStatus::kNoPath;
      s->message = std::isinf(rhs_start_) ? "the goal is not reachable from the start"
                                          : "internal error: no path along the g-values";
    }
  }
  static constexpr bool kPopUnderconsistent = true;
  static constexpr bool kCachedPathMayBeCheaper = true;  // g(s*) <= alpha * optimum is the claim
  bool UsesHeuristic() const { return true; }
  // Both key forms grow by at most alpha * h(s_last, s_start).
  double StartMoveWeight() const { return alpha_; }
  void OnChange() { changed_ = true; }
  void ResetPolicyState() {
    incons_.clear();
    iteration_ = 1;
    stage_ = 0;
    alpha_ = options_.weight_schedule.front();
    completed_ = false;
  }
  void OnExpandedOverconsistent(Node& n) { n.closed = iteration_; }

  internal::Key KeyOf(VertexId v, const Node& n) const {
    if (n.g > n.rhs) return {n.rhs + alpha_ * this->H(v) + k_m_, n.rhs};
    return {n.g + this->H(v) + k_m_, n.g};
  }
  internal::Key StartKey() const { return {rhs_start_ + k_m_, rhs_start_}; }
  // As D* Lite's {10''}, robust to rounding ties (dstar_lite.h, "Floating point").
  bool ReachedStart(const internal::Key& top) const {
    return top.k1 > StartKey().k1 + internal::KeyTieTolerance(rhs_start_ + k_m_) &&
           !start_underconsistent_;
  }

  // UpdateVertex, the paper's UpdateState, its membership part: OPEN if inconsistent and not closed
  // in this iteration, INCONS if inconsistent and closed, neither if consistent. One deviation: a
  // closed vertex that became underconsistent is taken out of CLOSED and goes back into OPEN. In
  // exact arithmetic that cannot happen (the support whose g rose is keyed below it, by the second
  // key component, and expanded first), but on unit-cost grids the first components tie up to
  // rounding, the order can flip, and a vertex left in INCONS with its stale, too-low g breaks the
  // bound (the g-values then lead in a circle). Re-opening it, for the underconsistent and then the
  // overconsistent expansion, gives what the exact order would have.
  template <class Counters>
  void UpdateVertex(VertexId v, Node& n, Counters& c) {
    if (graph_->CellIdOf(v) == start_cell_) start_dirty_ = true;
    if (n.g < n.rhs && n.closed == iteration_) n.closed = 0;
    if (n.g != n.rhs) {
      if (n.closed != iteration_) {
        this->Requeue(v, n, KeyOf(v, n), c);
      } else if (n.incons != iteration_) {
        n.incons = iteration_;
        incons_.push_back(v);
      }
    } else {
      this->Dequeue(v, n, c);
    }
  }

  // Main, between iterations: INCONS into OPEN, CLOSED emptied, OPEN re-keyed if alpha changed.
  void BeginIteration(double alpha, SearchSummary* s) {
    const bool changes_weight = alpha != alpha_;
    // A lower weight lowers the overconsistent keys: OPEN must be re-keyed before it is popped. A
    // higher one (a restart) only raises them, so the stored keys stay lower bounds and, with k_m
    // kept, are corrected lazily when they reach the top ({14''}, as after a start move). Proof:
    // since the last re-key (all keys exact, k_m = 0) the weight has only grown, so k_m grew by
    // at least alpha_t * h(s_t, s_start) after a key was computed at time t with weight alpha_t,
    // and alpha_t * h_t(v) + k_m_t <= alpha * h(v) + k_m by the triangle inequality of h.
    const bool rekey = alpha < alpha_;
    if (changes_weight) ++s->weight_changes;
    alpha_ = alpha;
    ++iteration_;
    if (iteration_ == 0) iteration_ = 1;
    for (VertexId v : incons_) {
      Node& n = records_.Raw(v);
      if (n.g != n.rhs && n.heap == Core::Heap::kAbsent) {
        heap_.Insert(v, KeyOf(v, n));
        ++s->heap_pushes;
        ++s->key_updates;
      }
    }
    incons_.clear();
    stage_rekeyed_ = 0;
    if (rekey) {
      k_m_ = 0.0;
      heap_.RekeyAll([&](VertexId v) { return KeyOf(v, records_.Raw(v)); },
                     [&](VertexId v) { __builtin_prefetch(&records_.Raw(v)); },
                     this->BandThreshold());
      this->ReboundDeferred();
      const auto n = static_cast<std::int64_t>(heap_.Size());
      s->heap_updates += n;
      s->key_updates += n;
      s->rekeyed += n;
      stage_rekeyed_ = n;
    }
    completed_ = false;
    start_dirty_ = true;
  }

  bool changed_ = false;
  std::vector<VertexId> incons_;
  std::uint32_t iteration_ = 1;
  std::size_t stage_ = 0;
  double alpha_ = 1.0;
  bool completed_ = false;
  std::int64_t stage_rekeyed_ = 0;  // OPEN entries re-keyed when the current iteration began
};

}  // namespace riskplan
