#include "footfall/runtime/diagnostics.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "footfall/runtime/component.hpp"
#include "footfall/runtime/periodic_loop.hpp"

namespace footfall::runtime {

namespace {

std::string HostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "";
  return buf;
}

// Cuts `s` to what the reserved string holds, so assigning never allocates.
std::string_view Cut(std::string_view s) { return s.substr(0, std::min(s.size(), Diagnostics::kMaxReasonChars)); }

diagnostic_msgs::msg::KeyValue Kv(std::string key, std::string value) {
  diagnostic_msgs::msg::KeyValue kv;
  kv.key(std::move(key));
  kv.value(std::move(value));
  return kv;
}

}  // namespace

// What a reader on another host can place: system time on the wall clock (hosts share no
// monotonic epoch), simulated time when the graph runs on it.
Time Diagnostics::StampNow() const {
  if (clock_ == nullptr) return Time{};
  return clock_->type() == ClockType::kWall ? SystemTimeNow() : clock_->Now();
}

Diagnostics::Diagnostics(std::string name, const Clock* clock,
                         std::shared_ptr<Publisher<diagnostic_msgs::msg::DiagnosticArray>> publisher)
    : name_(std::move(name)), hardware_id_(HostName()), clock_(clock), publisher_(std::move(publisher)) {
  entries_.reserve(16);
  error_message_.reserve(kMaxReasonChars);
}

Diagnostics::~Diagnostics() {
  if (timer_) timer_->Cancel();
}

std::unique_ptr<Diagnostics> Diagnostics::ForComponent(Component& component) {
  auto d = std::make_unique<Diagnostics>(
      component.name(), &component.clock(),
      component.create_publisher<diagnostic_msgs::msg::DiagnosticArray>(kTopic, Qos(), 2));
  Diagnostics* raw = d.get();
  // On the component's clock and strand: off the hot path, and deterministic in lock step.
  d->timer_ = component.create_timer(kPeriodS, [raw] { raw->Publish(); });
  return d;
}

Diagnostics::Entry& Diagnostics::Find(const char* what, bool is_reject) {
  for (auto& e : entries_)
    if (e.is_reject == is_reject && std::strcmp(e.key.c_str(), what) == 0) return e;
  // First use of this key: the only allocation it costs.
  Entry& e = entries_.emplace_back();
  e.key = what;
  e.is_reject = is_reject;
  if (is_reject) e.last_reason.reserve(kMaxReasonChars);
  return e;
}

const Diagnostics::Entry* Diagnostics::FindConst(std::string_view what, bool is_reject) const {
  for (const auto& e : entries_)
    if (e.is_reject == is_reject && e.key == what) return &e;
  return nullptr;
}

void Diagnostics::Defer(const char* what, bool is_reject, std::uint64_t n) {
  for (auto& slot : deferred_) {
    const char* w = slot.what.load(std::memory_order_acquire);
    if (w == nullptr) {
      if (!slot.what.compare_exchange_strong(w, what, std::memory_order_acq_rel)) {
        if (w != what) continue;  // another key took it first
      } else {
        slot.is_reject.store(is_reject, std::memory_order_relaxed);
        slot.ready.store(true, std::memory_order_release);
      }
    } else if (w != what || slot.is_reject.load(std::memory_order_relaxed) != is_reject) {
      continue;
    }
    slot.n.fetch_add(n, std::memory_order_acq_rel);
    any_deferred_.store(true, std::memory_order_release);
    return;
  }
  deferred_lost_.fetch_add(n, std::memory_order_relaxed);
}

void Diagnostics::FoldDeferred() {
  if (!any_deferred_.exchange(false, std::memory_order_acq_rel)) return;
  if (const int state = deferred_error_.load(std::memory_order_acquire); state != kNoDeferredError) {
    const std::uint32_t seq = deferred_error_seq_.load(std::memory_order_acquire);
    char text[kMaxReasonChars];
    const std::size_t n = std::min(deferred_error_size_.load(std::memory_order_relaxed), kMaxReasonChars);
    for (std::size_t i = 0; i < n; ++i) text[i] = deferred_error_text_[i].load(std::memory_order_relaxed);
    int expected = state;
    if ((seq & 1u) == 0 && deferred_error_seq_.load(std::memory_order_acquire) == seq &&
        deferred_error_.compare_exchange_strong(expected, kNoDeferredError)) {
      ApplyError(state == kDeferredSet, std::string_view(text, n));
    } else {
      any_deferred_.store(true, std::memory_order_release);  // written meanwhile: next fold
    }
  }
  for (auto& slot : deferred_) {
    if (!slot.ready.load(std::memory_order_acquire)) continue;
    const std::uint64_t n = slot.n.exchange(0, std::memory_order_acq_rel);
    if (n == 0) continue;
    Entry& e = Find(slot.what.load(std::memory_order_acquire), slot.is_reject.load(std::memory_order_relaxed));
    e.total += n;
    if (!e.is_reject) continue;
    rejected_in_period_ += n;
    if (e.last_reason.empty()) e.last_reason.assign("(not kept: refused on the real-time thread while the status was taken)");
    last_entry_ = static_cast<int>(&e - entries_.data());
  }
}

std::uint64_t Diagnostics::Reject(const char* what, std::string_view reason) {
  const Time t = StampNow();
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (!OnRealtimeThread()) {
    lock.lock();
  } else if (!lock.try_lock()) {
    Defer(what, true, 1);
    return 0;  // deferred: the caller's first/every-Nth logging skips it
  }
  FoldDeferred();
  Entry& e = Find(what, true);
  ++e.total;
  e.last_reason.assign(Cut(reason));
  e.last_time = t;
  ++rejected_in_period_;
  last_entry_ = static_cast<int>(&e - entries_.data());
  return e.total;
}

