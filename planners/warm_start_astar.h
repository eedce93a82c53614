// Warm-started forward A* for a fixed goal and a moving start, in two forms:
//
// * kAdaptive -- heuristic reuse: Generalized Adaptive A* (Sun, Koenig & Yeoh, AAMAS 2008), the
//   cost-decrease-safe form of Adaptive A* (Koenig & Likhachev, AAMAS 2005). After a search that
//   found a path of cost f*, every expanded vertex v learns h(v) <- f* - g(v). It is admissible
//   (g(v) is the cost of a real path to v, so the optimum f* <= g(v) + dist(v)) and consistent by
//   the argument of Adaptive A*'s paper (section 3). Unlearned vertices use the
//   graph's heuristic h0. Cost increases keep h admissible and consistent. Cost decreases can
//   break consistency, so NotifyCellsChanged re-establishes it (GAA*'s consistency procedure):
//   every vertex u whose outgoing edges changed gets h(u) <- min(h(u), min_t c(u, t) + h(t)), and
//   each lowered h is propagated to the predecessors in increasing order of h (a Dijkstra over
//   the lowered values), until h(s) <= c(s, t) + h(t) holds on every edge again.
// * kMultipath -- heuristic and path reuse: Multipath Generalized Adaptive A* (MPGAA*;
//   Hernandez, Baier & Asin, ICAPS 2014/2015). Every found path leaves next(s) pointers from each
//   of its vertices towards the goal. When A* pops a vertex s from which next-pointers reach the
//   goal with h(s) = h(next(s)) + c(s, next(s)) at every step (the path is still valid and h is
//   its exact cost), the search stops: f(s) = g(s) + h(s) is the cost of a real path and, h being
//   admissible, no open vertex can do better. A pointer whose edge became more expensive is
//   cleared when the change is reported; the consistency procedure above also redirects next(s)
//   to the vertex that lowered h(s), so a repaired region leads back onto old paths.
//
// * Both learn from a search that the stop condition cuts short, as Real-Time Adaptive A* does
//   (RTAA*; Koenig & Likhachev, AAMAS 2006): with f_min the smallest f on OPEN, every closed
//   vertex learns h(v) <- max(h(v), f_min - g(v)). It is admissible (a cheapest path from v to the
//   goal leaves the closed set through an open vertex o with g(o) <= g(v) + dist(v, o), so
//   f_min <= f(o) <= g(v) + dist(v, goal)) and a consistent h stays consistent (RTAA*'s paper,
//   theorem 1). The summary's status stays kBudgetExhausted (or kTimeLimit), and its path is the
//   partial path along the search tree to the open vertex of smallest f (ties: larger g), which
//   is where a real-time search moves the agent: the next search, from there, starts with what this
//   one learned instead of repeating it.
//
// Both are exact (ResultQuality::kExact) with the graph's admissible heuristic. With
// WarmStartOptions::risk_heuristic, h0 adds the risk term of eq. 5.8, as the one-shot A* of a
// mission does (planners/heuristics.h): h0 is then not admissible, the learned values are not
// either, and the result is heuristic (ResultQuality::kHeuristic); h0 is rebuilt on every Solve,
// since the term reads the goal cell's current risk.
//
// Interface as D* Lite's (planners/dstar_lite.h): Initialize, Solve, MoveStart,
// NotifyCellsChanged, ResetCostModel (which forgets everything learned: the learned values are
// distances under the old costs), Clear.
//
// Summary counters: expansions, heap pushes/pops (key_updates = pushes), and rhs_updates = the
// successor scans and heuristic corrections of the consistency procedure.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "riskplan/planners/internal/best_first_loop.h"
#include "riskplan/planners/internal/endpoints.h"
#include "riskplan/planners/internal/improvement.h"
#include "riskplan/planners/internal/lazy_records.h"
#include "riskplan/planners/internal/open_list.h"
#include "riskplan/planners/internal/stop_checker.h"
#include "riskplan/planners/search_graph.h"
#include "riskplan/planners/search_options.h"
#include "riskplan/planners/search_state.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan {

enum class WarmStart { kAdaptive, kMultipath };
template <>
struct EnumNames<WarmStart> {
  static constexpr std::array<std::pair<WarmStart, std::string_view>, 2> kNames{
      {{WarmStart::kAdaptive, "adaptive"}, {WarmStart::kMultipath, "multipath"}}};
};

struct WarmStartOptions {
  WarmStart mode = WarmStart::kMultipath;
  // h0 includes the smoothness lower bound where the graph models headings (admissible).
  bool smoothness_heuristic = true;
  // Add the risk heuristic of eq. 5.8 to h0 (not admissible: see the file comment).
  bool risk_heuristic = false;
  StopCondition stop;

  bool IsValid(std::string* error) const { return stop.IsValid(error); }
};

