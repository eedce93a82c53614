// The storage under the searches' lazily reset per-vertex state (SearchState, LazyRecords,
// EpochSet): a flat array of trivially copyable records, each with a 32-bit stamp, and a
// generation count. Starting a generation costs O(1): a record whose stamp is older reads as
// fresh. Memory comes zeroed from calloc, so pages no search touches are never faulted in.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <type_traits>

namespace riskplan::internal {

// The stamp of a record: the record itself for a bare std::uint32_t, else its `stamp` member.
template <class T>
std::uint32_t& StampOf(T& record) {
  if constexpr (std::is_same_v<T, std::uint32_t>) {
    return record;
  } else {
    return record.stamp;
  }
}

// kMaxGeneration: the last generation before the count wraps (a record may store more than the
// generation in its stamp, as SearchState stores 2 * generation + closed).
template <class T, std::uint32_t kMaxGeneration = std::numeric_limits<std::uint32_t>::max()>
class StampedArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  // Starts the next generation over `size` records. A new size gets fresh zeroed storage and
  // generation 1; after kMaxGeneration every stamp is cleared once and the count restarts at 1.
  void Begin(std::size_t size) {
    if (size != size_) {
      data_.reset(static_cast<T*>(std::calloc(size, sizeof(T))));
      if (!data_ && size > 0) throw std::bad_alloc();
      size_ = size;
      generation_ = 0;
    }
    if (generation_ >= kMaxGeneration) {
      for (std::size_t i = 0; i < size_; ++i) StampOf(data_[i]) = 0;
      generation_ = 1;
    } else {
      ++generation_;
    }
  }
  // Frees the storage; the next Begin allocates again.
  void Release() {
    data_.reset();
    size_ = 0;
    generation_ = 0;
  }

  std::size_t size() const { return size_; }
  std::uint32_t generation() const { return generation_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  struct FreeDeleter {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T[], FreeDeleter> data_;
  std::size_t size_ = 0;
  std::uint32_t generation_ = 0;
};

}  // namespace riskplan::internal
