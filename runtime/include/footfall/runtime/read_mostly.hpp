// A value that many threads read and a few rarely replace (a topic's subscriber list), with
// reads that take no lock, allocate nothing and never wait: a real-time publisher reads it
// on every sample.
//
// Why not std::atomic_load on a std::shared_ptr: libstdc++ implements it with a global
// pool of mutexes (_Sp_locker), shared by every thread of the process, so the robot's
// SCHED_FIFO tick would take a normal-priority thread's lock on every publish.
//
// Reclamation is a single reader count, checked by the writer after it swaps the pointer
// (the simplest member of the RCU family): a reader counts itself in before it loads the
// pointer, so with sequentially consistent operations a writer that sees the count at
// zero after its swap knows no reader still holds a replaced value. The writer never
// waits without bound (a reader may be a callback that replaces the value itself): a
// replaced value that is still read is kept and freed at a later Replace, or with the
// ReadMostly.
#pragma once

#include <atomic>
#include <memory>
#include <vector>

namespace footfall::runtime {

template <class T>
class ReadMostly {
 public:
  explicit ReadMostly(std::unique_ptr<const T> initial) : current_(initial.release()) {}
  /// No reader may be inside (the owner stops its readers first).
  ~ReadMostly() { delete current_.load(); }
  ReadMostly(const ReadMostly&) = delete;
  ReadMostly& operator=(const ReadMostly&) = delete;

  /// Holds the value read: valid until the guard goes.
  class ReadGuard {
   public:
    ReadGuard(const ReadGuard&) = delete;
    ReadGuard& operator=(const ReadGuard&) = delete;
    ~ReadGuard() { owner_->readers_.fetch_sub(1); }
    const T& operator*() const { return *value_; }
    const T* operator->() const { return value_; }

   private:
    friend class ReadMostly;
    ReadGuard(const ReadMostly* owner, const T* value) : owner_(owner), value_(value) {}
    const ReadMostly* owner_;
    const T* value_;
  };

  /// Any thread: lock-free, allocation-free, wait-free.
  ReadGuard Read() const {
    readers_.fetch_add(1);  // seq_cst: ordered before the load below, as the writer's check needs
    return ReadGuard(this, current_.load());
  }

  /// The value as the writer knows it. Writers are serialised by the caller (one mutex).
  const T& writer_view() const { return *current_.load(std::memory_order_relaxed); }

  /// Writers only, serialised by the caller. Replaces the value; frees replaced ones no
  /// reader can hold any more.
  void Replace(std::unique_ptr<const T> next) {
    retired_.emplace_back(current_.exchange(next.release()));
    // Never waits: the reader may be this very thread (a callback that unsubscribes
    // itself), and most replacements find no reader inside anyway.
    if (readers_.load() == 0) retired_.clear();
  }

  /// Replaced values not yet freed (tests).
  std::size_t retired() const { return retired_.size(); }

 private:
  std::atomic<const T*> current_;
  mutable std::atomic<int> readers_{0};
  std::vector<std::unique_ptr<const T>> retired_;  // writer-only
};

}  // namespace footfall::runtime
