// Per-search state with lazy reset: every vertex record carries the generation (search number)
// that last wrote it, so starting a new search costs O(1) instead of clearing the arrays. The
// array is allocated zeroed by the operating system (calloc), so untouched pages cost nothing.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

#include "riskplan/core/types.h"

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
  void Begin(std::size_t num_vertices) {
    if (num_vertices != size_) {
      nodes_.reset(static_cast<SearchNode*>(std::calloc(num_vertices, sizeof(SearchNode))));
      if (!nodes_ && num_vertices > 0) throw std::bad_alloc();
      size_ = num_vertices;
      generation_ = 0;
    }
    if (++generation_ >= (1u << 31)) {  // wrapped: clear once every 2^31 searches
      for (std::size_t i = 0; i < size_; ++i) nodes_[i].stamp = 0;
      generation_ = 1;
    }
  }
  void Release() {
    nodes_.reset();
    size_ = 0;
    generation_ = 0;
  }

  bool Seen(VertexId v) const {
    return (nodes_[static_cast<std::size_t>(v)].stamp >> 1) == generation_;
  }
  bool Closed(VertexId v) const {
    return nodes_[static_cast<std::size_t>(v)].stamp == 2 * generation_ + 1;
  }
  void Close(VertexId v) { nodes_[static_cast<std::size_t>(v)].stamp |= 1u; }
  void Reopen(VertexId v) { nodes_[static_cast<std::size_t>(v)].stamp &= ~1u; }
  // The record of v, initialised (g = infinity, h unset) if this search has not touched it.
  SearchNode& Touch(VertexId v, bool* fresh) {
    SearchNode& n = nodes_[static_cast<std::size_t>(v)];
    *fresh = (n.stamp >> 1) != generation_;
    if (*fresh) {
      n.g = std::numeric_limits<double>::infinity();
      n.parent = kInvalidVertex;
      n.stamp = 2 * generation_;
    }
    return n;
  }
  const SearchNode& Get(VertexId v) const { return nodes_[static_cast<std::size_t>(v)]; }
  SearchNode& Get(VertexId v) { return nodes_[static_cast<std::size_t>(v)]; }
  double G(VertexId v) const {
    return Seen(v) ? nodes_[static_cast<std::size_t>(v)].g
                   : std::numeric_limits<double>::infinity();
  }
  std::size_t size() const { return size_; }

 private:
  struct FreeDeleter {
    void operator()(SearchNode* p) const { std::free(p); }
  };
  std::unique_ptr<SearchNode[], FreeDeleter> nodes_;
  std::size_t size_ = 0;
  std::uint32_t generation_ = 0;
};

}  // namespace riskplan
