// BoundedMpscRing: the lock-free hand-off from real-time threads (DdsSendQueue's samples,
// the log relay's lines). Order, fullness, and many producers against one consumer.
#include "footfall/runtime/bounded_mpsc_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace fr = footfall::runtime;

TEST(BoundedMpscRing, OneProducerKeepsOrderAndAFullRingRefuses) {
  fr::BoundedMpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.TryPush([&](int& v) { v = i; }));
  EXPECT_FALSE(ring.TryPush([](int& v) { v = 99; })) << "a full ring refuses, never overwrites";
  for (int i = 0; i < 4; ++i) {
    int got = -1;
    ASSERT_TRUE(ring.TryPop([&](int& v) { got = v; }));
    EXPECT_EQ(got, i);
  }
  EXPECT_FALSE(ring.TryPop([](int&) { FAIL() << "popped from an empty ring"; }));
  // Wrapped around: the slots are reused in order.
  for (int round = 0; round < 3; ++round) {
    EXPECT_TRUE(ring.TryPush([&](int& v) { v = 100 + round; }));
    int got = -1;
    ASSERT_TRUE(ring.TryPop([&](int& v) { got = v; }));
    EXPECT_EQ(got, 100 + round);
  }
}

TEST(BoundedMpscRing, ManyProducersOneConsumerEachItemOnceInEachProducersOrder) {
  struct Item {
    int producer = -1, seq = -1;
  };
  fr::BoundedMpscRing<Item, 64> ring;
  constexpr int kProducers = 4, kEach = 20000;
  std::atomic<int> done{0};
  std::vector<std::thread> producers;
  for (int p = 0; p < kProducers; ++p)
    producers.emplace_back([&, p] {
      for (int i = 0; i < kEach;)
        if (ring.TryPush([&](Item& it) { it = Item{p, i}; }))
          ++i;
        else
          std::this_thread::yield();  // full: the consumer is behind
      done.fetch_add(1);
    });
  std::vector<int> next(kProducers, 0);
  int taken = 0, out_of_order = 0;
  while (taken < kProducers * kEach) {
    Item it;
    if (!ring.TryPop([&](Item& slot) { it = slot; })) {
      std::this_thread::yield();
      continue;
    }
    ASSERT_GE(it.producer, 0);
    ASSERT_LT(it.producer, kProducers);
    out_of_order += it.seq != next[it.producer];
    next[it.producer] = it.seq + 1;
    ++taken;
  }
  for (auto& t : producers) t.join();
  EXPECT_EQ(out_of_order, 0);
  for (int p = 0; p < kProducers; ++p) EXPECT_EQ(next[p], kEach);
  EXPECT_FALSE(ring.TryPop([](Item&) {}));
}
