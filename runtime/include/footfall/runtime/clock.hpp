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
/// /clock samples from another host); it never goes backwards, except by Reset() when the
/// source itself restarted (a new simulator: ROS's RCL_ROS_TIME_RESET jump). Observers run synchronously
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

  /// The source restarted: time moves to `t`, backwards too. Reset observers run first,
  /// in registration order (timers and loops re-arm from `t`, components drop what they
  /// hold of the old timeline), then the advance observers with `t`. Call it from the
  /// thread that calls Advance() (the /clock reader), never concurrently with it.
  void Reset(Time t);
  /// Resets so far.
  std::uint64_t resets() const { return resets_.load(std::memory_order_acquire); }

  /// Called with the new time after every successful Advance(). Returns an id.
  int AddObserver(Observer observer);
  /// When it returns, observer `id` is not running in another thread and is never called
  /// again. From inside that observer it returns at once (the running call finishes).
  void RemoveObserver(int id);

  using ResetObserver = std::function<void(Time from, Time to)>;
  /// Called by Reset() with the time before and after. Returns an id.
  int AddResetObserver(ResetObserver observer);
  /// As RemoveObserver(): when it returns, observer `id` is not running and never runs again.
  void RemoveResetObserver(int id);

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
  struct ResetSlot {
    int id;
    ResetObserver fn;
    CallGate gate;
  };
  std::vector<std::shared_ptr<ResetSlot>> reset_observers_;  // rare: copied under the lock
  std::atomic<std::uint64_t> resets_{0};
  int next_id_ = 0;
};

}  // namespace footfall::runtime
