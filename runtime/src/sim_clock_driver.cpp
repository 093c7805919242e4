#include "footfall/runtime/sim_clock_driver.hpp"

#include "footfall/runtime/periodic_loop.hpp"

#include <pthread.h>

#include <cerrno>

namespace footfall::runtime {

SimClockDriver::SimClockDriver(SimClock* clock, const std::string& name) : clock_(clock) {
  sem_init(&wake_, 0, 0);
  thread_ = std::thread([this, name] {
    const std::string thread_name = ("clk" + name).substr(0, 15);
    pthread_setname_np(pthread_self(), thread_name.c_str());
    Run();
  });
}

SimClockDriver::~SimClockDriver() {
  stop_.store(true, std::memory_order_release);
  sem_post(&wake_);
  if (thread_.joinable()) thread_.join();
  sem_destroy(&wake_);
}

void SimClockDriver::Offer(Time t) {
  latest_ns_.store(t.ns, std::memory_order_release);
  // One wake-up per batch: the thread reads the newest time when it runs.
  if (pending_.exchange(true, std::memory_order_acq_rel))
    coalesced_.fetch_add(1, std::memory_order_relaxed);
  else
    sem_post(&wake_);
}

void SimClockDriver::Run() {
  int priority = 0;
  for (;;) {
    while (sem_wait(&wake_) != 0 && errno == EINTR) {
    }
    FollowRealtimeRelayPriority(&priority);
    const bool stopping = stop_.load(std::memory_order_acquire);
    // Cleared before the time is read: an Offer after this point posts again, so the
    // newest time is never left unapplied.
    if (pending_.exchange(false, std::memory_order_acq_rel)) {
      clock_->Advance(Time{latest_ns_.load(std::memory_order_acquire)});
      advances_.fetch_add(1, std::memory_order_relaxed);
    }
    if (stopping) return;
  }
}

}  // namespace footfall::runtime
