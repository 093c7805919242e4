#include "footfall/runtime/timers.hpp"

#include <algorithm>
#include <atomic>

#include "footfall/runtime/call_gate.hpp"

namespace footfall::runtime {

struct Timer::State final : StrandRunnable {
  // On the strand: the callback, unless cancelled (the gate is then closed).
  void RunOnStrand() override {
    CallGate::Scope call(gate);
    if (call) callback();
  }

  ClockType clock_type;
  std::int64_t period_ns;
  std::int64_t next_ns;  // next deadline on its clock; set at Start() for wall timers
  std::shared_ptr<Strand> strand;
  std::function<void()> callback;
  std::atomic<bool> cancelled{false};
  CallGate gate;  // Cancel closes it: no callback runs or starts after Cancel returns
  std::atomic<std::uint64_t> fired{0};
  bool armed = false;
};

Timer::~Timer() { Cancel(); }

void Timer::Cancel() {
  if (!state_) return;
  if (!state_->cancelled.exchange(true)) service_->Remove(state_);
  state_->gate.Close();  // waits for a callback running on another thread; at once from inside it
}

std::uint64_t Timer::fired() const { return state_->fired.load(); }

TimerService::TimerService(WallClock* wall, SimClock* sim) : wall_(wall), sim_(sim) {}

TimerService::~TimerService() { Stop(); }

std::unique_ptr<Timer> TimerService::Create(ClockType clock_type, std::int64_t period_ns,
                                            std::shared_ptr<Strand> strand,
                                            std::function<void()> callback) {
  auto s = std::make_shared<Timer::State>();
  s->clock_type = clock_type;
  s->period_ns = period_ns;
  s->strand = std::move(strand);
  s->callback = std::move(callback);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (clock_type == ClockType::kSimulated) {
      s->next_ns = sim_->Now().ns + period_ns;
      s->armed = true;
      sim_timers_.push_back(s);
    } else {
      if (running_) {
        s->next_ns = wall_->Now().ns + period_ns;
        s->armed = true;
      }
      wall_timers_.push_back(s);
    }
  }
  cv_.notify_all();
  return std::unique_ptr<Timer>(new Timer(this, s, period_ns));
}

void TimerService::Remove(const std::shared_ptr<Timer::State>& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& v = s->clock_type == ClockType::kSimulated ? sim_timers_ : wall_timers_;
  v.erase(std::remove(v.begin(), v.end(), s), v.end());
}

void TimerService::Start() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_) return;
    running_ = true;
    stopping_ = false;
    const std::int64_t now = wall_->Now().ns;
    for (auto& s : wall_timers_) {
      if (!s->armed) {
        s->next_ns = now + s->period_ns;
        s->armed = true;
      }
    }
  }
  if (sim_) {
    sim_reset_observer_ = sim_->AddResetObserver([this](Time, Time to) { OnSimReset(to); });
    sim_observer_ = sim_->AddObserver([this](Time t) { OnSimAdvance(t); });
  }
  wall_thread_ = std::thread([this] { WallLoop(); });
}

void TimerService::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_) return;
    stopping_ = true;
  }
  cv_.notify_all();
  if (wall_thread_.joinable()) wall_thread_.join();
  if (sim_ && sim_observer_ >= 0) sim_->RemoveObserver(sim_observer_);
  if (sim_ && sim_reset_observer_ >= 0) sim_->RemoveResetObserver(sim_reset_observer_);
  sim_observer_ = sim_reset_observer_ = -1;
  std::lock_guard<std::mutex> lock(mutex_);
  running_ = false;
}

void TimerService::WallLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    const std::int64_t now = wall_->Now().ns;
    std::int64_t next = now + kNsPerSecond;
    for (auto& s : wall_timers_) {
      if (s->next_ns <= now) {
        // A timer that fell behind skips the missed periods rather than bursting.
        while (s->next_ns <= now) s->next_ns += s->period_ns;
        s->fired.fetch_add(1);
        s->strand->Post(std::weak_ptr<StrandRunnable>(s));
      }
      next = std::min(next, s->next_ns);
    }
    cv_.wait_for(lock, std::chrono::nanoseconds(std::max<std::int64_t>(next - wall_->Now().ns, 0)));
  }
}

void TimerService::OnSimReset(Time to) {
  // A new timeline: every timer's next expiry is one period from its start, as when it was
  // created (otherwise a clock that restarted from 0 would wait out the old run's time).
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& s : sim_timers_) s->next_ns = to.ns + s->period_ns;
}

void TimerService::OnSimAdvance(Time now) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& s : sim_timers_) {
    // In simulated time every period fires (no skipping): the simulation is the truth.
    while (s->next_ns <= now.ns) {
      s->next_ns += s->period_ns;
      s->fired.fetch_add(1);
      // A reference, not a std::function: no allocation per fire (locks remain: the
      // strand's and the executor's, each held for a push).
      s->strand->Post(std::weak_ptr<StrandRunnable>(s));
    }
  }
}

}  // namespace footfall::runtime
