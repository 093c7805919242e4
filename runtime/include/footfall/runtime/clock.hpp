// Clocks: wall time, or simulated time advanced by a simulator (ROS's /clock), so that a
// scenario run can be deterministic and faster than real time.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "footfall/runtime/call_gate.hpp"
#include "footfall/runtime/time.hpp"

namespace footfall::runtime {

enum class ClockType { kWall, kSimulated };

/// The time a component reads. Thread-safe.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual ClockType type() const = 0;
  virtual Time Now() const = 0;
};

/// CLOCK_MONOTONIC since an arbitrary epoch (boot).
class WallClock final : public Clock {
 public:
  ClockType type() const override { return ClockType::kWall; }
  Time Now() const override;
};

/// CLOCK_REALTIME, for message stamps that other hosts read (they share no monotonic epoch).
Time SystemTimeNow();

/// Simulated time. Only its source advances it (the simulator component in-process, or
/// /clock samples from another host); it never goes backwards. Observers run synchronously
/// inside Advance(), in registration order, which is what makes lock-step runs
/// reproducible: the timers due at a tick fire before Advance() returns.
class SimClock final : public Clock {
 public:
  using Observer = std::function<void(Time)>;

  ClockType type() const override { return ClockType::kSimulated; }
  Time Now() const override { return Time{now_ns_.load(std::memory_order_acquire)}; }

  /// Moves time to `t`. A `t` earlier than Now() is ignored and returns false (a late
  /// /clock sample from another host must not rewind the graph).
  bool Advance(Time t);

  /// Called with the new time after every successful Advance(). Returns an id.
  int AddObserver(Observer observer);
  /// When it returns, observer `id` is not running in another thread and is never called
  /// again. From inside that observer it returns at once (the running call finishes).
  void RemoveObserver(int id);

  /// Blocks until Now() >= t or `Interrupt()` was called; false if interrupted.
  bool WaitUntil(Time t);
  void Interrupt();

 private:
  std::atomic<std::int64_t> now_ns_{0};
  std::mutex mutex_;
  std::condition_variable advanced_;
  bool interrupted_ = false;
  struct ObserverSlot {
    int id;
    Observer fn;
    CallGate gate;  // RemoveObserver closes it: exact, and safe from inside the call
  };
  using ObserverList = std::vector<std::shared_ptr<ObserverSlot>>;
  // Copy-on-write: Add/Remove build a new list, Advance takes the current one by
  // reference count, so a tick allocates nothing.
  std::shared_ptr<const ObserverList> observers_ = std::make_shared<const ObserverList>();
  int next_id_ = 0;
};

}  // namespace footfall::runtime
