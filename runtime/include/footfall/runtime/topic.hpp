// Topics: one publish API, two transports.
//
// In the process, a subscriber receives the publisher's std::shared_ptr<const T> itself:
// no copy, no serialisation (rclcpp's intra-process manager, without its copies for
// mixed ownership). Subscribers in other processes or hosts receive it through the one
// Fast DDS DataWriter the topic has in this process; a process never receives its own
// samples back from DDS, so nothing is delivered twice.
//
// Delivery in the process is either queued (the callback runs on the subscribing
// component's strand; a keep-last queue of QoS depth, overflow counted) or inline (the
// callback runs in the publisher's thread before Publish() returns: the control loop's
// path, for short non-blocking callbacks only). Samples from another process arrive on a
// Fast DDS listener thread; for an inline subscription they are posted to the component's
// strand like queued ones, so an inline callback never runs beside the component's own
// strand work (a robot's OnCommand beside its physics step) when its topic comes from
// another process. Only kInlineAnyThread runs them on the listener thread.
//
// A subscription may take the sample's MessageInfo too (writer GUID, source and reception
// timestamps; message_info.hpp). The in-process path builds it on the stack, so inline
// delivery stays allocation-free, and reads the clock only when such a subscription exists.
//
// A callback that throws (anything, std or not) never takes the publisher's thread or the
// subscription's queue down: the exception is caught, counted (Subscription::exceptions(),
// TopicCounters::callback_exceptions) and logged at the 1st, then every 1000th, with the
// topic and the count, and delivery goes on.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <typeindex>
#include <vector>

#include <fmt/format.h>

#include "footfall/runtime/call_gate.hpp"
#include "footfall/runtime/callback_executor.hpp"
#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/dds_send_queue.hpp"
#include "footfall/runtime/logger.hpp"
#include "footfall/runtime/message_info.hpp"
#include "footfall/runtime/message_pool.hpp"
#include "footfall/runtime/message_traits.hpp"
#include "footfall/runtime/qos.hpp"
#include "footfall/runtime/read_mostly.hpp"

namespace footfall::runtime {

enum class Delivery {
  kQueued,  ///< on the component's strand, through a keep-last queue of QoS depth
  kInline,  ///< in-process: in the publisher's thread; from DDS: on the strand, queued
  /// In whatever thread delivers, DDS listener threads included: for thread-safe
  /// callbacks that must not wait for an executor (the /clock follower).
  kInlineAnyThread,
};

struct SubscriptionOptions {
  Delivery delivery = Delivery::kQueued;
};

/// Counters a topic keeps, for `topic info` and tests.
struct TopicCounters {
  std::uint64_t published = 0;        ///< samples published in this process
  std::uint64_t sent_to_dds = 0;      ///< of those, written to DDS (a remote reader existed, or latched)
  std::uint64_t received_from_dds = 0;
  std::uint64_t dds_write_failures = 0;
  std::uint64_t callback_exceptions = 0;  ///< thrown by the callbacks of the current subscriptions
};

class TopicEntryBase {
 public:
  TopicEntryBase(std::string name, std::type_index type, std::string dds_type_name)
      : name_(std::move(name)), type_(type), dds_type_name_(std::move(dds_type_name)) {}
  virtual ~TopicEntryBase() = default;
  const std::string& name() const { return name_; }
  std::type_index type() const { return type_; }
  const std::string& dds_type_name() const { return dds_type_name_; }
  virtual std::size_t local_subscriptions() const = 0;
  virtual int remote_readers() const = 0;
  virtual int remote_writers() const = 0;
  virtual TopicCounters counters() const = 0;

 private:
  std::string name_;
  std::type_index type_;
  std::string dds_type_name_;
};

/// The receiving end inside the process. Owned by the topic's snapshot list and by the
/// component's Subscription handle; deactivated when the handle goes. Every call of the
/// callback goes through a CallGate, so Deactivate() is exact (see there).
template <class T>
class SubscriptionCore : public std::enable_shared_from_this<SubscriptionCore<T>>, public StrandRunnable {
 public:
  using Callback = std::function<void(const std::shared_ptr<const T>&)>;
  using InfoCallback = std::function<void(const std::shared_ptr<const T>&, const MessageInfo&)>;

