// The work arrays of one CONMIN run carved out of one block of memory, as the legacy caller
// declares them once in its own program: the solver allocates them when it is constructed and
// never again (the benchmark problem went from about 40 allocations to a handful). Internal
// header of the conmin library.
#pragma once

#include <cstddef>
#include <algorithm>
#include <memory>

namespace conmin::detail {

/// A fixed-size array living in a WorkArena: the subset of std::vector the port uses (indexing,
/// size, data, iteration; a contiguous range, so std::span converts from it), without ownership.
template <class T>
class Array {
 public:
  Array() = default;
  Array(T* data, std::size_t size) : data_(data), size_(size) {}
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

/// A list of at most `capacity` entries in a WorkArena (the active-set lists, which the legacy
/// code keeps in fixed arrays with a count): push_back never allocates.
template <class T>
class BoundedList {
 public:
  BoundedList() = default;
  BoundedList(T* data, std::size_t capacity) : data_(data), capacity_(capacity) {}
  void clear() { size_ = 0; }
  /// Capacity is the largest count the algorithm can produce; a push beyond it is dropped.
  void push_back(T v) {
    if (size_ < capacity_) data_[size_++] = v;
  }
  const T& operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  T* data_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t size_ = 0;
};

/// One block for all arrays of type T. Usage: reserve() every array, allocate(), then carve
/// them in the same order with array() (zero-filled, as the legacy caller's arrays start in the
/// reference drivers) or raw() (not cleared: A, whose every entry is written before it is read).
/// Each array is cleared on its own: small fills are a few vector stores, whereas one fill of
/// the whole block would be a byte loop (rep stosb) beyond 2 KiB.
template <class T>
class WorkArena {
 public:
  void reserve(std::size_t count) { total_ += count; }
  void allocate() { block_ = std::make_unique_for_overwrite<T[]>(total_); }
  T* raw(std::size_t count) {
    T* p = block_.get() + used_;
    used_ += count;
    return p;
  }
  T* zeros(std::size_t count) {
    T* p = raw(count);
    std::fill(p, p + count, T{});
    return p;
  }
  Array<T> array(std::size_t count) { return {zeros(count), count}; }

 private:
  std::unique_ptr<T[]> block_;
  std::size_t total_ = 0;
  std::size_t used_ = 0;
};

}  // namespace conmin::detail
