// The priority queue U of the incremental searches (D* Lite, Anytime D*): an indexed d-ary
// min-heap of (key, vertex) with Insert, Update (decrease- or increase-key) and Remove, as
// Koenig & Likhachev (2002) assume. A vertex is in the heap at most once; its position lives in
// the caller's per-vertex record (the `Positions` policy), so membership is one load and no
// separate vertex-sized array is touched.
//
// Keys compare lexicographically: [k1; k2] < [k1'; k2'] iff k1 < k1' or (k1 == k1' and k2 < k2').
// The heap stores each component as an unsigned integer of the same order (the IEEE bits with
// the sign folded, -0 taken as +0), so a comparison is one branch-free 128-bit compare instead
// of up to three floating-point compares and two branches; Top and KeyOf decode them exactly.
// Callgrind on D* Lite repairs (lak303d, riskplan navigate): the two-double compare was 9 % of a
// repair's instructions, with data-dependent branches (first components tie often on grids);
// the integer form executes 5 % more instructions in all but mispredicts 19 % fewer branches
// (simulated) and takes 9-10 % less CPU (docs/notes/incremental.md).
// d = 4 by default: shallower than a binary heap.
// tests/benchmarks/planners_incremental_benchmark.cc compares d = 2 for D* Lite: no difference
// beyond noise (2-D repair 19.2-19.7 vs 18.4-21.0 us, pose 221-230 vs 219-225 us CPU), since a
// repair makes only ~100 (2-D) to ~1,800 (pose) heap operations and its time goes to expansions and
// lookaheads.
#pragma once

