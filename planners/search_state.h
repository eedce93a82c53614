// Per-search state with lazy reset: every vertex record carries the generation (search number)
// that last wrote it, so starting a new search costs O(1) instead of clearing the arrays. The
// array is allocated zeroed by the operating system (calloc), so untouched pages cost nothing
// (internal/stamped_array.h).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/internal/stamped_array.h"

namespace riskplan {

struct SearchNode {
  double g;
  double h;  // heuristic, computed once per vertex per search
  VertexId parent;
  std::uint32_t stamp;  // 2 * generation + closed
};

class SearchState {
 public:
  // Starts a new search over `num_vertices` vertices.
  void Begin(std::size_t num_vertices) { nodes_.Begin(num_vertices); }
  void Release() { nodes_.Release(); }

  bool Seen(VertexId v) const {
    return (nodes_[static_cast<std::size_t>(v)].stamp >> 1) == nodes_.generation();
  }
  bool Closed(VertexId v) const {
    return nodes_[static_cast<std::size_t>(v)].stamp == 2 * nodes_.generation() + 1;
  }
  void Close(VertexId v) { nodes_[static_cast<std::size_t>(v)].stamp |= 1u; }
  void Reopen(VertexId v) { nodes_[static_cast<std::size_t>(v)].stamp &= ~1u; }
  // The record of v, initialised (g = infinity, h unset) if this search has not touched it.
  SearchNode& Touch(VertexId v, bool* fresh) {
    SearchNode& n = nodes_[static_cast<std::size_t>(v)];
    *fresh = (n.stamp >> 1) != nodes_.generation();
    if (*fresh) {
      n.g = std::numeric_limits<double>::infinity();
      n.parent = kInvalidVertex;
      n.stamp = 2 * nodes_.generation();
    }
    return n;
  }
  const SearchNode& Get(VertexId v) const { return nodes_[static_cast<std::size_t>(v)]; }
  SearchNode& Get(VertexId v) { return nodes_[static_cast<std::size_t>(v)]; }
  double G(VertexId v) const {
    return Seen(v) ? nodes_[static_cast<std::size_t>(v)].g
                   : std::numeric_limits<double>::infinity();
  }
  std::size_t size() const { return nodes_.size(); }
  // The search tree's path from its root (a source of this search) to v, along the parent
  // pointers: root first.
  std::vector<VertexId> PathTo(VertexId v) const {
    std::vector<VertexId> path;
    for (; v != kInvalidVertex; v = Get(v).parent) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
  }

 private:
  // The stamp holds 2 * generation + closed: the count wraps after 2^31 - 1 searches.
  internal::StampedArray<SearchNode, (1u << 31) - 1> nodes_;
};

}  // namespace riskplan
