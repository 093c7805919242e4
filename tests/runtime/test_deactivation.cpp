// Stopping a subscription is exact: after the Subscription is gone (Deactivate returned)
// no callback runs in another thread or starts; from inside its own callback it returns
// at once; a late joiner gets a latched sample once even while it is being republished.
//
// This binary counts sched_yield() calls per thread (it defines sched_yield, which the
// executable's symbol makes the one libstdc++'s std::this_thread::yield calls), so a
// test can tell "returned at once" from "spun and then gave up" without a clock.
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <future>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include "fixtures/in_process.hpp"
#include "footfall/runtime/component.hpp"

namespace {
thread_local long t_yields = 0;
}  // namespace

extern "C" int sched_yield() noexcept {
  ++t_yields;
  return static_cast<int>(syscall(SYS_sched_yield));
}

namespace fr = footfall::runtime;
using footfall::test::InProcess;
using footfall::test::Named;
using footfall::msg::FootstepPlan;

namespace {

std::shared_ptr<const FootstepPlan> Plan(std::uint32_t seq) {
  auto p = std::make_shared<FootstepPlan>();
  p->request_seq(seq);
  return p;
}

/// Runs `fn` on another thread; false if it has not returned within `seconds` (a
/// deadlock), in which case the thread is left behind and the test fails.
bool ReturnsWithin(double seconds, std::function<void()> fn) {
  auto done = std::make_shared<std::promise<void>>();
  auto f = done->get_future();
  std::thread([fn = std::move(fn), done] {
    fn();
    done->set_value();
  }).detach();
  return f.wait_for(std::chrono::duration<double>(seconds)) == std::future_status::ready;
}

}  // namespace

TEST(Deactivation, NoCallbackSeesAFlagSetAfterTheSubscriptionIsGone) {
  std::mt19937 rng(20261215);
  fr::Context ctx(InProcess(2));
  fr::Component pub_owner(Named(&ctx, "pub"));
  auto pub = pub_owner.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable(1000));
  ctx.Start();
  int violations = 0, iterations_with_calls = 0;
  for (int it = 0; it < 150; ++it) {
    const int publishers = 2 + static_cast<int>(rng() % 3);
    const fr::Delivery delivery = rng() % 2 ? fr::Delivery::kInline : fr::Delivery::kQueued;
    const int work_us = static_cast<int>(rng() % 50);
    fr::Component c(Named(&ctx, "sub" + std::to_string(it)));
    std::atomic<bool> gone{false}, stop{false};
    std::atomic<int> seen_after{0}, calls{0};
    auto sub = c.create_subscription<FootstepPlan>(
        "/plans", fr::QosProfile::Reliable(1000),
        [&](const std::shared_ptr<const FootstepPlan>&) {
          calls++;
          const auto end = std::chrono::steady_clock::now() + std::chrono::microseconds(work_us);
          while (std::chrono::steady_clock::now() < end) {
          }
          if (gone.load()) seen_after++;
        },
        {delivery});
    std::vector<std::thread> threads;
    for (int k = 0; k < publishers; ++k)
      threads.emplace_back([&] {
        std::uint32_t seq = 0;
        while (!stop.load()) pub->Publish(Plan(seq++));
      });
    while (calls.load() < 3) std::this_thread::yield();
    sub.reset();  // ~Subscription: Remove + Deactivate
    gone = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // publishing goes on
    stop = true;
    for (auto& t : threads) t.join();
    ctx.executor().RunUntilIdle();
    violations += seen_after.load();
    iterations_with_calls += calls.load() > 0;
  }
  EXPECT_EQ(violations, 0);
  EXPECT_EQ(iterations_with_calls, 150);
  ctx.Stop();
}

TEST(Deactivation, WaitsForALongCallbackInAnotherThread) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  std::atomic<bool> inside{false}, gone{false}, seen_after{false};
  auto sub = c.create_subscription<FootstepPlan>(
      "/plans", fr::QosProfile::Reliable(),
      [&](const std::shared_ptr<const FootstepPlan>&) {
        inside = true;
        std::this_thread::sleep_for(std::chrono::seconds(3));  // far longer than any spin limit
        if (gone.load()) seen_after = true;
      },
      {fr::Delivery::kInline});
  std::thread publisher([&] { pub->Publish(Plan(1)); });
  while (!inside.load()) std::this_thread::yield();
  sub.reset();
  gone = true;
  publisher.join();
  EXPECT_FALSE(seen_after.load()) << "the callback was still running after the subscription was destroyed";
}

