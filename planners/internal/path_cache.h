// Path extraction for the incremental searches that reuses the previous path's unchanged part.
//
// D* Lite's path follows the back-pointers from the start to the goal. Between two repairs the
// robot moves a step and the map changes near it, so most of the path -- its goal side -- is the
// same: rebuilding it with its cost breakdown every repair (an edge's breakdown costs square
// roots and a cell decode) was half of a 2-D repair. The cache keeps the last path reversed
// (goal first) with, per vertex, its cell, its cell's risk and the breakdown of the path from it
// to the goal. Extraction then:
//   1. finds how far from the goal the cached path is still what the back-pointers give, with
//      unchanged risks of the cells entered (edge costs depend only on the moves, the headings
//      and the risk of the cell entered; a back-pointer edge always exists): one record read and
//      one risk read per vertex, no breakdown;
//   2. walks the back-pointers from the start until it meets that valid part (or the goal);
//   3. computes the breakdown only for the new edges.
// The result is the same vertex sequence as a full walk; the breakdown sums the same edges,
// grouped differently (rounding differs in the last bits). Reset() forgets everything, for a
// new search generation.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/search_summary.h"

namespace riskplan::internal {

// a then b: the breakdown of a path made of the edges of `a` followed by those of `b`.
inline CostBreakdown Concatenate(const CostBreakdown& a, const CostBreakdown& b) {
  CostBreakdown r;
  r.horizontal_meters = a.horizontal_meters + b.horizontal_meters;
  r.up_meters = a.up_meters + b.up_meters;
  r.down_meters = a.down_meters + b.down_meters;
  r.distance_cost = a.distance_cost + b.distance_cost;
  r.turn_cost = a.turn_cost + b.turn_cost;
  r.expected_failures = a.expected_failures + b.expected_failures;
  r.failure_probability = 1.0 - (1.0 - a.failure_probability) * (1.0 - b.failure_probability);
  r.risk_cost = a.risk_cost + b.risk_cost;
  r.total = a.total + b.total;
  return r;
}

template <class Graph>
class PathCache {
 public:
  void Reset() {
    vertices_.clear();
    cells_.clear();
    risks_.clear();
    suffix_.clear();
  }
  void Release() {
    Reset();
    index_.reset();
    size_ = 0;
  }

  // The path from `first` along next(v) (the back-pointer; kInvalidVertex if none) to the first
  // vertex at `goal_cell`, into s->vertices, s->path and s->breakdown. False (and the cache
  // reset) if next() fails or the walk exceeds `limit` vertices.
  template <class Next>
  bool Extract(const Graph& graph, VertexId first, CellId goal_cell, Next&& next, std::size_t limit,
               SearchSummary* s) {
    EnsureIndex(static_cast<std::size_t>(graph.NumVertices()));
    const auto& map = graph.map();
    // 1. The valid goal-side part: vertices_[0..valid].
    std::size_t valid = 0;
    if (vertices_.empty()) {
      valid = kNone;
    } else {
      while (valid + 1 < vertices_.size() && next(vertices_[valid + 1]) == vertices_[valid] &&
             map.Risk(graph.CellIdOf(vertices_[valid])) == risks_[valid]) {
        ++valid;
      }
    }
    // 2. The new start-side part, until it meets the valid part or reaches the goal.
    walk_.clear();
    std::size_t join = kNone;
    for (VertexId v = first;;) {
      const std::size_t i = IndexOf(v);
      if (valid != kNone && i <= valid) {
        join = i;
        break;
      }
      walk_.push_back(v);
      if (graph.CellIdOf(v) == goal_cell) break;
      if (walk_.size() > limit) {
        Reset();
        return false;
      }
      v = next(v);
      if (v == kInvalidVertex) {
        Reset();
        return false;
      }
    }
    // 3. Keep vertices_[0..join], append the walk goal-side first, with the new breakdowns.
    if (join == kNone) {
      Reset();
    } else {
      Truncate(join + 1);
      risks_[join] = map.Risk(graph.CellIdOf(vertices_[join]));  // the new edge into it sees this
    }
    for (std::size_t k = walk_.size(); k-- > 0;) Append(graph, walk_[k]);
    s->breakdown = suffix_.back();
    s->vertices.assign(vertices_.rbegin(), vertices_.rend());
    s->path.assign(cells_.rbegin(), cells_.rend());
    return true;
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  void EnsureIndex(std::size_t size) {
    if (size == size_) return;
    index_.reset(static_cast<std::uint32_t*>(std::calloc(size, sizeof(std::uint32_t))));
    if (!index_ && size > 0) throw std::bad_alloc();
    size_ = size;
    Reset();
  }
  // Position of v in vertices_, or kNone (the index array may hold stale positions: checked).
  std::size_t IndexOf(VertexId v) const {
    const std::uint32_t i = index_[static_cast<std::size_t>(v)];
    if (i == 0 || i > vertices_.size() || vertices_[i - 1] != v) return kNone;
    return i - 1;
  }
  void Truncate(std::size_t n) {
    vertices_.resize(n);
    cells_.resize(n);
    risks_.resize(n);
    suffix_.resize(n);
  }
  // Adds v before the current start-side end (v -> vertices_.back() is an edge), or as the goal.
  void Append(const Graph& graph, VertexId v) {
    CostBreakdown b;
    if (!vertices_.empty()) {
      CostBreakdown edge;
      graph.AccumulateEdge(v, vertices_.back(), &edge);
      b = Concatenate(edge, suffix_.back());
    }
    index_[static_cast<std::size_t>(v)] = static_cast<std::uint32_t>(vertices_.size() + 1);
    vertices_.push_back(v);
    cells_.push_back(graph.CellOf(v));
    risks_.push_back(graph.map().Risk(graph.CellIdOf(v)));
    suffix_.push_back(b);
  }

  struct FreeDeleter {
    void operator()(std::uint32_t* p) const { std::free(p); }
  };
  std::unique_ptr<std::uint32_t[], FreeDeleter> index_;  // position + 1 in vertices_, 0 = none
  std::size_t size_ = 0;
  std::vector<VertexId> vertices_;  // goal first
  std::vector<Cell> cells_;
  std::vector<double> risks_;          // risk of the vertex's cell when it was added
  std::vector<CostBreakdown> suffix_;  // breakdown from the vertex to the goal
  std::vector<VertexId> walk_;
};

}  // namespace riskplan::internal