  SubscriptionCore(std::string topic, Callback cb, Delivery delivery, int depth,
                   std::shared_ptr<Strand> strand)
      : topic_(std::move(topic)), cb_(std::move(cb)), delivery_(delivery),
        depth_(static_cast<std::size_t>(depth)), strand_(std::move(strand)) {}
  SubscriptionCore(std::string topic, InfoCallback cb, Delivery delivery, int depth,
                   std::shared_ptr<Strand> strand)
      : topic_(std::move(topic)), info_cb_(std::move(cb)), delivery_(delivery),
        depth_(static_cast<std::size_t>(depth)), strand_(std::move(strand)) {}

  /// True when the callback takes MessageInfo (the topic then stamps source time).
  bool wants_info() const { return static_cast<bool>(info_cb_); }
  /// True when Deliver() runs the callback on the delivering thread (else it queues).
  bool RunsInline(const MessageInfo& info) const {
    return delivery_ == Delivery::kInlineAnyThread || (delivery_ == Delivery::kInline && !info.from_dds);
  }

  /// Any thread. Inline: runs the callback now. Queued: enqueues (keep-last).
  void Deliver(const std::shared_ptr<const T>& msg, const MessageInfo& info) {
    if (!gate_.open()) return;
    received_.fetch_add(1, std::memory_order_relaxed);
    if (RunsInline(info)) {
      Invoke(msg, info, /*marks_delivered=*/true);
      return;
    }
    bool schedule = false;  // queued, or inline fed from DDS: to the strand
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // Marked with the sample in the queue, under the lock DeliverLatched takes: a joiner
      // that skips its latched sample for this one finds it queued.
      delivered_any_.store(true, std::memory_order_relaxed);
      schedule = Enqueue(msg, info);
    }
    if (schedule) ScheduleDrain();
  }

  /// The latched sample for a late joiner (from Topic::Add): delivered only if nothing
  /// reached this subscription first, so it arrives once, and never after a newer sample
  /// (for queued delivery; inline callbacks from two threads may interleave). Either way
  /// the joiner gets a sample: the latched one, or the newer one that came first, already
  /// running (inline) or queued with a drain posted before this returns (queued: the next
  /// RunUntilIdle of a lock-step driver runs it).
  void DeliverLatched(const std::shared_ptr<const T>& msg, const MessageInfo& info) {
    if (!gate_.open()) return;
    if (delivery_ != Delivery::kQueued) {
      if (delivered_any_.exchange(true)) return;
      received_.fetch_add(1, std::memory_order_relaxed);
      Invoke(msg, info);
      return;
    }
    bool schedule = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (delivered_any_.exchange(true)) {
        // A newer sample is queued, and its publisher may not have posted the drain yet
        // (it does so after this lock): post one from here, so that the joiner's own
        // thread sees it. A second drain of an emptied queue does nothing.
        schedule = !queue_.empty();
      } else {
        received_.fetch_add(1, std::memory_order_relaxed);
        schedule = Enqueue(msg, info);
      }
    }
    if (schedule) ScheduleDrain();
  }

  /// Stops deliveries. When it returns, no callback runs in another thread and none will
  /// start. Called from inside this subscription's own callback it returns at once (the
  /// running call finishes; none starts after it). Waits without a limit otherwise.
  void Deactivate() { gate_.Close(); }

  const std::string& topic() const { return topic_; }
  std::uint64_t received() const { return received_.load(); }
  /// Samples dropped because the keep-last queue was full (the callback was too slow).
  std::uint64_t dropped() const { return dropped_.load(); }
  /// Exceptions the callback threw (caught; delivery went on).
  std::uint64_t exceptions() const { return exceptions_.load(); }

 private:
  void Drain() {
    for (;;) {
      Queued q;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (queue_.empty()) {
          drain_scheduled_ = false;
          return;
        }
        q = queue_.pop_front();
      }
      Invoke(q.msg, q.info);
    }
  }

  struct Queued {
    std::shared_ptr<const T> msg;
    MessageInfo info;
  };

  // Under mutex_. True when a drain has to be posted.
  bool Enqueue(const std::shared_ptr<const T>& msg, const MessageInfo& info) {
    if (queue_.size() >= depth_) {
      queue_.pop_front();
      dropped_.fetch_add(1, std::memory_order_relaxed);
    }
    queue_.push_back(Queued{msg, info});
    if (drain_scheduled_) return false;
    drain_scheduled_ = true;
    return true;
  }

  // A reference to this core, not a std::function: queued delivery allocates nothing
  // once the queues have reached their working size.
  void ScheduleDrain() { strand_->Post(std::weak_ptr<StrandRunnable>(this->shared_from_this())); }
  void RunOnStrand() override { Drain(); }

  // `marks_delivered`: an inline delivery counts as this subscription's first only once
  // its call has entered the gate (a call refused by a closing gate delivered nothing, and
  // must not make a late joiner skip its latched sample).
  void Invoke(const std::shared_ptr<const T>& msg, const MessageInfo& info, bool marks_delivered = false) {
    CallGate::Scope scope(gate_);
    if (!scope) return;
    if (marks_delivered && !delivered_any_.load(std::memory_order_relaxed))
      delivered_any_.store(true, std::memory_order_relaxed);
    try {
      if (info_cb_)
        info_cb_(msg, info);
      else
        cb_(msg);
    } catch (const std::exception& e) {
      OnException(e.what());
    } catch (...) {
      OnException(nullptr);
    }
  }

  // Logs the 1st exception, then every 1000th: a callback throwing at 500 Hz must not
  // flood the log (nor slow the publisher with formatting).
  void OnException(const char* what) {
    const std::uint64_t n = exceptions_.fetch_add(1, std::memory_order_relaxed) + 1;
    if (n != 1 && n % 1000 != 0) return;
    GetLogger("topic")->error(
        "subscription callback on '{}' threw {} (exception {} of this subscription; logged at the 1st and every "
        "1000th)",
        topic_, what ? fmt::format("'{}'", what) : std::string("a non-std exception"), n);
  }

  std::string topic_;
  Callback cb_;
  InfoCallback info_cb_;
  Delivery delivery_;
  std::size_t depth_;
  std::shared_ptr<Strand> strand_;
  std::mutex mutex_;
  detail::RingQueue<Queued> queue_;
  bool drain_scheduled_ = false;
  CallGate gate_;
  std::atomic<bool> delivered_any_{false};  // set by the first delivery (latched or not)
  std::atomic<std::uint64_t> received_{0}, dropped_{0}, exceptions_{0};
};

