#include "footfall/runtime/periodic_loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace footfall::runtime {

namespace {
std::int64_t MonotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}
timespec ToTimespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = ns / kNsPerSecond;
  ts.tv_nsec = ns % kNsPerSecond;
  return ts;
}
}  // namespace

PeriodicLoop::PeriodicLoop(std::string name, std::int64_t period_ns, TickFn tick, Clock* clock,
                           RealtimeOptions options)
    : name_(std::move(name)),
      period_ns_(period_ns),
      tick_(std::move(tick)),
      clock_(clock),
      options_(options),
      logger_(GetLogger("loop." + name_)) {
  if (period_ns_ <= 0)
    throw std::invalid_argument("PeriodicLoop '" + name_ + "': period must be > 0 ns, got " +
                                std::to_string(period_ns_));
  if (!tick_) throw std::invalid_argument("PeriodicLoop '" + name_ + "': no tick function");
  if (clock_ == nullptr) throw std::invalid_argument("PeriodicLoop '" + name_ + "': no clock");
  if (options_.priority < 1 || options_.priority > 99)
    throw std::invalid_argument("PeriodicLoop '" + name_ + "': priority must be in [1, 99], got " +
                                std::to_string(options_.priority));
  if (clock_->type() == ClockType::kSimulated) sim_clock_ = static_cast<SimClock*>(clock_);
}

PeriodicLoop::~PeriodicLoop() {
  Stop();
  if (thread_.joinable()) {
    if (thread_.get_id() == std::this_thread::get_id())
      thread_.detach();  // destroyed from its own tick: the thread only returns from here
    else
      thread_.join();  // stopped from its own tick earlier: the thread has ended or is ending
  }
}

namespace {
// The wall loop whose thread this is. Stop() and Start() from inside a tick ask this, not
// thread_: the new thread may tick (and Stop() itself) before Start() has finished
// assigning thread_ (ThreadSanitizer found the race).
thread_local const PeriodicLoop* t_current_wall_loop = nullptr;
}  // namespace

void PeriodicLoop::Start() {
  if (running_.exchange(true)) return;
  if (thread_.joinable()) {  // stopped from its own tick before
    if (t_current_wall_loop == this) {
      running_ = false;  // the old thread is still in this tick: it cannot be restarted from here
      logger_->error("Start() from inside its own tick after Stop(): ignored");
      return;
    }
    thread_.join();
  }
  stop_ = false;
  if (sim_clock_) {
    next_sim_deadline_ns_ = sim_clock_->Now().ns + period_ns_;
    next_index_ = 0;
    sim_reset_observer_ = sim_clock_->AddResetObserver([this](Time, Time to) { OnSimReset(to); });
    sim_observer_ = sim_clock_->AddObserver([this](Time t) { OnSimAdvance(t); });
    return;
  }
  thread_ = std::thread([this] { ThreadMain(); });
}

void PeriodicLoop::Stop() {
  if (!running_.exchange(false)) return;
  stop_ = true;
  if (sim_clock_) {
    sim_clock_->RemoveObserver(sim_observer_);  // waits for a tick in another thread
    sim_clock_->RemoveResetObserver(sim_reset_observer_);
    sim_observer_ = sim_reset_observer_ = -1;
    return;
  }
  // From its own tick: the thread sees stop_ after this tick and ends; the destructor or
  // the next Start() joins it.
  if (t_current_wall_loop == this) return;
  if (thread_.joinable()) thread_.join();
}

void PeriodicLoop::RunTick(std::uint64_t index, Time deadline, Time now) {
  const std::int64_t late = now.ns - deadline.ns;
  lateness_.Record(late);
  if (late >= period_ns_) misses_.fetch_add(1, std::memory_order_relaxed);
  const std::int64_t t0 = MonotonicNs();
  tick_(TickInfo{index, deadline, now});
  const std::int64_t dt = MonotonicNs() - t0;
  tick_time_.Record(dt);
  if (dt > period_ns_) overruns_.fetch_add(1, std::memory_order_relaxed);
  ticks_.fetch_add(1, std::memory_order_relaxed);
}

void PeriodicLoop::OnSimReset(Time to) {
  // The clock's source restarted: the loop's period boundaries start again from `to`
  // (same thread as OnSimAdvance: the clock's source).
  next_sim_deadline_ns_ = to.ns + period_ns_;
}

