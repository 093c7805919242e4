// The per-process runtime: the topic table, the one DDS participant, the clocks, the
// callback executor and the timers. Components of every container in the process share
// one Context, so in-process delivery crosses container boundaries too.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <typeindex>
#include <vector>

#include "footfall/runtime/callback_executor.hpp"
#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/periodic_loop.hpp"
#include "footfall/runtime/timers.hpp"
#include "footfall/runtime/topic.hpp"

namespace footfall::runtime {

struct ContextOptions {
  bool enable_dds = true;           ///< false: in-process only (unit tests, lock-step runs)
  DdsOptions dds;
  ClockType clock = ClockType::kWall;
  /// With simulated time, follow /clock from another process (true) or only a local
  /// source component that calls sim_clock()->Advance() (false; the simulator's host).
  bool follow_clock_topic = true;
  int executor_threads = 2;         ///< 0 = manual executor (RunUntilIdle by a driver)
};

struct TopicInfo {
  std::string name;
  std::string dds_type_name;
  std::size_t local_subscriptions = 0;
  int remote_readers = 0;
  int remote_writers = 0;
  TopicCounters counters;
};

class Context {
 public:
  explicit Context(ContextOptions options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// The topic `name` of type T, created on first use. Throws std::invalid_argument if
  /// the topic exists with another type (naming the topic and both types).
  template <class T>
  TopicEntry<T>& GetTopic(const std::string& name);

  /// The participant, created on first use; null when DDS is disabled.
  DdsParticipant* dds();

  Clock& clock() { return *clock_; }
  WallClock& wall_clock() { return wall_; }
  /// Non-null when the process runs on simulated time.
  SimClock* sim_clock() { return sim_.get(); }
  CallbackExecutor& executor() { return executor_; }
  TimerService& timers() { return timers_; }
  const ContextOptions& options() const { return options_; }

  /// Loops whose statistics `LoopStats()` reports (components register theirs).
  void RegisterLoop(PeriodicLoop* loop);
  void UnregisterLoop(PeriodicLoop* loop);
  std::vector<LoopStats> AllLoopStats() const;

  std::vector<TopicInfo> Topics() const;

  /// Starts executor threads and timers. Components start their loops in OnStart.
  void Start();
  void Stop();

 private:
  void FollowClockTopic();

  ContextOptions options_;
  WallClock wall_;
  std::unique_ptr<SimClock> sim_;
  Clock* clock_;
  CallbackExecutor executor_;
  TimerService timers_;
  mutable std::mutex mutex_;
  std::unique_ptr<DdsParticipant> dds_;
  std::map<std::string, std::unique_ptr<TopicEntryBase>> topics_;
  std::vector<PeriodicLoop*> loops_;
  void OnClockSample(Time t, const MessageInfo& info);
  /// The same /clock writer jumping back further than this restarted its simulation, ns.
  static constexpr std::int64_t kClockResetAfterNs = 1'000'000'000;
  std::shared_ptr<Strand> clock_strand_;
  bool has_clock_writer_ = false;  // /clock reader thread only
  Guid clock_writer_{};
  std::shared_ptr<void> clock_subscription_;
  bool started_ = false;
};

template <class T>
TopicEntry<T>& Context::GetTopic(const std::string& name) {
  if (name.empty() || name[0] != '/')
    throw std::invalid_argument("topic name '" + name + "' must be absolute (start with '/')");
  DdsParticipant* participant = dds();
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(name);
  if (it == topics_.end()) {
    auto entry = std::make_unique<TopicEntry<T>>(name, participant);
    auto* raw = entry.get();
    topics_.emplace(name, std::move(entry));
    return *raw;
  }
  if (it->second->type() != std::type_index(typeid(T)))
    throw std::invalid_argument("topic '" + name + "' has type " + it->second->dds_type_name() +
                                ", not " + MessageTraits<T>::kDdsTypeName);
  return static_cast<TopicEntry<T>&>(*it->second);
}

}  // namespace footfall::runtime