TEST(Deactivation, FromItsOwnInlineCallbackReturnsAtOnce) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  std::shared_ptr<fr::Subscription<FootstepPlan>> sub;
  int calls = 0;
  long yields = -1;
  sub = c.create_subscription<FootstepPlan>(
      "/plans", fr::QosProfile::Reliable(),
      [&](const std::shared_ptr<const FootstepPlan>&) {
        ++calls;
        const long before = t_yields;
        sub.reset();  // the subscription destroys itself from its own callback
        yields = t_yields - before;
      },
      {fr::Delivery::kInline});
  ASSERT_TRUE(ReturnsWithin(30, [&] {
    pub->Publish(Plan(1));
    pub->Publish(Plan(2));
  })) << "deadlock";
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(yields, 0) << "Deactivate waited for its own callback";
  EXPECT_EQ(pub->local_subscriptions(), 0u);
}

TEST(Deactivation, FromItsOwnQueuedCallbackReturnsAtOnce) {
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/plans", fr::QosProfile::Reliable());
  std::shared_ptr<fr::Subscription<FootstepPlan>> sub;
  int calls = 0;
  long yields = -1;
  sub = c.create_subscription<FootstepPlan>("/plans", fr::QosProfile::Reliable(),
                                            [&](const std::shared_ptr<const FootstepPlan>&) {
                                              ++calls;
                                              const long before = t_yields;
                                              sub.reset();
                                              yields = t_yields - before;
                                            });
  pub->Publish(Plan(1));
  pub->Publish(Plan(2));  // queued behind the first: must not run after the reset
  ASSERT_TRUE(ReturnsWithin(30, [&] { ctx.executor().RunUntilIdle(); })) << "deadlock";
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(yields, 0) << "Deactivate waited for its own callback";
}

TEST(Deactivation, LateJoinerGetsTheLatchedSampleExactlyOnceUnderConcurrentPublish) {
  std::mt19937 rng(7);
  fr::Context ctx(InProcess(0));
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<FootstepPlan>("/latched", fr::QosProfile::Latched());
  pub->Publish(Plan(0));
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    // Yields between samples: a publisher that never yields starves the joiner on a loaded
    // 2-core machine (this test took 300 s under CI-like load, 78 s alone with it).
    for (std::uint32_t seq = 1; !stop.load(); ++seq) {
      pub->Publish(Plan(seq));
      std::this_thread::yield();
    }
  });
  int duplicates = 0, empty = 0, out_of_order = 0;
  for (int it = 0; it < 400; ++it) {
    const bool inline_delivery = rng() % 2 == 0;
    std::mutex mutex;
    std::vector<std::uint32_t> got;
    auto sub = c.create_subscription<FootstepPlan>(
        "/latched", fr::QosProfile::Latched(),
        [&](const std::shared_ptr<const FootstepPlan>& p) {
          std::lock_guard<std::mutex> lock(mutex);
          got.push_back(p->request_seq());
        },
        {inline_delivery ? fr::Delivery::kInline : fr::Delivery::kQueued});
    for (int spin = static_cast<int>(rng() % 20); spin > 0; --spin) std::this_thread::yield();
    ctx.executor().RunUntilIdle(100);
    sub.reset();
    std::lock_guard<std::mutex> lock(mutex);
    if (got.empty()) ++empty;
    std::map<std::uint32_t, int> count;
    for (auto s : got) duplicates += ++count[s] == 2;
    // Queued: the latched sample comes first or not at all, never an older one after a
    // newer. (Inline callbacks from two threads, the joiner's and the publisher's, may
    // interleave as any two publishing threads' do.)
    if (!inline_delivery)
      for (std::size_t k = 1; k < got.size(); ++k) out_of_order += got[k - 1] >= got[k];
  }
  stop = true;
  publisher.join();
  EXPECT_EQ(duplicates, 0);
  EXPECT_EQ(out_of_order, 0);
  EXPECT_EQ(empty, 0) << "a late joiner got no sample at all";
}
