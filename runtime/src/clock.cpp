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
  std::shared_ptr<const ObserverList> observers;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (t.ns < now_ns_.load(std::memory_order_relaxed)) return false;
    now_ns_.store(t.ns, std::memory_order_release);
    observers = observers_;
  }
  advanced_.notify_all();
  // Outside the lock: an observer may post work or read Now(), never deadlock on us.
  for (const auto& o : *observers) {
    CallGate::Scope call(o->gate);
    if (call) o->fn(t);
  }
  return true;
}

void SimClock::Reset(Time t) {
  std::vector<std::shared_ptr<ResetSlot>> resets;
  Time from;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    from = Time{now_ns_.load(std::memory_order_relaxed)};
    now_ns_.store(t.ns, std::memory_order_release);
    resets = reset_observers_;
  }
  resets_.fetch_add(1, std::memory_order_acq_rel);
  for (const auto& o : resets) {
    CallGate::Scope call(o->gate);
    if (call) o->fn(from, t);
  }
  // Due timers at `t` fire now, as after any Advance().
  std::shared_ptr<const ObserverList> observers;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    observers = observers_;
  }
  advanced_.notify_all();
  for (const auto& o : *observers) {
    CallGate::Scope call(o->gate);
    if (call) o->fn(t);
  }
}

int SimClock::AddResetObserver(ResetObserver observer) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto slot = std::make_shared<ResetSlot>();
  slot->id = next_id_;
  slot->fn = std::move(observer);
  reset_observers_.push_back(std::move(slot));
  return next_id_++;
}

void SimClock::RemoveResetObserver(int id) {
  std::shared_ptr<ResetSlot> removed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = reset_observers_.begin(); it != reset_observers_.end(); ++it) {
      if ((*it)->id == id) {
        removed = *it;
        reset_observers_.erase(it);
        break;
      }
    }
  }
  if (removed) removed->gate.Close();
}

int SimClock::AddObserver(Observer observer) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto slot = std::make_shared<ObserverSlot>();
  slot->id = next_id_;
  slot->fn = std::move(observer);
  auto next = std::make_shared<ObserverList>(*observers_);
  next->push_back(std::move(slot));
  observers_ = std::move(next);
  return next_id_++;
}

void SimClock::RemoveObserver(int id) {
  std::shared_ptr<ObserverSlot> removed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto next = std::make_shared<ObserverList>();
    for (const auto& o : *observers_) {
      if (o->id == id)
        removed = o;
      else
        next->push_back(o);
    }
    if (!removed) return;
    observers_ = std::move(next);
  }
  // Outside the lock: the running call may Advance or read Now() without deadlock.
  removed->gate.Close();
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
