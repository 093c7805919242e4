// A bounded ring that any thread may push into without a lock, an allocation or a wait,
// and one consumer thread drains: what a real-time thread hands to a normal-priority one
// (samples to send, log lines to write). D. Vyukov's bounded queue: each slot carries a
// sequence number that says whose turn it is, so producers only race on one counter.
// A full ring refuses the push (the caller counts the drop: a real-time thread never
// waits for its consumer).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>

namespace footfall::runtime {

template <class T, std::size_t kCapacity>
class BoundedMpscRing {
  static_assert(kCapacity >= 2 && (kCapacity & (kCapacity - 1)) == 0, "capacity must be a power of two");

 public:
  BoundedMpscRing() : slots_(new Slot[kCapacity]) {
    for (std::size_t i = 0; i < kCapacity; ++i) slots_[i].seq.store(i, std::memory_order_relaxed);
  }
  BoundedMpscRing(const BoundedMpscRing&) = delete;
  BoundedMpscRing& operator=(const BoundedMpscRing&) = delete;

  static constexpr std::size_t capacity() { return kCapacity; }

  /// Any thread. Reserves a slot and calls `fill(T&)` on it; false when the ring is full.
  template <class Fill>
  bool TryPush(Fill&& fill) {
    std::size_t pos = head_.load(std::memory_order_relaxed);
    Slot* slot = nullptr;
    for (;;) {
      slot = &slots_[pos & (kCapacity - 1)];
      const std::size_t seq = slot->seq.load(std::memory_order_acquire);
      const auto dif = static_cast<std::intptr_t>(seq) - static_cast<std::intptr_t>(pos);
      if (dif == 0) {
        if (head_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) break;
      } else if (dif < 0) {
        return false;  // full: the consumer is behind
      } else {
        pos = head_.load(std::memory_order_relaxed);
      }
    }
    fill(slot->value);
    slot->seq.store(pos + 1, std::memory_order_release);
    return true;
  }

  /// The consumer thread only. Calls `take(T&)` on the oldest entry, then frees its slot;
  /// false when nothing is reserved. A producer that reserved the oldest slot but has not
  /// filled it yet (another filled a later one first) is between two instructions: this
  /// waits for it.
  template <class Take>
  bool TryPop(Take&& take) {
    Slot& slot = slots_[tail_ & (kCapacity - 1)];
    while (slot.seq.load(std::memory_order_acquire) != tail_ + 1) {
      if (head_.load(std::memory_order_acquire) == tail_) return false;
      std::this_thread::yield();
    }
    take(slot.value);
    slot.seq.store(tail_ + kCapacity, std::memory_order_release);
    ++tail_;
    return true;
  }

 private:
  struct Slot {
    std::atomic<std::size_t> seq{0};
    T value{};
  };
  std::unique_ptr<Slot[]> slots_;
  std::atomic<std::size_t> head_{0};  // next position to fill (producers)
  std::size_t tail_ = 0;               // next position to take (the consumer only)
};

}  // namespace footfall::runtime
