// DdsSendQueue: a real-time publisher never waits on a network send. The sends happen on
// the queue's thread, in order; a publisher whose writer is stuck returns at once; a full
// ring drops and counts instead of blocking; what is queued is sent before the queue goes.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "footfall/runtime/dds_participant.hpp"
#include "footfall/runtime/dds_send_queue.hpp"

namespace fr = footfall::runtime;

namespace {

// A writer that records what it sent and on which thread, and can be held (a stuck network).
class FakeWriter : public fr::DdsWriter {
 public:
  bool Write(const void* sample) override {
    std::unique_lock<std::mutex> lock(mutex_);
    released_.wait(lock, [&] { return !held_; });
    values_.push_back(*static_cast<const int*>(sample));
    threads_.push_back(std::this_thread::get_id());
    return true;
  }
  int remote_readers() const override { return 1; }
  void Hold(bool h) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      held_ = h;
    }
    released_.notify_all();
  }
  std::vector<int> values() {
    std::lock_guard<std::mutex> lock(mutex_);
    return values_;
  }
  std::vector<std::thread::id> threads() {
    std::lock_guard<std::mutex> lock(mutex_);
    return threads_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable released_;
  bool held_ = false;
  std::vector<int> values_;
  std::vector<std::thread::id> threads_;
};

bool WaitFor(const std::function<bool()>& pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return pred();
}

}  // namespace

TEST(DdsSendQueue, SendsInOrderOnItsOwnThread) {
  FakeWriter w;
  fr::DdsSendQueue q(&w, "/t");
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(WaitFor([&] { return q.Push(std::make_shared<const int>(i)); }));
  }
  ASSERT_TRUE(WaitFor([&] { return w.values().size() == 100; }));
  for (int i = 0; i < 100; ++i) EXPECT_EQ(w.values()[static_cast<std::size_t>(i)], i);
  for (const auto& t : w.threads()) EXPECT_NE(t, std::this_thread::get_id()) << "a send ran on the publisher's thread";
  EXPECT_EQ(q.sent(), 100u);
}

TEST(DdsSendQueue, AStuckWriterNeverBlocksThePublisherAndAFullRingDropsAndCounts) {
  FakeWriter w;
  w.Hold(true);  // the network is stuck
  fr::DdsSendQueue q(&w, "/t");
  const auto t0 = std::chrono::steady_clock::now();
  int accepted = 0;
  for (int i = 0; i < 50; ++i) accepted += q.Push(std::make_shared<const int>(i)) ? 1 : 0;
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, 1.0) << "Push waited on the stuck writer";  // 50 pushes; a wait would be forever
  // One sample may be in the stuck Write, the ring holds the capacity, the rest dropped.
  EXPECT_LE(accepted, static_cast<int>(fr::DdsSendQueue::kCapacity) + 1);
  EXPECT_EQ(q.dropped(), static_cast<std::uint64_t>(50 - accepted));
  w.Hold(false);
  ASSERT_TRUE(WaitFor([&] { return w.values().size() == static_cast<std::size_t>(accepted); }));
  EXPECT_EQ(w.values().front(), 0);
}

TEST(DdsSendQueue, WhatIsQueuedIsSentBeforeTheQueueGoes) {
  FakeWriter w;
  {
    fr::DdsSendQueue q(&w, "/t");
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(q.Push(std::make_shared<const int>(i)));
  }
  EXPECT_EQ(w.values(), (std::vector<int>{0, 1, 2}));
}

TEST(DdsSendQueue, ManyProducersLoseNothingTheyWereToldWasQueued) {
  FakeWriter w;
  std::atomic<int> accepted{0};
  {
    fr::DdsSendQueue q(&w, "/t");
    std::vector<std::thread> producers;
    for (int p = 0; p < 3; ++p)
      producers.emplace_back([&, p] {
        for (int i = 0; i < 2000; ++i)
          if (q.Push(std::make_shared<const int>(p * 10000 + i))) accepted.fetch_add(1);
      });
    for (auto& t : producers) t.join();
  }
  EXPECT_EQ(static_cast<int>(w.values().size()), accepted.load());
  // Each producer's samples stay in its order.
  std::vector<int> last(3, -1);
  for (int v : w.values()) {
    const int p = v / 10000, i = v % 10000;
    EXPECT_GT(i, last[static_cast<std::size_t>(p)]);
    last[static_cast<std::size_t>(p)] = i;
  }
}