std::uint64_t Diagnostics::Count(const char* what, std::uint64_t n) {
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (!OnRealtimeThread()) {
    lock.lock();
  } else if (!lock.try_lock()) {
    Defer(what, false, n);
    return 0;
  }
  FoldDeferred();
  Entry& e = Find(what, false);
  e.total += n;
  return e.total;
}

void Diagnostics::ApplyError(bool set, std::string_view message) {
  error_ = set;
  if (set)
    error_message_.assign(Cut(message));
  else
    error_message_.clear();
}

// The real-time thread's half: one writer (the tick), lock-free, allocation-free.
void Diagnostics::DeferError(bool set, std::string_view message) {
  const std::string_view text = Cut(message);
  deferred_error_seq_.fetch_add(1, std::memory_order_acq_rel);  // odd: writing
  for (std::size_t i = 0; i < text.size(); ++i) deferred_error_text_[i].store(text[i], std::memory_order_relaxed);
  deferred_error_size_.store(set ? text.size() : 0, std::memory_order_relaxed);
  deferred_error_seq_.fetch_add(1, std::memory_order_acq_rel);  // even: done
  deferred_error_.store(set ? kDeferredSet : kDeferredClear, std::memory_order_release);
  any_deferred_.store(true, std::memory_order_release);
}

void Diagnostics::SetError(std::string_view message) {
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (!OnRealtimeThread()) {
    lock.lock();
  } else if (!lock.try_lock()) {
    DeferError(true, message);
    return;
  }
  deferred_error_.store(kNoDeferredError, std::memory_order_relaxed);  // this call is newer
  ApplyError(true, message);
}

void Diagnostics::ClearError() {
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (!OnRealtimeThread()) {
    lock.lock();
  } else if (!lock.try_lock()) {
    DeferError(false, {});
    return;
  }
  deferred_error_.store(kNoDeferredError, std::memory_order_relaxed);
  ApplyError(false, {});
}

// Totals include counts deferred by a real-time caller and not folded in yet.
std::uint64_t Diagnostics::PendingLocked(std::string_view what, bool is_reject) const {
  std::uint64_t n = 0;
  for (const auto& slot : deferred_)
    if (slot.ready.load(std::memory_order_acquire) && slot.is_reject.load(std::memory_order_relaxed) == is_reject &&
        what == slot.what.load(std::memory_order_acquire))
      n += slot.n.load(std::memory_order_acquire);
  return n;
}

std::uint64_t Diagnostics::rejected(std::string_view what) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Entry* e = FindConst(what, true);
  return (e ? e->total : 0) + PendingLocked(what, true);
}

std::uint64_t Diagnostics::counter(std::string_view what) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Entry* e = FindConst(what, false);
  return (e ? e->total : 0) + PendingLocked(what, false);
}

std::string Diagnostics::last_reason(std::string_view what) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Entry* e = FindConst(what, true);
  return e ? e->last_reason : std::string();
}

diagnostic_msgs::msg::DiagnosticStatus Diagnostics::TakeStatus() {
  std::lock_guard<std::mutex> take(take_mutex_);
  std::uint64_t in_period = 0;
  int last = -1;
  bool error = false;
  std::string error_message;
  {
    // Copy under the lock into reused strings (no allocation once warm), format outside,
    // so a real-time caller of Reject() never waits for the message to be built.
    std::lock_guard<std::mutex> lock(mutex_);
    FoldDeferred();
    snapshot_.resize(entries_.size());
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      snapshot_[i].key.assign(entries_[i].key);
      snapshot_[i].is_reject = entries_[i].is_reject;
      snapshot_[i].total = entries_[i].total;
      snapshot_[i].last_reason.assign(entries_[i].last_reason);
      snapshot_[i].last_time = entries_[i].last_time;
    }
    in_period = rejected_in_period_;
    rejected_in_period_ = 0;
    last = last_entry_;
    error = error_;
    if (error) error_message = error_message_;
  }
  diagnostic_msgs::msg::DiagnosticStatus s;
  s.name(name_);
  s.hardware_id(hardware_id_);
  if (error) {
    s.level(kError);
    s.message(error_message);
  } else if (in_period > 0 && last >= 0) {
    s.level(kWarn);
    const Entry& e = snapshot_[static_cast<std::size_t>(last)];
    s.message(fmt::format("{} rejected since the last status; last: {}: {}", in_period, e.key, e.last_reason));
  } else {
    s.level(kOk);
    s.message("OK");
  }
  if (const std::uint64_t lost = deferred_lost_.load(std::memory_order_relaxed))
    s.values().push_back(Kv("diagnostics.deferred_lost", std::to_string(lost)));  // all slots were taken
  for (const Entry& e : snapshot_) {
    if (e.is_reject) {
      s.values().push_back(Kv("rejected." + e.key, std::to_string(e.total)));
      s.values().push_back(Kv("rejected." + e.key + ".last_reason", e.last_reason));
      s.values().push_back(Kv("rejected." + e.key + ".last_time_s", fmt::format("{:.3f}", e.last_time.seconds())));
    } else {
      s.values().push_back(Kv(e.key, std::to_string(e.total)));
    }
  }
  return s;
}

void Diagnostics::Publish() {
  auto msg = std::make_shared<diagnostic_msgs::msg::DiagnosticArray>();
  const Time now = StampNow();
  msg->header().stamp().sec(static_cast<std::int32_t>(now.ns / kNsPerSecond));
  msg->header().stamp().nanosec(static_cast<std::uint32_t>(now.ns % kNsPerSecond));
  msg->status().push_back(TakeStatus());
  if (publisher_) publisher_->Publish(std::shared_ptr<const diagnostic_msgs::msg::DiagnosticArray>(std::move(msg)));
}

}  // namespace footfall::runtime
