// Executors, timers and clocks: strands serialise a component's callbacks, the manual
// executor runs FIFO, simulated time drives timers and periodic loops deterministically.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "footfall/runtime/component.hpp"

namespace fr = footfall::runtime;

TEST(Executor, StrandNeverRunsTwoTasksAtOnce) {
  fr::CallbackExecutor ex(2);
  auto strand = ex.CreateStrand("s");
  std::atomic<int> inside{0}, overlap{0}, done{0};
  ex.Start();
  for (int i = 0; i < 2000; ++i)
    strand->Post([&] {
      if (inside.fetch_add(1) != 0) overlap++;
      inside.fetch_sub(1);
      done++;
    });
  for (int i = 0; i < 5000 && done < 2000; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ex.Stop();
  EXPECT_EQ(done.load(), 2000);
  EXPECT_EQ(overlap.load(), 0);
}

TEST(Executor, ManualModeRunsFifoAcrossStrands) {
  fr::CallbackExecutor ex(0);
  auto a = ex.CreateStrand("a"), b = ex.CreateStrand("b");
  std::vector<int> order;
  a->Post([&] { order.push_back(1); });
  b->Post([&] { order.push_back(2); });
  a->Post([&] { order.push_back(3); b->Post([&] { order.push_back(5); }); });
  b->Post([&] { order.push_back(4); });
  EXPECT_EQ(ex.RunUntilIdle(), 5u);
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 4, 5}));
}

TEST(Executor, ThrowingCallbackIsCountedAndTheStrandGoesOn) {
  fr::CallbackExecutor ex(0);
  auto s = ex.CreateStrand("s");
  bool after = false;
  s->Post([] { throw std::runtime_error("boom"); });
  s->Post([&] { after = true; });
  ex.RunUntilIdle();
  EXPECT_TRUE(after);
  EXPECT_EQ(s->failures(), 1u);
}

TEST(SimClock, NeverGoesBackwards) {
  fr::SimClock c;
  EXPECT_TRUE(c.Advance(fr::Time{100}));
  EXPECT_FALSE(c.Advance(fr::Time{50}));
  EXPECT_EQ(c.Now().ns, 100);
}

TEST(Timers, SimulatedTimerFiresOncePerPeriodOfSimulatedTime) {
  fr::ContextOptions o;
  o.enable_dds = false;
  o.clock = fr::ClockType::kSimulated;
  o.executor_threads = 0;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "c";
  fr::Component c(co);
  int fired = 0;
  auto t = c.create_timer(0.01, [&] { ++fired; });
  ctx.Start();
  for (int ms = 1; ms <= 1000; ++ms) {
    ctx.sim_clock()->Advance(fr::Time{ms * 1'000'000LL});
    ctx.executor().RunUntilIdle();
  }
  EXPECT_EQ(fired, 100);
  ctx.Stop();
}

TEST(PeriodicLoop, SimulatedLoopTicksAtEveryBoundaryInOrder) {
  fr::SimClock clock;
  std::vector<std::int64_t> deadlines;
  fr::PeriodicLoop loop("l", 2'000'000, [&](const fr::TickInfo& i) { deadlines.push_back(i.deadline.ns); }, &clock);
  loop.Start();
  clock.Advance(fr::Time{1'000'000});   // before the first deadline
  clock.Advance(fr::Time{7'000'000});   // crosses 2, 4 and 6 ms at once
  loop.Stop();
  EXPECT_EQ(deadlines, (std::vector<std::int64_t>{2'000'000, 4'000'000, 6'000'000}));
  EXPECT_EQ(loop.Stats().ticks, 3u);
  EXPECT_EQ(loop.Stats().deadline_misses, 0u);
}

TEST(PeriodicLoop, WallLoopRunsAndCountsTicks) {
  fr::WallClock clock;
  std::atomic<int> ticks{0};
  fr::PeriodicLoop loop("w", 1'000'000, [&](const fr::TickInfo&) { ticks++; }, &clock);
  loop.Start();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  loop.Stop();
  // Behaviour, not timing: it ran, and stats agree with what the tick saw.
  EXPECT_GT(ticks.load(), 10);
  EXPECT_EQ(loop.Stats().ticks, static_cast<std::uint64_t>(ticks.load()));
}

TEST(PeriodicLoop, BadArgumentsAreRejectedByName) {
  fr::WallClock clock;
  EXPECT_THROW(fr::PeriodicLoop("x", 0, [](const fr::TickInfo&) {}, &clock), std::invalid_argument);
  fr::RealtimeOptions rt;
  rt.priority = 120;
  try {
    fr::PeriodicLoop("x", 1000, [](const fr::TickInfo&) {}, &clock, rt);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("priority must be in [1, 99], got 120"), std::string::npos);
  }
}

TEST(LatencyHistogram, QuantilesFollowTheData) {
  fr::LatencyHistogram h;
  for (int i = 1; i <= 100; ++i) h.Record(i * 1000);  // 1..100 us
  EXPECT_DOUBLE_EQ(h.QuantileUs(0.5), 51.0);  // bin upper edge of 50 us
  EXPECT_DOUBLE_EQ(h.QuantileUs(0.99), 100.0);
  EXPECT_DOUBLE_EQ(h.MaxUs(), 100.0);
}
