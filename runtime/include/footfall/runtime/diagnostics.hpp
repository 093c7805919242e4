// Health on the wire: what a component refused and why, and its other counters, published
// on /diagnostics as ROS 2's diagnostic_msgs/DiagnosticArray, so a ROS user's tools
// (rqt_runtime_monitor, the diagnostic aggregator) and `footfall topic echo /diagnostics`
// show it. One DiagnosticStatus per component, published by the component itself once a
// period (ROS's diagnostic_updater habit: each node publishes its own array).
//
// The status a period publishes:
//   level    ERROR while the component has said so (SetError), else WARN when something
//            was rejected since the previous status, else OK;
//   name     the component's name;  hardware_id  the host's name;
//   message  the error, or the last rejection ("<what>: <reason>"), or "OK";
//   values   per rejected `what`: rejected.<what> (total count), rejected.<what>.last_reason,
//            rejected.<what>.last_time_s (simulated time, or system time on
//            the wall clock); per counter: <what>.
//
// Reject() and Count() are the hot path: thread-safe (one short mutex), and after the
// first use of a key they do not allocate (reasons are cut to kMaxReasonChars, which the
// key's string reserved). On a real-time thread (OnRealtimeThread(): the robot's tick and
// the controller it runs inline) they never wait for that mutex: they try it, and when a
// normal thread holds it they add to a lock-free slot of the key instead, folded into the
// totals by the next call that gets the lock (the reason of a deferred refusal is not
// kept; its count is). `what` must then be a string literal (slots key on its address). Building and publishing the message happens on the component's
// strand, from a timer on the component's clock (simulated time in lock-step runs, so
// those stay deterministic; wall time otherwise).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/qos.hpp"
#include "footfall/runtime/timers.hpp"
#include "footfall/runtime/topic.hpp"
#include "footfall_msgs/types.hpp"

namespace footfall::runtime {

class Component;

class Diagnostics {
 public:
  static constexpr const char* kTopic = "/diagnostics";
  static constexpr double kPeriodS = 1.0;            ///< one status a second, on the component's clock
  static constexpr std::size_t kMaxReasonChars = 240; ///< longer reasons are cut
  /// Reliable, keep last 10 (what ROS's diagnostic aggregator subscribes with).
  static QosProfile Qos() { return QosProfile::Reliable(10); }

  /// Level values of DiagnosticStatus (its constants).
  enum Level : std::uint8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };

  /// Diagnostics named `name` that stamp reasons with `clock`. `publisher` may be null
  /// (nothing is published; Status() still works).
  Diagnostics(std::string name, const Clock* clock,
              std::shared_ptr<Publisher<diagnostic_msgs::msg::DiagnosticArray>> publisher);
  ~Diagnostics();
  Diagnostics(const Diagnostics&) = delete;
  Diagnostics& operator=(const Diagnostics&) = delete;

  /// What Component::diagnostics() creates: publishes on the component's /diagnostics
  /// (after its remappings and QoS overrides) every kPeriodS of its clock.
  static std::unique_ptr<Diagnostics> ForComponent(Component& component);

  /// Counts one refusal of `what` (a short name of the input: "image", "camera_info",
  /// "vio_pose") and keeps `reason` (what was wrong with it) and the time. Returns how
  /// many `what` were refused so far, so a caller can log the first and every Nth.
  std::uint64_t Reject(const char* what, std::string_view reason);
  /// Adds `n` to the counter `what` (things that are not refusals: frames, maps). Returns
  /// the new value.
  std::uint64_t Count(const char* what, std::uint64_t n = 1);
  /// The component is in error (level ERROR, `message`) until ClearError().
  void SetError(std::string_view message);
  void ClearError();

  /// Totals so far (0 for a key never used), and the last reason of `what` ("" if none).
  std::uint64_t rejected(std::string_view what) const;
  std::uint64_t counter(std::string_view what) const;
  std::string last_reason(std::string_view what) const;
  const std::string& name() const { return name_; }

  /// The status as of now; ends the period (the next one's WARN needs a new rejection).
  diagnostic_msgs::msg::DiagnosticStatus TakeStatus();
  /// Publishes TakeStatus() in a DiagnosticArray stamped now (what the timer does).
  void Publish();

 private:
  struct Entry {
    std::string key;
    bool is_reject = false;
    std::uint64_t total = 0;
    std::string last_reason;  // reserved to kMaxReasonChars at creation
    Time last_time;
  };
  Time StampNow() const;
  Entry& Find(const char* what, bool is_reject);  // mutex_ held
  // Real-time callers that found mutex_ taken: per-key lock-free counts.
  struct DeferredSlot {
    std::atomic<const char*> what{nullptr};  // claimed once, never released
    std::atomic<bool> is_reject{false};
    std::atomic<bool> ready{false};          // what and is_reject are set
    std::atomic<std::uint64_t> n{0};
  };
  static constexpr std::size_t kDeferredSlots = 16;
  void Defer(const char* what, bool is_reject, std::uint64_t n);
  void FoldDeferred();  // mutex_ held
  std::uint64_t PendingLocked(std::string_view what, bool is_reject) const;  // mutex_ held
  const Entry* FindConst(std::string_view what, bool is_reject) const;  // mutex_ held

  std::string name_;
  std::string hardware_id_;
  const Clock* clock_;
  std::shared_ptr<Publisher<diagnostic_msgs::msg::DiagnosticArray>> publisher_;
  std::unique_ptr<Timer> timer_;

  mutable std::mutex mutex_;
  std::array<DeferredSlot, kDeferredSlots> deferred_;
  std::atomic<std::uint64_t> deferred_lost_{0};  // every slot taken by other keys (counted)
  std::atomic<bool> any_deferred_{false};
  // SetError / ClearError from a real-time caller that found mutex_ taken: the newest state
  // waits here for the next fold. The text is written under a sequence count (odd while the
  // caller writes); a fold that sees the count move leaves it for the next one.
  enum DeferredError : int { kNoDeferredError = 0, kDeferredSet = 1, kDeferredClear = 2 };
  std::atomic<int> deferred_error_{kNoDeferredError};
  std::atomic<std::uint32_t> deferred_error_seq_{0};
  std::atomic<std::size_t> deferred_error_size_{0};
  std::array<std::atomic<char>, kMaxReasonChars> deferred_error_text_{};
  void DeferError(bool set, std::string_view message);
  void ApplyError(bool set, std::string_view message);  // mutex_ held
  std::vector<Entry> entries_;
  std::uint64_t rejected_in_period_ = 0;
  int last_entry_ = -1;  // the entry of the last rejection
  bool error_ = false;
  std::string error_message_;

  std::mutex take_mutex_;
  std::vector<Entry> snapshot_;  // entries copied under mutex_, reused: no allocation there
};

}  // namespace footfall::runtime