namespace internal {

// What a vertex has learned across searches (one generation per query / cost model).
struct LearnedNode {
  double h;               // learned heuristic; < 0: not learned, use h0
  double next_cost;       // c(v, next) when the pointer was set or last checked
  VertexId next;          // MPGAA*'s path pointer towards the goal; kInvalidVertex: none
  std::uint32_t checked;  // search number of the last chain check from here
  std::uint32_t stamp;
  std::uint8_t chain_ok;  // its result
  static void Init(LearnedNode& n) {
    n.h = -1.0;
    n.next_cost = 0.0;
    n.next = kInvalidVertex;
    n.checked = 0;
    n.chain_ok = 0;
  }
};

}  // namespace internal

template <class Graph>
class WarmStartAStar {
 public:
  using Heuristic = HeuristicOf<Graph>;

  explicit WarmStartAStar(const Graph& graph) : graph_(&graph) {}

  void Initialize(const SearchQuery& query, const WarmStartOptions& options) {
    query_ = query;
    options_ = options;
    initialized_ = true;
    Forget("first search");
  }

  SearchSummary Solve() {
    StopWatch watch;
    SearchSummary s;
    s.rhs_updates = pending_.rhs_updates;
    s.changed_cells = pending_.changed_cells;
    const double pending_seconds = pending_.seconds;
    pending_ = Pending{};
    if (!internal::ValidateSetup(initialized_, options_, &s)) return s;
    if (!internal::ValidateQuery(*graph_, query_, &s)) return s;
    if (forget_pending_ || learned_.size() != static_cast<std::size_t>(graph_->NumVertices())) {
      s.reinitialized = true;
      s.note = forget_reason_.empty() ? "the graph changed size: learned values dropped"
                                      : forget_reason_;
      learned_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
      MakeH0();
      goal_cell_ = graph_->map().geometry().Id(query_.goal);
      forget_pending_ = false;
      forget_reason_.clear();
    } else if (options_.risk_heuristic) {
      MakeH0();  // the risk term reads the goal cell's current risk
    }
    Run(&s, watch);
    s.key_updates = s.heap_pushes;
    s.time_in_seconds = pending_seconds + watch.Seconds();
    return s;
  }

  void MoveStart(const Cell& cell, int heading = kAnyHeading) {
    query_.start = cell;
    query_.start_heading = heading;
  }

  // Clears path pointers over edges that became more expensive and re-establishes the consistency
  // of h where edges became cheaper (see the file comment).
  void NotifyCellsChanged(std::span<const CellId> cells) {
    if (!initialized_ || forget_pending_ || cells.empty()) return;
    StopWatch watch;
    const CellId num_cells = graph_->map().geometry().NumCells();
    affected_.clear();
    seen_.Clear(static_cast<std::size_t>(graph_->NumVertices()));
    for (CellId c : cells) {
      if (c < 0 || c >= num_cells) continue;
      graph_->ForEachSourceAffectedByCell(c, [&](VertexId u) {
        if (seen_.Insert(u)) affected_.push_back(u);
      });
    }
    Queue queue;
    for (VertexId u : affected_) {
      if (graph_->CellIdOf(u) == goal_cell_) continue;
      internal::LearnedNode* l = learned_.Touched(u) ? &learned_.Raw(u) : nullptr;
      double best = kInf, best_cost = kInf;
      VertexId best_v = kInvalidVertex;
      double next_now = kInf;
      graph_->ForEachSuccessor(u, [&](VertexId t, double c) {
        const double through = c + H(t);
        if (through < best) best = through, best_v = t, best_cost = c;
        if (l != nullptr && t == l->next) next_now = std::min(next_now, c);
      });
      ++pending_.rhs_updates;
      if (l != nullptr && l->next != kInvalidVertex) {
        if (next_now > l->next_cost + Tolerance(l->next_cost)) {
          l->next = kInvalidVertex;  // MPGAA*: the path through this edge got worse
        } else {
          l->next_cost = next_now;
        }
      }
      if (best < H(u) - Tolerance(best)) LowerH(u, best, best_v, best_cost, &queue);
    }
    // Propagate lowered values to predecessors, cheapest first.
    while (!queue.empty()) {
      // Plain variables, not a structured binding: clang 14 cannot capture one in the lambda.
      const double ht = queue.top().first;
      const VertexId t = queue.top().second;
      queue.pop();
      if (ht != H(t)) continue;  // lowered again since
      graph_->ForEachPredecessor(t, [&](VertexId p, double c) {
        if (graph_->CellIdOf(p) == goal_cell_) return;
        const double through = c + ht;
        if (H(p) > through + Tolerance(through)) {
          LowerH(p, through, t, c, &queue);
          ++pending_.rhs_updates;
        }
      });
    }
    pending_.changed_cells += static_cast<std::int64_t>(cells.size());
    pending_.seconds += watch.Seconds();
  }
  void NotifyCellsChanged(const std::vector<CellId>& cells) {
    NotifyCellsChanged(std::span<const CellId>(cells));
  }

