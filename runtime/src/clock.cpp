#include "footfall/runtime/clock.hpp"

#include <time.h>

#include <algorithm>

namespace footfall::runtime {

namespace {
Time ReadClock(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return Time{static_cast<std::int64_t>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec};
}
}  // namespace

Time WallClock::Now() const { return ReadClock(CLOCK_MONOTONIC); }

Time SystemTimeNow() { return ReadClock(CLOCK_REALTIME); }

bool SimClock::Advance(Time t) {
  std::vector<std::pair<int, Observer>> observers;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (t.ns < now_ns_.load(std::memory_order_relaxed)) return false;
    now_ns_.store(t.ns, std::memory_order_release);
    observers = observers_;
  }
  advanced_.notify_all();
  // Outside the lock: an observer may post work or read Now(), never deadlock on us.
  for (auto& [id, fn] : observers) fn(t);
  return true;
}

int SimClock::AddObserver(Observer observer) {
  std::lock_guard<std::mutex> lock(mutex_);
  observers_.emplace_back(next_id_, std::move(observer));
  return next_id_++;
}

void SimClock::RemoveObserver(int id) {
  std::lock_guard<std::mutex> lock(mutex_);
  observers_.erase(std::remove_if(observers_.begin(), observers_.end(),
                                  [id](const auto& p) { return p.first == id; }),
                   observers_.end());
}

bool SimClock::WaitUntil(Time t) {
  std::unique_lock<std::mutex> lock(mutex_);
  advanced_.wait(lock, [&] { return interrupted_ || Now() >= t; });
  return !interrupted_;
}

void SimClock::Interrupt() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted_ = true;
  }
  advanced_.notify_all();
}

}  // namespace footfall::runtime
