// The open list of the best-first searches: a binary min-heap of (f, tie, vertex) with lazy
// deletion (a vertex whose g improved is pushed again; the search skips stale entries on pop by
// comparing the entry's f with the vertex's current f). Entries of equal f are ordered by `tie`,
// smaller first: the search stores -g (larger g first), g (smaller g first) or 0 (no preference,
// TieBreaking in search_options.h), as a float since it only orders ties, so an entry is 16 bytes.
#pragma once

#include <algorithm>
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
};
static_assert(sizeof(OpenEntry) == 16);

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

class OpenList {
 public:
  void Clear() { heap_.clear(); }
  bool Empty() const { return heap_.empty(); }
  std::size_t Size() const { return heap_.size(); }
  const OpenEntry& Top() const { return heap_.front(); }

  void Push(const OpenEntry& e) {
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
  void ReplaceTop(const OpenEntry& e) {
    OpenEntry* h = heap_.data();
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
  OpenEntry Pop() {
    const OpenEntry top = heap_.front();
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n > 0) {
      OpenEntry* h = heap_.data();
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
  static bool Less(const OpenEntry& a, const OpenEntry& b) {
    // Branch-free: the outcome is data-dependent and mispredicts as a branch.
    return static_cast<bool>(static_cast<int>(a.f < b.f) |
                             (static_cast<int>(a.f == b.f) & static_cast<int>(a.tie < b.tie)));
  }
  std::vector<OpenEntry> heap_;
};

}  // namespace riskplan::internal
