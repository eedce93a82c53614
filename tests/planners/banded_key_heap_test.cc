#include "riskplan/planners/internal/banded_key_heap.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <vector>

namespace riskplan::internal {
namespace {

struct Positions {
  std::vector<std::int32_t>* pos;
  std::int32_t& operator()(VertexId v) const { return (*pos)[static_cast<std::size_t>(v)]; }
};
using Heap = BandedKeyHeap<Positions>;

// Few distinct values, so thresholds fall on keys and ties are frequent.
double Draw(std::mt19937_64& rng) { return static_cast<double>(rng() % 12) * 0.5; }

// What a caller may rely on: the heap band's top is a minimum of every queued key; with the heap
// band empty, Bound() is at most every key; KeyOf and Size agree with a plain map.
void ExpectConsistent(const Heap& heap, const std::map<VertexId, Key>& mirror, int step) {
  ASSERT_EQ(heap.Size(), mirror.size()) << "step " << step;
  for (const auto& [u, key] : mirror) {
    ASSERT_TRUE(heap.Contains(u)) << "step " << step;
    ASSERT_TRUE(heap.KeyOf(u) == key) << "step " << step << " vertex " << u;
  }
  if (mirror.empty()) {
    ASSERT_TRUE(heap.Empty());
    return;
  }
  if (heap.HeapBandEmpty()) {
    const Key bound = heap.Bound();
    for (const auto& [u, key] : mirror) {
      ASSERT_FALSE(key < bound) << "step " << step << ": vertex " << u << " below the bound";
    }
    return;
  }
  const auto top = heap.Top();
  ASSERT_TRUE(top.key == mirror.at(top.v)) << "step " << step;
  for (const auto& [u, key] : mirror) {
    ASSERT_FALSE(key < top.key) << "step " << step << ": vertex " << u << " ranks before the top";
  }
}

// Inserts, updates across the threshold in both directions, removes, pops, narrows, flushes and
// re-keys in random order against a map.
TEST(BandedKeyHeap, KeepsTheMinimumAcrossBothBands) {
  constexpr int kVertices = 80;
  std::vector<std::int32_t> pos(kVertices, Heap::kAbsent);
  Heap heap(Positions{&pos});
  std::map<VertexId, Key> mirror;
  std::mt19937_64 rng(17);
  int narrowed = 0, flushed = 0, rekeyed = 0, bucket_seen = 0;
  for (int step = 0; step < 40000; ++step) {
    const auto v = static_cast<VertexId>(rng() % kVertices);
    const Key k{Draw(rng), Draw(rng)};
    enum class Op { kNarrow, kFlush, kRekey, kRemove, kPop, kUpdate };
    const int roll = static_cast<int>(rng() % 40);
    const Op op = roll == 0   ? Op::kNarrow
                  : roll == 1 ? Op::kFlush
                  : roll == 2 ? Op::kRekey
                  : roll < 8  ? Op::kRemove
                  : roll < 14 ? Op::kPop
                              : Op::kUpdate;
    switch (heap.Contains(v) || op < Op::kRemove ? op : Op::kUpdate) {
      case Op::kNarrow:
        if (!heap.Banded()) ++narrowed;
        heap.Narrow(Draw(rng));
        break;
      case Op::kFlush:
        heap.Flush();
        ++flushed;
        ASSERT_FALSE(heap.Banded());
        ASSERT_EQ(heap.BucketSize(), 0u);
        break;
      case Op::kRekey: {
        std::vector<Key> fresh(kVertices);
        for (Key& f : fresh) f = {Draw(rng), Draw(rng)};
        const double threshold =
            rng() % 4 == 0 ? std::numeric_limits<double>::infinity() : Draw(rng);
        heap.RekeyAll([&](VertexId u) { return fresh[static_cast<std::size_t>(u)]; },
                      [](VertexId) {}, threshold);
        for (auto& [u, key] : mirror) key = fresh[static_cast<std::size_t>(u)];
        ++rekeyed;
        break;
      }
      case Op::kRemove:
        heap.Remove(v);
        ASSERT_EQ(pos[static_cast<std::size_t>(v)], Heap::kAbsent);
        mirror.erase(v);
        break;
      case Op::kPop:
        if (heap.HeapBandEmpty()) break;
        mirror.erase(heap.Top().v);
        heap.Pop();
        break;
      case Op::kUpdate:  // also the insertion of a vertex not queued
        if (heap.Contains(v)) {
          heap.Update(v, k);
        } else {
          heap.Insert(v, k);
        }
        mirror[v] = k;
        break;
    }
    bucket_seen += heap.BucketSize() > 0 ? 1 : 0;
    ExpectConsistent(heap, mirror, step);
  }
  // The sequence exercised what it claims to.
  EXPECT_GT(narrowed, 100);
  EXPECT_GT(flushed, 100);
  EXPECT_GT(rekeyed, 100);
  EXPECT_GT(bucket_seen, 10000);
}

// Popping in the callers' way (the top while the heap band holds one, otherwise a flush) yields
// every key in order.
TEST(BandedKeyHeap, DrainsInOrderThroughFlushes) {
  constexpr int kVertices = 500;
  std::vector<std::int32_t> pos(kVertices, Heap::kAbsent);
  Heap heap(Positions{&pos});
  std::mt19937_64 rng(3);
  heap.Narrow(2.0);
  for (VertexId v = 0; v < kVertices; ++v) heap.Insert(v, {Draw(rng), Draw(rng)});
  ASSERT_GT(heap.BucketSize(), 0u);
  Key last{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  std::size_t popped = 0;
  while (!heap.Empty()) {
    if (heap.HeapBandEmpty()) {
      ASSERT_FALSE(heap.Bound() < last);
      heap.Flush();
      heap.Narrow(last.k1 + 1.0);
      continue;
    }
    const auto top = heap.Top();
    ASSERT_FALSE(top.key < last) << "out of order after " << popped;
    last = top.key;
    heap.Pop();
    ++popped;
  }
  EXPECT_EQ(popped, static_cast<std::size_t>(kVertices));
}

}  // namespace
}  // namespace riskplan::internal
