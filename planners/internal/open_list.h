// The open list of the best-first searches: a binary min-heap with lazy deletion (a vertex whose
// g improved is pushed again; the search skips stale entries on pop by comparing the entry's key
// with the vertex's current one). Entries of equal first key are ordered by `tie`, smaller first:
// larger g first, smaller g first or no preference (TieBreaking in search_options.h). Two entry
// types share the heap:
// - OpenEntry: f as computed and the tie as a float (-g, g or 0), compared as floating point;
// - RoundedOpenEntry: the searches' rounded keys (OrderKey) packed into integers so that one
//   unsigned 128-bit comparison orders by (key, tie, vertex): the heap's comparisons, most of its
//   work, cost a third of the floating-point ones. The vertex decides among entries equal in
//   both keys, which makes the order independent of the heap's layout.
// Both are 16 bytes.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/search_options.h"

namespace riskplan::internal {

struct OpenEntry {
  double f;
  float tie;  // second key among equal f, smaller first
  VertexId v;

  // Branch-free: the outcome is data-dependent and mispredicts as a branch.
  static bool Less(const OpenEntry& a, const OpenEntry& b) {
    return static_cast<bool>(static_cast<int>(a.f < b.f) |
                             (static_cast<int>(a.f == b.f) & static_cast<int>(a.tie < b.tie)));
  }
};
static_assert(sizeof(OpenEntry) == 16);

// f as an unsigned integer that orders like the double (negative values included): the sign bit
// flipped for f >= 0, every bit for f < 0.
inline std::uint64_t OrderedBits(double f) {
  const auto bits = std::bit_cast<std::uint64_t>(f);
  const std::uint64_t negative = static_cast<std::uint64_t>(static_cast<std::int64_t>(bits) >> 63);
  return bits ^ (negative | (std::uint64_t{1} << 63));
}

struct RoundedOpenEntry {
  std::uint64_t f;    // OrderedBits(OrderKey(f))
  VertexId v;         // third key (the low half of the second word, with `tie` above it)
  std::uint32_t tie;  // second key: TieCode
  static bool Less(const RoundedOpenEntry& a, const RoundedOpenEntry& b) {
    return Packed(a) < Packed(b);
  }

 private:
  static unsigned __int128 Packed(const RoundedOpenEntry& e) {
    return (static_cast<unsigned __int128>(e.f) << 64) |
           ((static_cast<std::uint64_t>(e.tie) << 32) | static_cast<std::uint32_t>(e.v));
  }
};
static_assert(sizeof(RoundedOpenEntry) == 16);

// The first key of an entry with priority f: f with its 20 lowest mantissa bits cleared (a
// relative rounding below 2^-32), so that priorities equal up to rounding noise tie exactly and
// the tie-breaking rule decides among them. f >= 0.
inline double OrderKey(double f) {
  std::uint64_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits &= ~((std::uint64_t{1} << 20) - 1);
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// The second key of an entry with cost-so-far g under `rule`.
inline float TieKey(TieBreaking rule, double g) {
  switch (rule) {
    case TieBreaking::kLargerG:
      return static_cast<float>(-g);
    case TieBreaking::kSmallerG:
      return static_cast<float>(g);
    case TieBreaking::kNone:
      break;
  }
  return 0.0f;
}

// The second key of a RoundedOpenEntry as an integer, smaller first, computed without a branch on
// the rule: the float g's bits (which order like g >= 0), inverted for larger g first, zero for no
// preference. Same order as TieKey.
class TieCode {
 public:
  explicit TieCode(TieBreaking rule)
      : keep_(rule == TieBreaking::kNone ? 0u : ~0u),
        flip_(rule == TieBreaking::kLargerG ? ~0u : 0u) {}
  std::uint32_t operator()(double g) const {
    return (std::bit_cast<std::uint32_t>(static_cast<float>(g)) & keep_) ^ flip_;
  }

 private:
  std::uint32_t keep_, flip_;
};

template <class Entry>
class BasicOpenList {
 public:
  using value_type = Entry;
  void Clear() { heap_.clear(); }
  bool Empty() const { return heap_.empty(); }
  std::size_t Size() const { return heap_.size(); }
  const Entry& Top() const { return heap_.front(); }

  void Push(const Entry& e) {
    heap_.push_back(e);
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t p = (i - 1) / 2;
      if (!Less(e, heap_[p])) break;
      heap_[i] = heap_[p];
      i = p;
    }
    heap_[i] = e;
  }

  // Pop() then Push(e) in one sift-down from the root: the search expanding the top entry hands
  // its first improved successor here. With larger-g tie-breaking that successor is usually the
  // next minimum, so the sift stops at once.
  void ReplaceTop(const Entry& e) {
    Entry* h = heap_.data();
    const std::size_t n = heap_.size();
    std::size_t i = 0;
    for (;;) {
      std::size_t c = 2 * i + 1;
      if (c >= n) break;
      if (c + 1 < n) c += static_cast<std::size_t>(Less(h[c + 1], h[c]));
      if (!Less(h[c], e)) break;
      h[i] = h[c];
      i = c;
    }
    h[i] = e;
  }

  // Bottom-up: the hole left by the top walks down along the smaller children to a leaf (one
  // comparison per level), then the last entry, which is usually among the largest, climbs back
  // from there (rarely more than a level or two).
  Entry Pop() {
    const Entry top = heap_.front();
    const Entry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n > 0) {
      Entry* h = heap_.data();
      std::size_t i = 0;
      for (;;) {
        std::size_t c = 2 * i + 1;
        if (c >= n) break;
        if (c + 1 < n) c += static_cast<std::size_t>(Less(h[c + 1], h[c]));
        h[i] = h[c];
        i = c;
      }
      while (i > 0) {
        const std::size_t p = (i - 1) / 2;
        if (!Less(last, h[p])) break;
        h[i] = h[p];
        i = p;
      }
      h[i] = last;
    }
    return top;
  }

  void Release() {
    heap_.clear();
    heap_.shrink_to_fit();
  }

 private:
  static bool Less(const Entry& a, const Entry& b) { return Entry::Less(a, b); }
  std::vector<Entry> heap_;
};

using OpenList = BasicOpenList<OpenEntry>;
using RoundedOpenList = BasicOpenList<RoundedOpenEntry>;

}  // namespace riskplan::internal
