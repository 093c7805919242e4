#include "footfall/runtime/dds_send_queue.hpp"

#include <pthread.h>

#include <cerrno>

#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/logger.hpp"
#include "footfall/runtime/periodic_loop.hpp"

namespace footfall::runtime {

DdsSendQueue::DdsSendQueue(DdsWriter* writer, const std::string& name, DeliverLocal deliver_local)
    : writer_(writer), deliver_local_(std::move(deliver_local)), name_(name) {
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
  const bool pushed = ring_.TryPush([&](Entry& e) {
    e.sample = std::move(sample);
    e.to_dds = to_dds;
    e.to_local = to_local;
    e.info = info;
  });
  if (!pushed) {
    dropped_.fetch_add(1, std::memory_order_relaxed);  // full: the sender is behind
    return false;
  }
  sem_post(&items_);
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
    Entry e;
    while (ring_.TryPop([&](Entry& slot) {
      e.sample = std::move(slot.sample);  // the slot lets go of the sample here
      e.to_dds = slot.to_dds;
      e.to_local = slot.to_local;
      e.info = slot.info;
    })) {
      const std::shared_ptr<const void>& sample = e.sample;
      if (deliver_local_ && e.to_local) deliver_local_(sample, e.info);
      if (writer_ != nullptr && e.to_dds) {
        if (writer_->Write(sample.get()))
          sent_.fetch_add(1, std::memory_order_relaxed);
        else
          failed_.fetch_add(1, std::memory_order_relaxed);
      }
      e.sample.reset();  // a pooled message goes back to its pool here, off the publisher's thread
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
