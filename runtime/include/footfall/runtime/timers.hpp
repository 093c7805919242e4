// Timers of components: callbacks posted to the component's strand at a period, on the
// wall clock or on the simulated clock. One service per process.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "footfall/runtime/callback_executor.hpp"
#include "footfall/runtime/clock.hpp"

namespace footfall::runtime {

class TimerService;

/// A running timer; destroying it (or Cancel()) stops it.
class Timer {
 public:
  ~Timer();
  /// When it returns, the callback is not running on another thread and never starts
  /// again. From inside the callback it returns at once (the running call finishes).
  void Cancel();
  std::int64_t period_ns() const { return period_ns_; }
  std::uint64_t fired() const;

 private:
  friend class TimerService;
  struct State;
  Timer(TimerService* service, std::shared_ptr<State> state, std::int64_t period_ns)
      : service_(service), state_(std::move(state)), period_ns_(period_ns) {}
  TimerService* service_;
  std::shared_ptr<State> state_;
  std::int64_t period_ns_;
};

class TimerService {
 public:
  /// `sim` may be null (no simulated time in this process).
  TimerService(WallClock* wall, SimClock* sim);
  ~TimerService();

  /// A timer on `clock_type`, firing first one period after Start() (wall) or after the
  /// current simulated time (sim).
  std::unique_ptr<Timer> Create(ClockType clock_type, std::int64_t period_ns,
                                std::shared_ptr<Strand> strand, std::function<void()> callback);

  void Start();
  void Stop();

 private:
  friend class Timer;
  void Remove(const std::shared_ptr<Timer::State>& s);
  void WallLoop();
  void OnSimAdvance(Time now);
  void OnSimReset(Time to);

  WallClock* wall_;
  SimClock* sim_;
  int sim_observer_ = -1, sim_reset_observer_ = -1;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<std::shared_ptr<Timer::State>> wall_timers_;
  std::vector<std::shared_ptr<Timer::State>> sim_timers_;
  std::thread wall_thread_;
  bool running_ = false;
  bool stopping_ = false;
};

}  // namespace footfall::runtime
