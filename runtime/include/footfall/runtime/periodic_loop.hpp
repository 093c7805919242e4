// The real-time executor for control loops: one thread per loop, absolute deadlines
// (clock_nanosleep with TIMER_ABSTIME, so sleep overshoot never accumulates), optional
// SCHED_FIFO and mlockall when the process may use them, and lock-free counters of
// lateness, tick time and deadline misses.
//
// On simulated time the loop has no thread: the simulated clock's advance runs the tick
// synchronously at every period boundary, so lock-step runs are deterministic.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/latency_histogram.hpp"
#include "footfall/runtime/logger.hpp"

namespace footfall::runtime {

/// True on the thread of a wall-clock loop that asked for SCHED_FIFO (the free-running
/// robot's physics tick, and the controller it runs inline): code that may run there
/// takes no blocking lock shared with normal threads (Diagnostics defers instead).
bool OnRealtimeThread();

/// The threads that carry a real-time loop's hand-offs (DdsSendQueue senders, the
/// SimClockDriver) call this when they wake: once a SCHED_FIFO loop of priority P runs in
/// the process, it moves the calling thread to SCHED_FIFO P - 1, so work the tick hands off
/// waits behind no normal-priority thread on a loaded machine (they only move data and
/// post). `applied` is the caller's record of what it set (start it at 0).
void FollowRealtimeRelayPriority(int* applied);

struct RealtimeOptions {
  bool sched_fifo = false;  ///< request SCHED_FIFO; a warning, not an error, if refused
  int priority = 80;        ///< SCHED_FIFO priority, 1..99
  bool lock_memory = false; ///< mlockall(MCL_CURRENT | MCL_FUTURE); warning if refused
  int cpu = -1;             ///< pin to this CPU; -1 = no pinning
  /// Sleep until this long before the deadline, then spin to it: trades up to spin_us of
  /// CPU per tick for wake-up jitter (a loaded VM's scheduler wakes sleepers late).
  int spin_us = 0;
};

/// What one tick is told.
struct TickInfo {
  std::uint64_t index = 0;  ///< 0, 1, 2, ...
  Time deadline;            ///< when this tick was due (loop's clock)
  Time now;                 ///< when it started
};

struct LoopStats {
  std::string name;
  double period_us = 0.0;
  std::uint64_t ticks = 0;
  std::uint64_t deadline_misses = 0;  ///< ticks that started a full period or more late
  std::uint64_t overruns = 0;         ///< ticks whose compute time exceeded the period
  double lateness_p50_us = 0.0, lateness_p99_us = 0.0, lateness_max_us = 0.0;
  double tick_p50_us = 0.0, tick_p99_us = 0.0, tick_max_us = 0.0;
  bool realtime_granted = false;      ///< SCHED_FIFO was in effect
};

class PeriodicLoop {
 public:
  using TickFn = std::function<void(const TickInfo&)>;

  /// `clock` decides wall (own thread) or simulated (driven by SimClock::Advance) mode.
  PeriodicLoop(std::string name, std::int64_t period_ns, TickFn tick, Clock* clock,
               RealtimeOptions options = {});
  ~PeriodicLoop();
  PeriodicLoop(const PeriodicLoop&) = delete;
  PeriodicLoop& operator=(const PeriodicLoop&) = delete;

  void Start();
  /// When it returns no tick runs and none starts (on simulated time it waits for a tick
  /// running in the clock source's thread; on wall time it joins the loop's thread).
  /// From inside a tick it returns at once and the loop ends after that tick.
  void Stop();
  bool running() const { return running_.load(); }
  LoopStats Stats() const;
  void ResetStats();
  const std::string& name() const { return name_; }

 private:
  void ThreadMain();
  void OnSimAdvance(Time now);
  void OnSimReset(Time to);
  void RunTick(std::uint64_t index, Time deadline, Time now);

  std::string name_;
  std::int64_t period_ns_;
  TickFn tick_;
  Clock* clock_;
  SimClock* sim_clock_ = nullptr;
  RealtimeOptions options_;
  Logger logger_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stop_{false};
  int sim_observer_ = -1, sim_reset_observer_ = -1;
  std::int64_t next_sim_deadline_ns_ = 0;
  std::uint64_t next_index_ = 0;
  std::atomic<bool> realtime_granted_{false};
  std::atomic<std::uint64_t> ticks_{0}, misses_{0}, overruns_{0};
  LatencyHistogram lateness_;
  LatencyHistogram tick_time_;
};

}  // namespace footfall::runtime
