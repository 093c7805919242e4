#include "footfall/runtime/context.hpp"

#include <algorithm>

#include "footfall/runtime/logger.hpp"

namespace footfall::runtime {

Context::Context(ContextOptions options)
    : options_(std::move(options)),
      sim_(options_.clock == ClockType::kSimulated ? std::make_unique<SimClock>() : nullptr),
      clock_(sim_ ? static_cast<Clock*>(sim_.get()) : static_cast<Clock*>(&wall_)),
      executor_(options_.executor_threads),
      timers_(&wall_, sim_.get()) {
  if (sim_ && options_.follow_clock_topic && options_.enable_dds) FollowClockTopic();
}

Context::~Context() {
  Stop();
  clock_subscription_.reset();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    topics_.clear();  // DDS entities go before the participant
  }
  dds_.reset();
}

DdsParticipant* Context::dds() {
  if (!options_.enable_dds) return nullptr;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!dds_) dds_ = std::make_unique<DdsParticipant>(options_.dds);
  return dds_.get();
}

void Context::FollowClockTopic() {
  // Another host's simulator publishes /clock; samples only move time forward.
  auto& topic = GetTopic<rosgraph_msgs::msg::Clock>("/clock");
  clock_strand_ = executor_.CreateStrand("clock");
  QosProfile qos = QosProfile::BestEffort(1);
  auto core = std::make_shared<SubscriptionCore<rosgraph_msgs::msg::Clock>>(
      "/clock",
      [this](const std::shared_ptr<const rosgraph_msgs::msg::Clock>& c, const MessageInfo& info) {
        // In this process the simulator drives the clock itself (SimClock::Advance, or its
        // SimClockDriver off the real-time thread): following its own /clock again would
        // run every observer twice, on the publisher's (real-time) thread.
        if (!info.from_dds) return;
        OnClockSample(Time{static_cast<std::int64_t>(c->clock().sec()) * kNsPerSecond + c->clock().nanosec()}, info);
      },
      Delivery::kInlineAnyThread, 1, clock_strand_);  // Advance is thread-safe: no executor hop
  topic.Add(core, qos.durability);
  topic.EnsureReader(qos);
  clock_subscription_ =
      std::make_shared<Subscription<rosgraph_msgs::msg::Clock>>(&topic, core, qos);
}

void Context::OnClockSample(Time t, const MessageInfo& info) {
  // One reader thread calls this, so Advance and Reset never run concurrently.
  const Time now = sim_->Now();
  const bool first = !has_clock_writer_;
  const bool new_writer = !first && info.publisher_guid != clock_writer_;
  has_clock_writer_ = true;
  clock_writer_ = info.publisher_guid;
  if (t.ns >= now.ns) {
    sim_->Advance(t);
    return;
  }
  // Back in time. A late sample of the same simulator is dropped (time never rewinds for
  // it); a simulator that restarted (a new /clock writer, or the same one more than
  // kClockResetAfterNs back) starts a new timeline, which the graph follows.
  if (!first && (new_writer || now.ns - t.ns > kClockResetAfterNs)) {
    GetLogger("clock")->warn("clock reset: /clock went back from {:.3f} s to {:.3f} s ({}); following the new timeline",
                             now.seconds(), t.seconds(),
                             new_writer ? "new writer " + GuidToString(info.publisher_guid) : std::string("same writer"));
    sim_->Reset(t);
  }
}

void Context::RegisterLoop(PeriodicLoop* loop) {
  std::lock_guard<std::mutex> lock(mutex_);
  loops_.push_back(loop);
}

void Context::UnregisterLoop(PeriodicLoop* loop) {
  std::lock_guard<std::mutex> lock(mutex_);
  loops_.erase(std::remove(loops_.begin(), loops_.end(), loop), loops_.end());
}

std::vector<LoopStats> Context::AllLoopStats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<LoopStats> out;
  for (const auto* l : loops_) out.push_back(l->Stats());
  return out;
}

std::vector<TopicInfo> Context::Topics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TopicInfo> out;
  for (const auto& [name, t] : topics_) {
    out.push_back({name, t->dds_type_name(), t->local_subscriptions(), t->remote_readers(),
                   t->remote_writers(), t->counters()});
  }
  return out;
}

void Context::Start() {
  if (started_) return;
  started_ = true;
  executor_.Start();
  timers_.Start();
}

void Context::Stop() {
  if (!started_) return;
  started_ = false;
  if (sim_) sim_->Interrupt();
  timers_.Stop();
  executor_.Stop();
}

}  // namespace footfall::runtime
