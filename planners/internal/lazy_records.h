// A flat array of per-vertex records with lazy reset by generation stamps (as SearchState does
// for the static searches): re-initialising costs O(1), and a record is initialised the first
// time a generation touches it. Memory comes zeroed from calloc, so pages no search touches are
// never faulted in: a pose graph of millions of vertices costs what the searches visit.
//
// `Node` must be trivially copyable, have a `std::uint32_t stamp` member, and a static
// `void Init(Node&)` that sets every other field to its "never seen" value.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

#include "riskplan/core/types.h"

namespace riskplan::internal {

template <class Node>
class LazyRecords {
  static_assert(std::is_trivially_copyable_v<Node>);

 public:
  // Starts a new generation over `size` records; every record reads as fresh afterwards.
  void Begin(std::size_t size) {
    if (size != size_) {
      nodes_.reset(static_cast<Node*>(std::calloc(size, sizeof(Node))));
      if (!nodes_ && size > 0) throw std::bad_alloc();
      size_ = size;
      generation_ = 0;
    }
    if (++generation_ == 0) {  // wrapped after 2^32 generations: clear once
      for (std::size_t i = 0; i < size_; ++i) nodes_[i].stamp = 0;
      generation_ = 1;
    }
  }
  void Release() {
    nodes_.reset();
    size_ = 0;
    generation_ = 0;
  }
  std::size_t size() const { return size_; }

  bool Touched(VertexId v) const {
    return nodes_[static_cast<std::size_t>(v)].stamp == generation_;
  }
  // The record of v, initialised if this generation has not touched it.
  Node& Touch(VertexId v) {
    Node& n = nodes_[static_cast<std::size_t>(v)];
    if (n.stamp != generation_) {
      Node::Init(n);
      n.stamp = generation_;
    }
    return n;
  }
  // Read access without initialising: nullptr when v is fresh in this generation.
  const Node* Find(VertexId v) const {
    const Node& n = nodes_[static_cast<std::size_t>(v)];
    return n.stamp == generation_ ? &n : nullptr;
  }
  // Raw access for records known to be touched (e.g. those in a heap).
  Node& Raw(VertexId v) { return nodes_[static_cast<std::size_t>(v)]; }
  const Node& Raw(VertexId v) const { return nodes_[static_cast<std::size_t>(v)]; }

 private:
  struct FreeDeleter {
    void operator()(Node* p) const { std::free(p); }
  };
  std::unique_ptr<Node[], FreeDeleter> nodes_;
  std::size_t size_ = 0;
  std::uint32_t generation_ = 0;
};

// A set of vertices with O(1) insert and O(1) clear (epoch stamps over a calloc'd array), for
// deduplicating the vertices affected by a batch of changed cells without sorting them.
class EpochSet {
 public:
  // Empties the set; `size` is the number of vertices.
  void Clear(std::size_t size) {
    if (size != size_) {
      marks_.reset(static_cast<std::uint32_t*>(std::calloc(size, sizeof(std::uint32_t))));
      if (!marks_ && size > 0) throw std::bad_alloc();
      size_ = size;
      epoch_ = 0;
    }
    if (++epoch_ == 0) {
      for (std::size_t i = 0; i < size_; ++i) marks_[i] = 0;
      epoch_ = 1;
    }
  }
  // Adds v; false if it was already in the set.
  bool Insert(VertexId v) {
    std::uint32_t& m = marks_[static_cast<std::size_t>(v)];
    if (m == epoch_) return false;
    m = epoch_;
    return true;
  }
  bool Contains(VertexId v) const { return marks_[static_cast<std::size_t>(v)] == epoch_; }
  void Release() {
    marks_.reset();
    size_ = 0;
  }

 private:
  struct FreeDeleter {
    void operator()(std::uint32_t* p) const { std::free(p); }
  };
  std::unique_ptr<std::uint32_t[], FreeDeleter> marks_;
  std::size_t size_ = 0;
  std::uint32_t epoch_ = 0;
};

}  // namespace riskplan::internal