#include <bit>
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
  Entry Top() const { return At(0); }
  Entry At(std::size_t i) const { return {Decode(heap_[i]), heap_[i].v}; }
  bool Contains(VertexId v) const { return pos_(v) >= 0; }
  Key KeyOf(VertexId v) const { return Decode(heap_[static_cast<std::size_t>(pos_(v))]); }

  // Precondition: v is not in the heap.
  void Insert(VertexId v, const Key& k) {
    heap_.push_back(Encode(k, v));
    SiftUp(heap_.size() - 1);
  }
  // Precondition: v is in the heap. Moves it up or down as the new key requires.
  void Update(VertexId v, const Key& k) {
    const std::size_t i = static_cast<std::size_t>(pos_(v));
    const Slot old = heap_[i];
    heap_[i] = Encode(k, v);
    if (Less(heap_[i], old)) {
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
    for (const Slot& e : heap_) pos_(e.v) = -1;
    heap_.clear();
  }
  // Replaces every key by `rekey(v)` and restores the heap order in O(n) (Floyd), for the
  // anytime searches that re-prioritise all of OPEN between iterations.
  template <class F>
  void RekeyAll(F&& rekey) {
    for (Slot& e : heap_) e = Encode(rekey(e.v), e.v);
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
      heap_[i] = Encode(rekey(heap_[i].v), heap_[i].v);
    }
    Heapify();
  }
  // Removes every entry whose key satisfies `pred`, handing each to `take(v, key)` (which then
  // owns v's position), and restores the order of the rest in O(n).
  template <class Pred, class Take>
  void ExtractIf(Pred&& pred, Take&& take) {
    RekeyAndExtract([](VertexId, const Key& k) { return k; }, [](VertexId) {}, pred, take);
  }
  // As ExtractIf, with every key first replaced by rekey(v, old key); `prefetch(v)` is called
  // kPrefetchAhead entries ahead, as in RekeyAll.
  template <class F, class P, class Pred, class Take>
  void RekeyAndExtract(F&& rekey, P&& prefetch, Pred&& pred, Take&& take) {
    constexpr std::size_t kPrefetchAhead = 16;
    const std::size_t n = heap_.size();
    for (std::size_t i = 0; i < n && i < kPrefetchAhead; ++i) prefetch(heap_[i].v);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i + kPrefetchAhead < n) prefetch(heap_[i + kPrefetchAhead].v);
      const VertexId v = heap_[i].v;
      const Key k = rekey(v, Decode(heap_[i]));
      if (pred(k)) {
        take(v, k);
      } else {
        pos_(v) = static_cast<std::int32_t>(kept);
        heap_[kept++] = Encode(k, v);
      }
    }
    heap_.resize(kept);
    Heapify();
  }
  // Adds an entry without restoring the order: only right before RekeyAndExtract or ExtractIf,
  // which restore it.
  void AppendUnordered(VertexId v, const Key& k) {
    pos_(v) = static_cast<std::int32_t>(heap_.size());
    heap_.push_back(Encode(k, v));
  }
  void Release() {
    heap_.clear();
    heap_.shrink_to_fit();
  }

 private:
  // A key as two unsigned integers ordered as the doubles are (hi: k1, lo: k2), and its vertex.
  struct Slot {
    std::uint64_t hi;
    std::uint64_t lo;
    VertexId v;
  };
  static constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
  // Non-negative doubles: set the sign bit; negative ones: flip every bit. Adding 0.0 turns -0
  // into +0, which the doubles compare equal to. (NaN keys are not allowed.)
  static std::uint64_t Ordered(double x) {
    const auto b = std::bit_cast<std::uint64_t>(x + 0.0);
    return b ^ ((std::uint64_t{0} - (b >> 63)) | kSign);
  }
  static double Unordered(std::uint64_t u) {
    return std::bit_cast<double>(u ^ (((u >> 63) - 1) | kSign));
  }
  static Slot Encode(const Key& k, VertexId v) { return {Ordered(k.k1), Ordered(k.k2), v}; }
  static Key Decode(const Slot& s) { return {Unordered(s.hi), Unordered(s.lo)}; }
  static bool Less(const Slot& a, const Slot& b) {
    using U = unsigned __int128;
    return ((U{a.hi} << 64) | a.lo) < ((U{b.hi} << 64) | b.lo);
  }

  // Floyd's bottom-up construction: O(n).
  void Heapify() {
    if (heap_.size() < 2) return;
    for (std::size_t i = (heap_.size() - 2) / kArity + 1; i-- > 0;) SiftDown(i);
  }
  void RemoveAt(std::size_t i) {
    pos_(heap_[i].v) = -1;
    const Slot last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    const Slot old = heap_[i];
    heap_[i] = last;
    if (Less(last, old)) {
      SiftUp(i);
    } else {
      SiftDown(i);
    }
  }
  void SiftUp(std::size_t i) {
    const Slot e = heap_[i];
    while (i > 0) {
      const std::size_t p = (i - 1) / kArity;
      if (!Less(e, heap_[p])) break;
      heap_[i] = heap_[p];
      pos_(heap_[i].v) = static_cast<std::int32_t>(i);
      i = p;
    }
    heap_[i] = e;
    pos_(e.v) = static_cast<std::int32_t>(i);
  }
  // The first of the smallest children of i (the one a left-to-right scan keeps), or n when i
  // has none. With all four children of a 4-ary heap present (every level but the last) it is a
  // tournament of three selects instead of a loop of data-dependent branches: two pairs, each
  // keeping its left child on a tie, then the left winner on a tie. The choice is the scan's.
  std::size_t SmallestChild(std::size_t i, std::size_t n) const {
    const std::size_t first = kArity * i + 1;
    if (first >= n) return n;
    const Slot* h = heap_.data();
    if constexpr (kArity == 4) {
      if (first + 4 <= n) {
        const std::size_t a = first + static_cast<std::size_t>(Less(h[first + 1], h[first]));
        const std::size_t b =
            first + 2 + static_cast<std::size_t>(Less(h[first + 3], h[first + 2]));
        return Less(h[b], h[a]) ? b : a;
      }
    }
    const std::size_t end = first + kArity < n ? first + kArity : n;
    std::size_t best = first;
    for (std::size_t c = first + 1; c < end; ++c) {
      if (Less(h[c], h[best])) best = c;
    }
    return best;
  }
  void SiftDown(std::size_t i) {
    const Slot e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t best = SmallestChild(i, n);
      if (best == n || !Less(heap_[best], e)) break;
      heap_[i] = heap_[best];
      pos_(heap_[i].v) = static_cast<std::int32_t>(i);
      i = best;
    }
    heap_[i] = e;
    pos_(e.v) = static_cast<std::int32_t>(i);
  }

  Positions pos_;
  std::vector<Slot> heap_;
};

}  // namespace riskplan::internal