  void ResetCostModel(const Graph& graph) {
    ResetGraph(graph, "the cost model changed: learned heuristic and paths dropped");
  }
  void ResetGraph(const Graph& graph, std::string reason) {
    graph_ = &graph;
    Forget(std::move(reason));
  }
  void Clear() {
    state_.Release();
    open_.Release();
    learned_.Release();
    Forget("state released by Clear()");
  }

  const SearchQuery& query() const { return query_; }
  // The smallest f on OPEN when the last truncated search stopped (infinity before any).
  double last_open_f_min() const { return last_open_f_min_; }
  // The heuristic the next search uses at v (learned, or the graph's h0).
  double H(VertexId v) const {
    const internal::LearnedNode* l = learned_.Find(v);
    if (l != nullptr && l->h >= 0.0) return l->h;
    return (*h0_)(v);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  using Queue = std::priority_queue<std::pair<double, VertexId>,
                                    std::vector<std::pair<double, VertexId>>, std::greater<>>;
  struct Pending {
    std::int64_t rhs_updates = 0;
    std::int64_t changed_cells = 0;
    double seconds = 0.0;
  };

  static double Tolerance(double v) { return 1e-10 * std::max(1.0, std::abs(v)); }

  // The consistency procedure's step: u learns the lower h = c(u, next) + h(next), its path
  // pointer follows the vertex that gave it, and u is queued to pass it on to its predecessors.
  void LowerH(VertexId u, double h, VertexId next, double next_cost, Queue* queue) {
    internal::LearnedNode& n = learned_.Touch(u);
    n.h = h;
    n.next = next;
    n.next_cost = next_cost;
    queue->push({h, u});
  }

  void MakeH0() {
    HeuristicOptions hopt;
    hopt.smoothness = options_.smoothness_heuristic;
    hopt.risk = options_.risk_heuristic;
    h0_.emplace(graph_->MakeHeuristic(query_.goal, hopt, false));
  }

  void Forget(std::string reason) {
    forget_pending_ = true;
    forget_reason_ = std::move(reason);
    pending_ = Pending{};
  }

  // MPGAA*'s goal condition: next-pointers from s reach the goal, h exact at every step. Results
  // are memoised per search, so a broken chain is walked once.
  bool ChainReachesGoal(VertexId s) {
    walked_.clear();
    bool ok = false;
    const double scale = Tolerance(H(s));
    VertexId v = s;
    for (std::size_t steps = 0;; ++steps) {
      if (graph_->CellIdOf(v) == goal_cell_) {
        ok = true;
        break;
      }
      if (!learned_.Touched(v) || steps > static_cast<std::size_t>(graph_->NumVertices())) break;
      internal::LearnedNode& n = learned_.Raw(v);
      if (n.checked == search_number_) {
        ok = n.chain_ok != 0;
        break;
      }
      walked_.push_back(v);
      if (n.next == kInvalidVertex) break;
      if (std::abs(H(v) - (n.next_cost + H(n.next))) > scale) break;
      v = n.next;
    }
    for (VertexId w : walked_) {
      internal::LearnedNode& n = learned_.Raw(w);
      n.checked = search_number_;
      n.chain_ok = ok ? 1 : 0;
    }
    return ok;
  }

  void Run(SearchSummary* s, const StopWatch& watch) {
    internal::StopChecker stop_checker(options_.stop, watch);
    ++search_number_;
    if (search_number_ == 0) search_number_ = 1;  // 0 means "never checked"
    state_.Begin(static_cast<std::size_t>(graph_->NumVertices()));
    open_.Clear();
    expanded_.clear();
    internal::BestFirstRules rules;  // always re-opens: the learned h need not be consistent
    auto h = [this](VertexId v) { return H(v); };
    graph_->ForEachVertexAt(query_.start, query_.start_heading, [&](VertexId v) {
      internal::SeedBestFirst</*kRoundedKeys=*/false>(rules, h, v, &state_, &open_, s);
    });
    if (stop_checker.CancelledAtStart(s)) return;
    const bool reuse_paths = options_.mode == WarmStart::kMultipath;
    internal::RunBestFirst</*kRoundedKeys=*/false>(
        *graph_, rules, h, &state_, &open_, &stop_checker,
        [&](VertexId v, const SearchNode& node) {
          if (graph_->CellIdOf(v) == goal_cell_) {
            Finish(v, node.g, /*via_chain=*/false, s);
            return true;
          }
          if (reuse_paths && learned_.Touched(v) && ChainReachesGoal(v)) {
            Finish(v, node.g + node.h, /*via_chain=*/true, s);
            return true;
          }
          return false;
        },
        [&](VertexId v) { expanded_.push_back(v); }, s);
    if (s->status == SearchStatus::kBudgetExhausted || s->status == SearchStatus::kTimeLimit) {
      LearnFromTruncatedSearch(s);
    }
  }

  // RTAA*'s update after a search the stop condition cut short (file comment): f_min is the
  // smallest f on OPEN, every closed vertex learns h(v) <- f_min - g(v), and the summary gets the
  // partial path to the open vertex of smallest f (ties: larger g, as the loop's order). OPEN is
  // taken as the sources and the successors of the closed vertices that are not closed
  // themselves, which is exactly the set the loop's heap holds non-stale entries for (plus the
  // entry it popped before stopping).
  void LearnFromTruncatedSearch(SearchSummary* s) {
    if (s->expansions == 0) return;
    double f_min = kInf, best_g = -kInf;
    VertexId best = kInvalidVertex;
    auto consider = [&](VertexId w) {
      if (state_.Closed(w)) return;
      const SearchNode& n = state_.Get(w);
      if (!std::isfinite(n.g)) return;
      const double f = n.g + n.h;
      if (f < f_min || (f == f_min && n.g > best_g)) f_min = f, best_g = n.g, best = w;
    };
    graph_->ForEachVertexAt(query_.start, query_.start_heading, [&](VertexId v) { consider(v); });
    for (VertexId v : expanded_) {
      if (!state_.Closed(v)) continue;  // re-opened since (an inconsistent h)
      graph_->ForEachSuccessor(v, [&](VertexId w, double) { consider(w); });
    }
    if (best == kInvalidVertex || !std::isfinite(f_min)) return;
    std::int64_t learned_count = 0;
    for (VertexId v : expanded_) {
      if (!state_.Closed(v)) continue;
      const double learned = f_min - state_.Get(v).g;
      if (learned > H(v)) {
        learned_.Touch(v).h = learned;
        ++learned_count;
      }
    }
    internal::FillPath(*graph_, state_.PathTo(best), s);
    s->cost = s->breakdown.total;
    s->quality = ResultQuality::kNone;
    if (!s->note.empty()) s->note += "; ";
    s->note += "truncated: " + std::to_string(learned_count) +
               " expanded vertices learned h from the smallest open f; partial path to the open "
               "vertex of smallest f";
    last_open_f_min_ = f_min;
  }

  // Builds the path (A* prefix, then the reused chain), learns h on the expanded vertices and
  // leaves next-pointers along the new prefix.
  void Finish(VertexId reached, double f_star, bool via_chain, SearchSummary* s) {
    std::vector<VertexId> path = state_.PathTo(reached);
    const std::size_t prefix = path.size();
    if (via_chain) {
      for (VertexId v = learned_.Raw(reached).next; v != kInvalidVertex; v = learned_.Raw(v).next) {
        path.push_back(v);
        if (graph_->CellIdOf(v) == goal_cell_) break;
      }
    }
    // Adaptive A*: h(v) <- f* - g(v) on every expanded vertex (g as it ended this search).
    for (VertexId v : expanded_) {
      const double learned = std::max(f_star - state_.Get(v).g, H(v));
      learned_.Touch(v).h = learned;
    }
    // Path pointers along the new prefix, with the current edge costs.
    for (std::size_t i = 0; i + 1 < prefix; ++i) {
      const VertexId u = path[i], v = path[i + 1];
      internal::LearnedNode& n = learned_.Touch(u);
      n.next = v;
      n.next_cost = state_.Get(v).g - state_.Get(u).g;
      graph_->ForEachSuccessor(u, [&](VertexId w, double c) {
        if (w == v) n.next_cost = c;
      });
    }
    internal::FillPath(*graph_, std::move(path), s);
    s->cost = s->breakdown.total;
    s->status = SearchStatus::kSolved;
    s->quality = options_.risk_heuristic ? ResultQuality::kHeuristic : ResultQuality::kExact;
    if (via_chain) {
      s->note =
          "reused " + std::to_string(s->vertices.size() - prefix) + " vertices of an earlier path";
    }
  }

  const Graph* graph_;
  SearchQuery query_;
  WarmStartOptions options_;
  bool initialized_ = false;
  bool forget_pending_ = true;
  std::string forget_reason_;
  std::optional<Heuristic> h0_;
  CellId goal_cell_ = kInvalidCell;
  SearchState state_;
  internal::OpenList open_;
  internal::LazyRecords<internal::LearnedNode> learned_;
  std::uint32_t search_number_ = 0;
  double last_open_f_min_ = std::numeric_limits<double>::infinity();
  std::vector<VertexId> expanded_;
  std::vector<VertexId> walked_;
  std::vector<VertexId> affected_;
  internal::EpochSet seen_;
  Pending pending_;
};

}  // namespace riskplan