void PeriodicLoop::OnSimAdvance(Time now) {
  // Every period boundary that simulated time crossed runs once, in order.
  while (next_sim_deadline_ns_ <= now.ns && !stop_) {
    RunTick(next_index_++, Time{next_sim_deadline_ns_}, Time{next_sim_deadline_ns_});
    next_sim_deadline_ns_ += period_ns_;
  }
}

namespace {
thread_local bool t_on_realtime_loop = false;
}  // namespace

bool OnRealtimeThread() { return t_on_realtime_loop; }

namespace {
std::atomic<int> g_relay_priority{0};  // highest granted SCHED_FIFO loop priority - 1
}  // namespace

void FollowRealtimeRelayPriority(int* applied) {
  const int p = g_relay_priority.load(std::memory_order_relaxed);
  if (p == *applied) return;
  sched_param sp{};
  sp.sched_priority = p;
  // Refused (no CAP_SYS_NICE) it stays a normal thread; recorded either way, tried once.
  pthread_setschedparam(pthread_self(), p > 0 ? SCHED_FIFO : SCHED_OTHER, &sp);
  *applied = p;
}

void PeriodicLoop::ThreadMain() {
  t_current_wall_loop = this;
  pthread_setname_np(pthread_self(), name_.substr(0, 15).c_str());
  // Asked for, granted or not: code on this thread keeps to the real-time rules either way,
  // so a machine without CAP_SYS_NICE runs the same code path as the robot.
  t_on_realtime_loop = options_.sched_fifo;
  if (options_.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(options_.cpu, &set);
    if (pthread_setaffinity_np(pthread_self(), sizeof(set), &set) != 0)
      logger_->warn("could not pin to CPU {}: running unpinned", options_.cpu);
  }
  if (options_.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    logger_->warn("mlockall refused ({}): pages may fault in the loop", std::strerror(errno));
  if (options_.sched_fifo) {
    sched_param p{};
    p.sched_priority = options_.priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    if (rc == 0) {
      realtime_granted_ = true;
      const int relay = std::max(1, options_.priority - 1);
      int seen = g_relay_priority.load();
      while (seen < relay && !g_relay_priority.compare_exchange_weak(seen, relay)) {
      }
    } else {
      logger_->warn("SCHED_FIFO priority {} refused ({}): running with normal scheduling; "
                    "grant CAP_SYS_NICE or an rtprio limit for real-time timing",
                    options_.priority, std::strerror(rc));
    }
  }
  // The default 50 us timer slack would be added to every wake-up.
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);
  const std::int64_t spin_ns = static_cast<std::int64_t>(options_.spin_us) * 1000;
  std::int64_t deadline = MonotonicNs() + period_ns_;
  std::uint64_t index = 0;
  while (!stop_.load(std::memory_order_relaxed)) {
    const timespec ts = ToTimespec(deadline - spin_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
    while (spin_ns > 0 && MonotonicNs() < deadline) {
    }
    if (stop_.load(std::memory_order_relaxed)) break;
    const std::int64_t now = MonotonicNs();
    RunTick(index, Time{deadline}, Time{now});
    ++index;
    deadline += period_ns_;
    // After a long stall, skip the missed deadlines (counted as misses above) instead of
    // running a burst of back-to-back ticks.
    const std::int64_t after = MonotonicNs();
    if (after - deadline > period_ns_) {
      const std::int64_t skipped = (after - deadline) / period_ns_;
      deadline += skipped * period_ns_;
      misses_.fetch_add(static_cast<std::uint64_t>(skipped), std::memory_order_relaxed);
    }
  }
}

LoopStats PeriodicLoop::Stats() const {
  LoopStats s;
  s.name = name_;
  s.period_us = static_cast<double>(period_ns_) * 1e-3;
  s.ticks = ticks_.load();
  s.deadline_misses = misses_.load();
  s.overruns = overruns_.load();
  s.lateness_p50_us = lateness_.QuantileUs(0.5);
  s.lateness_p99_us = lateness_.QuantileUs(0.99);
  s.lateness_max_us = lateness_.MaxUs();
  s.tick_p50_us = tick_time_.QuantileUs(0.5);
  s.tick_p99_us = tick_time_.QuantileUs(0.99);
  s.tick_max_us = tick_time_.MaxUs();
  s.realtime_granted = realtime_granted_.load();
  return s;
}

void PeriodicLoop::ResetStats() {
  ticks_ = 0;
  misses_ = 0;
  overruns_ = 0;
  lateness_.Reset();
  tick_time_.Reset();
}

}  // namespace footfall::runtime
