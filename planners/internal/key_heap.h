// The priority queue U of the incremental searches (D* Lite, Anytime D*): an indexed d-ary
// min-heap of (key, vertex) with Insert, Update (decrease- or increase-key) and Remove, as
// Koenig & Likhachev (2002) assume. A vertex is in the heap at most once; its position lives in
// the caller's per-vertex record (the `Positions` policy), so membership is one load and no
// separate vertex-sized array is touched.
//
// Keys compare lexicographically: [k1; k2] < [k1'; k2'] iff k1 < k1' or (k1 == k1' and k2 < k2').
// d = 4 by default: shallower than a binary heap.
// tests/benchmarks/planners_incremental_benchmark.cc compares d = 2 for D* Lite: no difference
// beyond noise (2-D repair 19.2-19.7 vs 18.4-21.0 us, pose 221-230 vs 219-225 us CPU), since a
// repair makes only ~100 (2-D) to ~1,800 (pose) heap operations and its time goes to expansions and
// lookaheads.
#pragma once

#include <cstdint>
#include <vector>

#include "riskplan/core/types.h"

namespace riskplan::internal {

struct Key {
  double k1 = 0.0;
  double k2 = 0.0;
  friend bool operator<(const Key& a, const Key& b) {
    return a.k1 < b.k1 || (a.k1 == b.k1 && a.k2 < b.k2);
  }
  friend bool operator==(const Key& a, const Key& b) = default;
};

// `Positions` maps a vertex to a std::int32_t& holding its heap position, -1 when absent. The
// heap writes it on every move; the caller initialises it to -1 and never writes it otherwise.
template <class Positions, int kArity = 4>
class IndexedKeyHeap {
 public:
  static_assert(kArity >= 2);
  struct Entry {
    Key key;
    VertexId v;
  };

  explicit IndexedKeyHeap(Positions positions) : pos_(positions) {}

  bool Empty() const { return heap_.empty(); }
  std::size_t Size() const { return heap_.size(); }
  const Entry& Top() const { return heap_.front(); }
  const Entry& At(std::size_t i) const { return heap_[i]; }
  bool Contains(VertexId v) const { return pos_(v) >= 0; }
  const Key& KeyOf(VertexId v) const { return heap_[static_cast<std::size_t>(pos_(v))].key; }

  // Precondition: v is not in the heap.
  void Insert(VertexId v, const Key& k) {
    heap_.push_back({k, v});
    SiftUp(heap_.size() - 1);
  }
  // Precondition: v is in the heap. Moves it up or down as the new key requires.
  void Update(VertexId v, const Key& k) {
    const std::size_t i = static_cast<std::size_t>(pos_(v));
    const Key old = heap_[i].key;
    heap_[i].key = k;
    if (k < old) {
      SiftUp(i);
    } else {
      SiftDown(i);
    }
  }
  void Pop() { RemoveAt(0); }
  // Precondition: v is in the heap.
  void Remove(VertexId v) { RemoveAt(static_cast<std::size_t>(pos_(v))); }

  // Forgets every entry without touching the vertex records: only for callers that invalidate
  // all records at once (a new generation of lazily reset state).
  void Forget() { heap_.clear(); }
  // Removes every entry, marking each vertex absent.
  void Clear() {
    for (const Entry& e : heap_) pos_(e.v) = -1;
    heap_.clear();
  }
  // Replaces every key by `rekey(v)` and restores the heap order in O(n) (Floyd), for the
  // anytime searches that re-prioritise all of OPEN between iterations.
  template <class F>
  void RekeyAll(F&& rekey) {
    for (Entry& e : heap_) e.key = rekey(e.v);
    Heapify();
  }
  // As RekeyAll, calling `prefetch(v)` kPrefetchAhead entries before `rekey(v)`: when rekey
  // reads a per-vertex record (a random load per entry, most of a large heap's re-keying time),
  // the loads then overlap.
  template <class F, class P>
  void RekeyAll(F&& rekey, P&& prefetch) {
    constexpr std::size_t kPrefetchAhead = 16;
    const std::size_t n = heap_.size();
    for (std::size_t i = 0; i < n && i < kPrefetchAhead; ++i) prefetch(heap_[i].v);
    for (std::size_t i = 0; i < n; ++i) {
      if (i + kPrefetchAhead < n) prefetch(heap_[i + kPrefetchAhead].v);
      heap_[i].key = rekey(heap_[i].v);
    }
    Heapify();
  }
  void Release() {
    heap_.clear();
    heap_.shrink_to_fit();
  }

 private:
  // Floyd's bottom-up construction: O(n).
  void Heapify() {
    if (heap_.size() < 2) return;
    for (std::size_t i = (heap_.size() - 2) / kArity + 1; i-- > 0;) SiftDown(i);
  }
  void RemoveAt(std::size_t i) {
    pos_(heap_[i].v) = -1;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    const Key old = heap_[i].key;
    heap_[i] = last;
    if (last.key < old) {
      SiftUp(i);
    } else {
      SiftDown(i);
    }
  }
  void SiftUp(std::size_t i) {
    const Entry e = heap_[i];
    while (i > 0) {
      const std::size_t p = (i - 1) / kArity;
      if (!(e.key < heap_[p].key)) break;
      heap_[i] = heap_[p];
      pos_(heap_[i].v) = static_cast<std::int32_t>(i);
      i = p;
    }
    heap_[i] = e;
    pos_(e.v) = static_cast<std::int32_t>(i);
  }
  void SiftDown(std::size_t i) {
    const Entry e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      const std::size_t end = first + kArity < n ? first + kArity : n;
      std::size_t best = first;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (heap_[c].key < heap_[best].key) best = c;
      }
      if (!(heap_[best].key < e.key)) break;
      heap_[i] = heap_[best];
      pos_(heap_[i].v) = static_cast<std::int32_t>(i);
      i = best;
    }
    heap_[i] = e;
    pos_(e.v) = static_cast<std::int32_t>(i);
  }

  Positions pos_;
  std::vector<Entry> heap_;
};

}  // namespace riskplan::internal
