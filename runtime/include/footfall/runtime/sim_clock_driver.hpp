// Advances a SimClock on behalf of a real-time thread (the free-running robot's 500 Hz
// physics tick), so that thread never takes the clock's lock or runs its observers: the
// timer services those observers are post work to strands, under the strands' and the
// executor's mutexes, which normal-priority threads hold too.
//
// Offer() is an atomic store of the newest time and, when the driver thread is not
// already due to run, one sem_post (it never blocks, and enters the kernel only to wake a
// sleeper): lock-free and allocation-free. The driver thread applies the newest time
// offered, so ticks it could not keep up with are coalesced, never queued: simulated
// time ends where the tick says, and timers due in between fire once, late, as they
// would on a loaded machine.
//
// Lock step does not use it: there the driver's own thread advances the clock, and the
// timers due at a tick must fire before the next one (that is what makes runs repeat).
#pragma once

#include <semaphore.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "footfall/runtime/clock.hpp"

namespace footfall::runtime {

class SimClockDriver {
 public:
  /// `clock` outlives the driver. `name` names the thread.
  SimClockDriver(SimClock* clock, const std::string& name);
  /// Applies the last time offered, then stops the thread.
  ~SimClockDriver();
  SimClockDriver(const SimClockDriver&) = delete;
  SimClockDriver& operator=(const SimClockDriver&) = delete;

  /// Any thread; lock-free. Asks the driver thread to advance the clock to `t`.
  void Offer(Time t);

  /// Advances made, and offers folded into a later one (the thread was behind).
  std::uint64_t advances() const { return advances_.load(std::memory_order_relaxed); }
  std::uint64_t coalesced() const { return coalesced_.load(std::memory_order_relaxed); }
  std::thread::id thread_id() const { return thread_.get_id(); }

 private:
  void Run();

  SimClock* clock_;
  std::atomic<std::int64_t> latest_ns_{0};
  std::atomic<bool> pending_{false};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> advances_{0}, coalesced_{0};
  sem_t wake_;
  std::thread thread_;
};

}  // namespace footfall::runtime
