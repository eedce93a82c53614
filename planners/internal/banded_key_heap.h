// The incremental searches' queue U, in two bands: an indexed heap (key_heap.h) for the keys
// whose first component lies below a threshold, and an unordered bucket for the rest.
//
// Why: after a search ends, most vertices a repair queues lie above the start's key and will not
// be expanded by it (3-D navigation, median replan: about 1,300 vertices queued or re-keyed by
// the change processing, 16 expanded). In one indexed heap of ~55,000 entries each of those
// operations sifts through the heap and writes positions into scattered vertex records; in the
// bucket it is an append or an overwrite in place. The heap band stays small, so its sifts are
// short too.
//
// Invariant: every key in the heap band has k1 < threshold, every key in the bucket k1 >=
// threshold. The minimum is therefore the heap band's top while that band is not empty; when it
// is, Bound() is a lower bound of every queued key, and the caller either stops (its termination
// test holds for the bound, hence for every key) or calls Flush(), which moves the bucket into the
// heap band and drops the threshold. The caller picks a new threshold with Narrow() when a search
// ends. Positions: >= 0 in the heap band (as in IndexedKeyHeap), -1 absent, <= -2 in the bucket
// (-2 - index).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/planners/internal/key_heap.h"

namespace riskplan::internal {

template <class Positions, int kArity = 4>
class BandedKeyHeap {
 public:
  using Entry = typename IndexedKeyHeap<Positions, kArity>::Entry;
  static constexpr std::int32_t kAbsent = -1;

  explicit BandedKeyHeap(Positions positions) : pos_(positions), heap_(positions) {}

  bool Empty() const { return heap_.Empty() && bucket_.empty(); }
  std::size_t Size() const { return heap_.Size() + bucket_.size(); }
  std::size_t BucketSize() const { return bucket_.size(); }
  bool Banded() const { return banded_; }
  bool Contains(VertexId v) const { return pos_(v) != kAbsent; }
  Key KeyOf(VertexId v) const {
    const std::int32_t p = pos_(v);
    return p >= 0 ? heap_.KeyOf(v) : bucket_[BucketIndex(p)].key;
  }

  // The heap band: its top is the minimum of all keys while it is not empty.
  bool HeapBandEmpty() const { return heap_.Empty(); }
  // Precondition: !HeapBandEmpty().
  Entry Top() const { return heap_.Top(); }
  void Pop() { heap_.Pop(); }
  // A lower bound of every key in the bucket (and the minimum's bound when the heap band is
  // empty); +infinity when the bucket is empty.
  Key Bound() const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    return bucket_.empty() ? Key{kInf, kInf} : Key{threshold_, -kInf};
  }

  // Precondition: v is not queued.
  void Insert(VertexId v, const Key& k) {
    if (InBucketBand(k)) {
      Append(v, k);
    } else {
      heap_.Insert(v, k);
    }
  }
  // Precondition: v is queued.
  void Update(VertexId v, const Key& k) {
    const std::int32_t p = pos_(v);
    if (p >= 0) {
      if (InBucketBand(k)) {
        heap_.Remove(v);
        Append(v, k);
      } else {
        heap_.Update(v, k);
      }
    } else if (InBucketBand(k)) {
      bucket_[BucketIndex(p)].key = k;
    } else {
      EraseFromBucket(p);
      heap_.Insert(v, k);
    }
  }
  // Precondition: v is queued.
  void Remove(VertexId v) {
    const std::int32_t p = pos_(v);
    if (p >= 0) {
      heap_.Remove(v);
    } else {
      EraseFromBucket(p);
      pos_(v) = kAbsent;
    }
  }

  // Moves the bucket into the heap band; one band until the next Narrow. Each bucket key is at
  // least every heap key, so each insertion stops after a short sift-up.
  void Flush() {
    for (const BucketEntry& e : bucket_) heap_.Insert(e.v, e.key);
    bucket_.clear();
    banded_ = false;
  }
  // Splits at `threshold`: the heap band's keys with k1 >= threshold go to the bucket. O(size);
  // only while one band holds everything (after construction, Flush or RekeyAll).
  void Narrow(double threshold) {
    if (banded_) return;
    banded_ = true;
    threshold_ = threshold;
    heap_.ExtractIf([&](const Key& k) { return InBucketBand(k); },
                    [&](VertexId v, const Key& k) { Append(v, k); });
  }

  // As IndexedKeyHeap's RekeyAll: every key replaced by rekey(v), then split at `threshold` (one
  // band when it is infinite). One pass over the entries and a heap construction of the heap
  // band alone.
  template <class F, class P>
  void RekeyAll(F&& rekey, P&& prefetch, double threshold) {
    banded_ = std::isfinite(threshold);
    threshold_ = threshold;
    std::size_t kept = 0;
    for (const BucketEntry& e : bucket_) {
      const Key k = rekey(e.v);
      if (InBucketBand(k)) {
        pos_(e.v) = BucketPosition(kept);
        bucket_[kept++] = {k, e.v};
      } else {
        heap_.AppendUnordered(e.v, k);  // re-keyed again below: the same key
      }
    }
    bucket_.resize(kept);
    heap_.RekeyAndExtract([&](VertexId v, const Key&) { return rekey(v); }, prefetch,
                          [&](const Key& k) { return InBucketBand(k); },
                          [&](VertexId v, const Key& k) { Append(v, k); });
  }
  void Forget() {
    heap_.Forget();
    bucket_.clear();
    banded_ = false;
  }
  void Release() {
    heap_.Release();
    bucket_.clear();
    bucket_.shrink_to_fit();
    banded_ = false;
  }

 private:
  struct BucketEntry {
    Key key;
    VertexId v;
  };
  bool InBucketBand(const Key& k) const { return banded_ && k.k1 >= threshold_; }
  static std::size_t BucketIndex(std::int32_t p) { return static_cast<std::size_t>(-2 - p); }
  static std::int32_t BucketPosition(std::size_t i) { return -2 - static_cast<std::int32_t>(i); }
  void Append(VertexId v, const Key& k) {
    pos_(v) = BucketPosition(bucket_.size());
    bucket_.push_back({k, v});
  }
  // Swaps the last entry into p's slot; the caller sets the erased vertex's position.
  void EraseFromBucket(std::int32_t p) {
    const std::size_t i = BucketIndex(p);
    if (i + 1 != bucket_.size()) {
      bucket_[i] = bucket_.back();
      pos_(bucket_[i].v) = BucketPosition(i);
    }
    bucket_.pop_back();
  }

  Positions pos_;
  IndexedKeyHeap<Positions, kArity> heap_;
  std::vector<BucketEntry> bucket_;
  bool banded_ = false;
  double threshold_ = std::numeric_limits<double>::infinity();
};

}  // namespace riskplan::internal