/// One topic of one type in this process.
template <class T>
class TopicEntry final : public TopicEntryBase {
 public:
  using Core = SubscriptionCore<T>;
  using List = std::vector<std::shared_ptr<Core>>;

  TopicEntry(std::string name, DdsParticipant* dds)
      : TopicEntryBase(std::move(name), typeid(T), MessageTraits<T>::kDdsTypeName),
        dds_(dds), subs_(std::make_unique<const List>()) {}

  ~TopicEntry() override {
    reader_.reset();  // stop DDS callbacks before the list goes
    send_queue_.reset();  // sends what is queued, before its writer goes
    writer_.reset();
  }

  /// Creates the DataWriter on first call (cross-process topics only). `send_off_thread`:
  /// samples go to DDS from a sender thread of the topic's (DdsSendQueue), never from the
  /// publisher's thread; once one publisher asks, the topic sends so for all.
  /// `defer_queued` (with send_off_thread; the process runs free): queued in-process
  /// subscriptions are fed from that thread too, so a real-time publisher takes no strand
  /// or executor lock. In lock step (a manual executor) they stay synchronous: the driver
  /// must see the work it has to run.
  void EnsureWriter(const QosProfile& qos, bool send_off_thread = false, bool defer_queued = false) {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool to_dds = qos.cross_process && dds_ != nullptr;
    if (to_dds && !writer_) {
      writer_ = dds_->CreateWriter(name(), dds_type_name(), &NewType, qos);
      writer_raw_.store(writer_.get(), std::memory_order_release);
    }
    if (!send_off_thread || send_queue_ || !(writer_ || defer_queued)) return;
    DdsSendQueue::DeliverLocal local;
    if (defer_queued)
      local = [this](const std::shared_ptr<const void>& sample, const MessageInfo& info) {
        DeliverQueued(std::static_pointer_cast<const T>(sample), info);
      };
    send_queue_ = std::make_unique<DdsSendQueue>(writer_.get(), name(), std::move(local));
    queue_raw_.store(send_queue_.get(), std::memory_order_release);
  }
  /// True when this topic's DDS sends run on its sender thread.
  bool sends_off_thread() const { return queue_raw_.load(std::memory_order_acquire) != nullptr; }

