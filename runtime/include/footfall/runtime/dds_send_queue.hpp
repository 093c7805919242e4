// Sends a topic's samples to its DdsWriter from a normal-priority thread of its own, so a
// publisher on a real-time thread (the robot's 500 Hz tick, the controller it runs inline)
// never waits on serialisation or a network send. When the process runs free (a threaded
// executor), the same thread also hands the samples to the topic's queued in-process
// subscriptions (`deliver_local`): queueing onto a strand takes the strand's and the
// executor's mutexes, which the real-time thread must not share with normal threads.
// Inline subscriptions still run on the publisher's thread, zero copy.
//
// Push() takes no lock and allocates nothing: a BoundedMpscRing (D. Vyukov's bounded
// queue), and a POSIX semaphore to wake the sender (sem_post
// only enters the kernel when the sender sleeps, and never blocks). A full ring refuses the
// newest sample and counts it: a send queue that backs up means the network is slower than
// the loop, and the loop must not wait for it. The sender keeps a reference to each queued
// sample, so a publisher's message pool must hold more than the ring (capacity 4; the
// robot's and controller's pools hold 8).
#pragma once

#include <semaphore.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "footfall/runtime/bounded_mpsc_ring.hpp"
#include "footfall/runtime/message_info.hpp"

namespace footfall::runtime {

class DdsWriter;

class DdsSendQueue {
 public:
  static constexpr std::size_t kCapacity = 4;

  using DeliverLocal = std::function<void(const std::shared_ptr<const void>&, const MessageInfo&)>;

  /// `writer` (may be null: in-process only) outlives the queue. `name` names the thread
  /// (the topic). `deliver_local`, when set, runs on the sender thread for every sample,
  /// before it is written.
  DdsSendQueue(DdsWriter* writer, const std::string& name, DeliverLocal deliver_local = {});
  /// Sends what is queued, then stops the thread.
  ~DdsSendQueue();
  DdsSendQueue(const DdsSendQueue&) = delete;
  DdsSendQueue& operator=(const DdsSendQueue&) = delete;

  /// Any thread, lock-free. False (and counted in dropped()) when the ring is full.
  /// `to_dds`: write it to the DataWriter (someone outside listens, or it is latched);
  /// `to_local`: hand it to deliver_local (if set), with `info`.
  bool Push(std::shared_ptr<const void> sample, bool to_dds = true, bool to_local = false, const MessageInfo& info = {});
  /// True when the queue delivers to in-process subscriptions too.
  bool delivers_local() const { return static_cast<bool>(deliver_local_); }

  std::uint64_t sent() const { return sent_.load(std::memory_order_relaxed); }
  std::uint64_t failed() const { return failed_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  /// The sender thread's id (tests check sends happen there).
  std::thread::id sender_thread() const { return thread_.get_id(); }

 private:
  struct Entry {
    std::shared_ptr<const void> sample;
    bool to_dds = true, to_local = false;
    MessageInfo info;
  };
  void Run();
  DdsWriter* writer_;
  DeliverLocal deliver_local_;
  std::string name_;
  BoundedMpscRing<Entry, kCapacity> ring_;
  sem_t items_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> sent_{0}, failed_{0}, dropped_{0};
  std::thread thread_;
};

}  // namespace footfall::runtime
