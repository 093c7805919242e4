// A pool of preallocated messages, so a 500 Hz publisher never allocates: Borrow() hands
// out a message nobody else holds any more (its only owner is the pool).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace footfall::runtime {

template <class T>
class MessagePool {
 public:
  /// `size` messages are created now; the pool grows (and counts it) if all are in use.
  explicit MessagePool(std::size_t size) {
    slots_.reserve(size);
    for (std::size_t i = 0; i < size; ++i) slots_.push_back(std::make_shared<T>());
  }

  /// A message only the caller (and the pool) holds. Its contents are the previous
  /// user's: overwrite every field. Allocates only when every slot is still in use.
  std::shared_ptr<T> Borrow() {
    const std::size_t n = slots_.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = (cursor_ + k) % n;
      if (slots_[i].use_count() == 1) {
        cursor_ = (i + 1) % n;
        return slots_[i];
      }
    }
    ++grown_;
    slots_.push_back(std::make_shared<T>());
    return slots_.back();
  }

  std::size_t size() const { return slots_.size(); }
  /// How often Borrow() had to allocate: a non-zero value means the pool is too small.
  std::uint64_t grown() const { return grown_; }

 private:
  std::vector<std::shared_ptr<T>> slots_;
  std::size_t cursor_ = 0;
  std::uint64_t grown_ = 0;
};

}  // namespace footfall::runtime
