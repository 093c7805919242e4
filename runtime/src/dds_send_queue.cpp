#include "footfall/runtime/dds_send_queue.hpp"

#include <pthread.h>

#include <cerrno>

#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/logger.hpp"
#include "footfall/runtime/periodic_loop.hpp"

namespace footfall::runtime {

DdsSendQueue::DdsSendQueue(DdsWriter* writer, const std::string& name, DeliverLocal deliver_local)
    : writer_(writer), deliver_local_(std::move(deliver_local)), name_(name), slots_(kCapacity) {
  static_assert((kCapacity & (kCapacity - 1)) == 0, "capacity must be a power of two");
  for (std::size_t i = 0; i < kCapacity; ++i) slots_[i].seq.store(i, std::memory_order_relaxed);
  sem_init(&items_, 0, 0);
  thread_ = std::thread([this, name] {
    const std::string thread_name = ("tx" + name).substr(0, 15);
    pthread_setname_np(pthread_self(), thread_name.c_str());
    Run();
  });
}

DdsSendQueue::~DdsSendQueue() {
  stop_.store(true, std::memory_order_release);
  sem_post(&items_);
  if (thread_.joinable()) thread_.join();
  sem_destroy(&items_);
}

bool DdsSendQueue::Push(std::shared_ptr<const void> sample, bool to_dds, bool to_local, const MessageInfo& info) {
  std::size_t pos = head_.load(std::memory_order_relaxed);
  Slot* slot = nullptr;
  for (;;) {
    slot = &slots_[pos & (kCapacity - 1)];
    const std::size_t seq = slot->seq.load(std::memory_order_acquire);
    const auto dif = static_cast<std::intptr_t>(seq) - static_cast<std::intptr_t>(pos);
    if (dif == 0) {
      if (head_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) break;
    } else if (dif < 0) {
      dropped_.fetch_add(1, std::memory_order_relaxed);  // full: the sender is behind
      return false;
    } else {
      pos = head_.load(std::memory_order_relaxed);
    }
  }
  slot->sample = std::move(sample);
  slot->to_dds = to_dds;
  slot->to_local = to_local;
  slot->info = info;
  slot->seq.store(pos + 1, std::memory_order_release);
  sem_post(&items_);
  return true;
}

bool DdsSendQueue::PopInto(std::shared_ptr<const void>* out, Slot* flags) {
  Slot& slot = slots_[tail_ & (kCapacity - 1)];
  // A producer that reserved this slot may not have filled it yet (another one filled a
  // later slot and posted first): it is between two instructions, so wait for it.
  while (slot.seq.load(std::memory_order_acquire) != tail_ + 1) {
    if (head_.load(std::memory_order_acquire) == tail_) return false;  // nothing reserved
    std::this_thread::yield();
  }
  *out = std::move(slot.sample);
  flags->to_dds = slot.to_dds;
  flags->to_local = slot.to_local;
  flags->info = slot.info;
  slot.sample.reset();
  slot.seq.store(tail_ + kCapacity, std::memory_order_release);
  ++tail_;
  return true;
}

void DdsSendQueue::Run() {
  std::uint64_t reported = 0;  // drops already logged: said here, never on the publisher's thread
  int priority = 0;
  for (;;) {
    while (sem_wait(&items_) != 0 && errno == EINTR) {
    }
    FollowRealtimeRelayPriority(&priority);
    // Read before draining: once stop is seen, every Push happened before it (the queue is
    // being destroyed), so this drain sends them all. Checked after the drain instead, a
    // Push landing between the drain's end and the check would be lost (a test found it).
    const bool stopping = stop_.load(std::memory_order_acquire);
    std::shared_ptr<const void> sample;
    Slot flags;  // only its flags and info are used
    while (PopInto(&sample, &flags)) {
      if (deliver_local_ && flags.to_local) deliver_local_(sample, flags.info);
      if (writer_ != nullptr && flags.to_dds) {
        if (writer_->Write(sample.get()))
          sent_.fetch_add(1, std::memory_order_relaxed);
        else
          failed_.fetch_add(1, std::memory_order_relaxed);
      }
      sample.reset();  // a pooled message goes back to its pool here, off the publisher's thread
    }
    const std::uint64_t dropped = dropped_.load(std::memory_order_relaxed);
    if (dropped > reported && (reported == 0 || dropped / 100 > reported / 100))
      GetLogger("dds")->warn("{}: send queue full, {} sample(s) not sent so far (the sender thread falls behind the publisher)",
                             name_, dropped);
    reported = dropped;
    if (stopping) return;
  }
}

}  // namespace footfall::runtime