  /// Creates the DataReader on first call (cross-process topics only).
  void EnsureReader(const QosProfile& qos) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!qos.cross_process || dds_ == nullptr || reader_) return;
    reader_ = dds_->CreateReader(
        name(), dds_type_name(), &NewType, qos, [] { return std::static_pointer_cast<void>(std::make_shared<T>()); },
        [this](std::shared_ptr<void> sample, const MessageInfo& info) {
          received_from_dds_.fetch_add(1, std::memory_order_relaxed);
          DeliverLocal(std::static_pointer_cast<const T>(sample), info);
        });
  }

  void Add(const std::shared_ptr<Core>& core, Durability durability) {
    std::shared_ptr<const T> latched;
    MessageInfo latched_info;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto next = std::make_unique<List>(subs_.writer_view());
      next->push_back(core);
      subs_.Replace(std::move(next));
      if (core->wants_info()) info_subs_.fetch_add(1, std::memory_order_relaxed);
      if (!core->RunsInline(MessageInfo{})) queued_subs_.fetch_add(1, std::memory_order_relaxed);
      if (durability == Durability::kTransientLocal) {
        latched = last_;
        latched_info = last_info_;
      }
    }
    if (latched) core->DeliverLatched(latched, latched_info);  // a late joiner gets it, once
  }

  void Remove(const Core* core) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto next = std::make_unique<List>();
    for (const auto& c : subs_.writer_view()) {
      if (c.get() != core) {
        next->push_back(c);
        continue;
      }
      if (c->wants_info()) info_subs_.fetch_sub(1, std::memory_order_relaxed);
      if (!c->RunsInline(MessageInfo{})) queued_subs_.fetch_sub(1, std::memory_order_relaxed);
    }
    subs_.Replace(std::move(next));
  }

  /// The publish path: every local subscriber gets the pointer, then DDS if anyone
  /// outside listens. Allocation-free for inline subscribers. `publisher` names the
  /// local Publisher in MessageInfo.
  void Publish(const std::shared_ptr<const T>& msg, bool keep_last, const Guid& publisher) {
    published_.fetch_add(1, std::memory_order_relaxed);
    MessageInfo info;
    info.publisher_guid = publisher;
    // The clock is read only when someone will see it: the inline control path stays cheap.
    if (keep_last || info_subs_.load(std::memory_order_relaxed) > 0)
      info.source_timestamp_ns = info.reception_timestamp_ns = SystemTimeNow().ns;
    DdsSendQueue* q = queue_raw_.load(std::memory_order_acquire);
    // Queued subscriptions fed from the sender thread (the real-time path; never latched).
    const bool defer = q != nullptr && q->delivers_local() && !keep_last;
    if (keep_last) {
      // The latched sample and the list it goes to are read together, under the lock Add
      // takes: a joiner either is in this list or finds this sample latched, never both.
      std::unique_lock<std::mutex> lock(mutex_);
      last_ = msg;
      last_info_ = info;
      const auto subs = subs_.Read();
      lock.unlock();
      for (const auto& s : *subs) s->Deliver(msg, info);
    } else if (defer) {
      const auto subs = subs_.Read();
      for (const auto& s : *subs)
        if (s->RunsInline(info)) s->Deliver(msg, info);
    } else {
      DeliverLocal(msg, info);
    }
    DdsWriter* w = writer_raw_.load(std::memory_order_acquire);
    // A latched (transient-local) sample goes to DDS even with no remote reader yet: the
    // DataWriter's own history then serves readers in other processes that match later
    // (CameraInfo is published once, in the camera's constructor, before any mapper).
    const bool to_dds = w != nullptr && (keep_last || w->remote_readers() > 0);
    const bool to_local = defer && queued_subs_.load(std::memory_order_relaxed) > 0;
    if (q != nullptr) {
      // A full queue counts the drop (sender thread's log, and counters()).
      if (to_dds || to_local) q->Push(std::static_pointer_cast<const void>(msg), to_dds, to_local, info);
    } else if (to_dds) {
      if (w->Write(msg.get())) {
        sent_.fetch_add(1, std::memory_order_relaxed);
      } else {
        write_failures_.fetch_add(1, std::memory_order_relaxed);
      }
    }
  }

  DdsParticipant* dds() const { return dds_; }

  std::size_t local_subscriptions() const override { return subs_.Read()->size(); }
  int remote_readers() const override {
    DdsWriter* w = writer_raw_.load();
    return w ? w->remote_readers() : 0;
  }
  int remote_writers() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return reader_ ? reader_->remote_writers() : 0;
  }
  TopicCounters counters() const override {
    TopicCounters c{published_.load(), sent_.load(), received_from_dds_.load(), write_failures_.load(), 0};
    if (const DdsSendQueue* q = queue_raw_.load(std::memory_order_acquire)) {
      c.sent_to_dds += q->sent();
      c.dds_write_failures += q->failed() + q->dropped();  // dropped: the send queue was full
    }
    for (const auto& s : *subs_.Read()) c.callback_exceptions += s->exceptions();
    return c;
  }

 private:
  static eprosima::fastdds::dds::TopicDataType* NewType() {
    return new typename MessageTraits<T>::PubSubType();
  }
  void DeliverLocal(const std::shared_ptr<const T>& msg, const MessageInfo& info) {
    const auto subs = subs_.Read();
    for (const auto& s : *subs) s->Deliver(msg, info);
  }
  // The sender thread's half of a deferred publish: the queued subscriptions.
  void DeliverQueued(const std::shared_ptr<const T>& msg, const MessageInfo& info) {
    const auto subs = subs_.Read();
    for (const auto& s : *subs)
      if (!s->RunsInline(info)) s->Deliver(msg, info);
  }

  DdsParticipant* dds_;
  mutable std::mutex mutex_;
  ReadMostly<List> subs_;  // read on every publish, lock-free (the real-time tick publishes)
  std::shared_ptr<const T> last_;   // the latched sample (guarded by mutex_)
  MessageInfo last_info_;
  std::atomic<int> info_subs_{0};   // subscriptions that take MessageInfo
  std::atomic<int> queued_subs_{0}; // subscriptions that queue in-process samples
  std::unique_ptr<DdsWriter> writer_;
  std::atomic<DdsWriter*> writer_raw_{nullptr};
  std::unique_ptr<DdsSendQueue> send_queue_;
  std::atomic<DdsSendQueue*> queue_raw_{nullptr};
  std::unique_ptr<DdsReader> reader_;
  std::atomic<std::uint64_t> published_{0}, sent_{0}, received_from_dds_{0}, write_failures_{0};
};

