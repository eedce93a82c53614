// A flat array of per-vertex records with lazy reset by generation stamps (as SearchState does
// for the static searches, on the same StampedArray): re-initialising costs O(1), and a record is
// initialised the first time a generation touches it. Memory comes zeroed from calloc, so pages
// no search touches are never faulted in: a pose graph of millions of vertices costs what the
// searches visit.
//
// `Node` must be trivially copyable, have a `std::uint32_t stamp` member, and a static
// `void Init(Node&)` that sets every other field to its "never seen" value.
#pragma once

#include <cstddef>
#include <cstdint>

#include "riskplan/core/types.h"
#include "riskplan/planners/internal/stamped_array.h"

namespace riskplan::internal {

template <class Node>
class LazyRecords {
 public:
  // Starts a new generation over `size` records; every record reads as fresh afterwards.
  void Begin(std::size_t size) { nodes_.Begin(size); }
  void Release() { nodes_.Release(); }
  std::size_t size() const { return nodes_.size(); }

  bool Touched(VertexId v) const {
    return nodes_[static_cast<std::size_t>(v)].stamp == nodes_.generation();
  }
  // The record of v, initialised if this generation has not touched it.
  Node& Touch(VertexId v) {
    Node& n = nodes_[static_cast<std::size_t>(v)];
    if (n.stamp != nodes_.generation()) {
      Node::Init(n);
      n.stamp = nodes_.generation();
    }
    return n;
  }
  // Read access without initialising: nullptr when v is fresh in this generation.
  const Node* Find(VertexId v) const {
    const Node& n = nodes_[static_cast<std::size_t>(v)];
    return n.stamp == nodes_.generation() ? &n : nullptr;
  }
  // Raw access for records known to be touched (e.g. those in a heap).
  Node& Raw(VertexId v) { return nodes_[static_cast<std::size_t>(v)]; }
  const Node& Raw(VertexId v) const { return nodes_[static_cast<std::size_t>(v)]; }

 private:
  StampedArray<Node> nodes_;
};

// A set of vertices with O(1) insert and O(1) clear (epoch stamps over a calloc'd array), for
// deduplicating the vertices affected by a batch of changed cells without sorting them.
class EpochSet {
 public:
  // Empties the set; `size` is the number of vertices.
  void Clear(std::size_t size) { marks_.Begin(size); }
  // Adds v; false if it was already in the set.
  bool Insert(VertexId v) {
    std::uint32_t& m = marks_[static_cast<std::size_t>(v)];
    if (m == marks_.generation()) return false;
    m = marks_.generation();
    return true;
  }
  bool Contains(VertexId v) const {
    return marks_[static_cast<std::size_t>(v)] == marks_.generation();
  }
  void Release() { marks_.Release(); }

 private:
  StampedArray<std::uint32_t> marks_;
};

}  // namespace riskplan::internal