/// A component's publisher. Not thread-safe for Borrow(); Publish() is.
template <class T>
class Publisher {
 public:
  Publisher(TopicEntry<T>* topic, QosProfile qos, std::size_t pool_size)
      : topic_(topic), qos_(qos), pool_(pool_size), guid_(NewLocalPublisherGuid(topic->dds())) {}

  /// Zero-copy in the process: subscribers receive this very pointer.
  void Publish(std::shared_ptr<const T> msg) {
    topic_->Publish(msg, qos_.durability == Durability::kTransientLocal, guid_);
  }
  /// Copies `msg` into a new shared message first.
  void Publish(const T& msg) { Publish(std::make_shared<const T>(msg)); }

  /// A preallocated message to fill and Publish(): no allocation on the hot path.
  std::shared_ptr<T> Borrow() { return pool_.Borrow(); }
  std::uint64_t pool_grown() const { return pool_.grown(); }

  const std::string& topic() const { return topic_->name(); }
  const QosProfile& qos() const { return qos_; }
  /// What in-process subscribers see as MessageInfo::publisher_guid.
  const Guid& guid() const { return guid_; }
  std::size_t local_subscriptions() const { return topic_->local_subscriptions(); }
  int remote_readers() const { return topic_->remote_readers(); }
  TopicCounters counters() const { return topic_->counters(); }

 private:
  TopicEntry<T>* topic_;
  QosProfile qos_;
  MessagePool<T> pool_;
  Guid guid_;
};

/// A component's subscription; destroying it stops deliveries.
template <class T>
class Subscription {
 public:
  Subscription(TopicEntry<T>* topic, std::shared_ptr<SubscriptionCore<T>> core, QosProfile qos)
      : topic_(topic), core_(std::move(core)), qos_(qos) {}
  ~Subscription() {
    topic_->Remove(core_.get());
    core_->Deactivate();
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;

  const std::string& topic() const { return topic_->name(); }
  const QosProfile& qos() const { return qos_; }
  std::uint64_t received() const { return core_->received(); }
  std::uint64_t dropped() const { return core_->dropped(); }
  /// Exceptions its callback threw (caught, counted, delivery went on).
  std::uint64_t exceptions() const { return core_->exceptions(); }
  int remote_writers() const { return topic_->remote_writers(); }

 private:
  TopicEntry<T>* topic_;
  std::shared_ptr<SubscriptionCore<T>> core_;
  QosProfile qos_;
};

}  // namespace footfall::runtime
