// Executors, timers and clocks: strands serialise a component's callbacks, the manual
// executor runs FIFO, simulated time drives timers and periodic loops deterministically.
#include <gtest/gtest.h>

#include <atomic>
#include <future>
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

// A simulator that restarted (another host's, from zero): Reset moves time back, tells
// its reset observers first, then fires what is due at the new time.
TEST(SimClock, ResetGoesBackAndTellsItsObserversFirst) {
  fr::SimClock c;
  std::vector<std::string> calls;
  c.AddResetObserver([&](fr::Time from, fr::Time to) { calls.push_back("reset " + std::to_string(from.ns) + "->" + std::to_string(to.ns)); });
  c.AddObserver([&](fr::Time t) { calls.push_back("advance " + std::to_string(t.ns)); });
  c.Advance(fr::Time{5000});
  c.Reset(fr::Time{10});
  EXPECT_EQ(c.Now().ns, 10);
  EXPECT_EQ(c.resets(), 1u);
  EXPECT_TRUE(c.Advance(fr::Time{20})) << "after the reset the new timeline moves forward";
  EXPECT_EQ(calls, (std::vector<std::string>{"advance 5000", "reset 5000->10", "advance 10", "advance 20"}));
}

// After a reset a timer and a loop fire one period into the new timeline, not after the
// old run's time has passed again (the vision host stood still for the old run's length).
TEST(SimClock, TimersAndLoopsRearmOnAReset) {
  fr::ContextOptions o;
  o.enable_dds = false;
  o.clock = fr::ClockType::kSimulated;
  o.executor_threads = 0;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "c";
  fr::Component c(co);
  int fired = 0, ticks = 0;
  auto t = c.create_timer(0.01, [&] { ++fired; });
  fr::PeriodicLoop loop("l", 10'000'000, [&](const fr::TickInfo&) { ++ticks; }, ctx.sim_clock());
  std::vector<std::pair<std::int64_t, std::int64_t>> resets;
  auto handle = c.on_clock_reset([&](fr::Time from, fr::Time to) { resets.emplace_back(from.ns, to.ns); });
  ctx.Start();
  loop.Start();
  ctx.sim_clock()->Advance(fr::Time{60'000'000'000LL});  // a minute into the old run
  ctx.executor().RunUntilIdle();
  fired = ticks = 0;
  ctx.sim_clock()->Reset(fr::Time{0});
  for (int ms = 1; ms <= 100; ++ms) {
    ctx.sim_clock()->Advance(fr::Time{ms * 1'000'000LL});
    ctx.executor().RunUntilIdle();
  }
  EXPECT_EQ(fired, 10);
  EXPECT_EQ(ticks, 10);
  ASSERT_EQ(resets.size(), 1u) << "on_clock_reset runs once, on the component's strand";
  EXPECT_EQ(resets[0].first, 60'000'000'000LL);
  EXPECT_EQ(resets[0].second, 0);
  // A destroyed handle is never called again.
  handle.reset();
  ctx.sim_clock()->Reset(fr::Time{0});
  ctx.executor().RunUntilIdle();
  EXPECT_EQ(resets.size(), 1u);
  loop.Stop();
  ctx.Stop();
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

namespace {
/// Runs `fn` on another thread; false if it has not returned within `seconds` (a
/// deadlock: the thread is left behind and the test fails).
bool ReturnsWithin(double seconds, std::function<void()> fn) {
  auto done = std::make_shared<std::promise<void>>();
  auto f = done->get_future();
  std::thread([fn = std::move(fn), done] {
    fn();
    done->set_value();
  }).detach();
  return f.wait_for(std::chrono::duration<double>(seconds)) == std::future_status::ready;
}
constexpr auto kLongCall = std::chrono::seconds(2);  // far longer than any spin before giving up
}  // namespace

TEST(StopWaits, RemoveObserverWaitsForTheCallInAnotherThread) {
  fr::SimClock clock;
  std::atomic<bool> inside{false}, removed{false}, seen_after{false};
  const int id = clock.AddObserver([&](fr::Time) {
    inside = true;
    std::this_thread::sleep_for(kLongCall);
    if (removed.load()) seen_after = true;
  });
  std::thread source([&] { clock.Advance(fr::Time{1}); });
  while (!inside.load()) std::this_thread::yield();
  clock.RemoveObserver(id);
  removed = true;
  source.join();
  EXPECT_FALSE(seen_after.load()) << "RemoveObserver returned while the observer ran";
}

TEST(StopWaits, RemoveObserverFromInsideTheObserverReturnsAndStopsIt) {
  fr::SimClock clock;
  int calls = 0, id = -1;
  id = clock.AddObserver([&](fr::Time) {
    ++calls;
    clock.RemoveObserver(id);
  });
  ASSERT_TRUE(ReturnsWithin(30, [&] {
    clock.Advance(fr::Time{1});
    clock.Advance(fr::Time{2});
  })) << "deadlock";
  EXPECT_EQ(calls, 1);
}

TEST(StopWaits, SimulatedLoopStopWaitsForARunningTick) {
  fr::SimClock clock;
  std::atomic<bool> inside{false}, stopped{false}, seen_after{false};
  fr::PeriodicLoop loop("l", 1'000'000,
                        [&](const fr::TickInfo&) {
                          inside = true;
                          std::this_thread::sleep_for(kLongCall);
                          if (stopped.load()) seen_after = true;
                        },
                        &clock);
  loop.Start();
  std::thread source([&] { clock.Advance(fr::Time{1'000'000}); });
  while (!inside.load()) std::this_thread::yield();
  loop.Stop();
  stopped = true;
  source.join();
  EXPECT_FALSE(seen_after.load()) << "Stop returned while a tick ran";
}

TEST(StopWaits, SimulatedLoopStoppedFromItsOwnTickTicksNoMore) {
  fr::SimClock clock;
  int ticks = 0;
  fr::PeriodicLoop* self = nullptr;
  fr::PeriodicLoop loop("l", 1'000'000,
                        [&](const fr::TickInfo&) {
                          ++ticks;
                          self->Stop();
                        },
                        &clock);
  self = &loop;
  loop.Start();
  ASSERT_TRUE(ReturnsWithin(30, [&] { clock.Advance(fr::Time{5'000'000}); })) << "deadlock";
  clock.Advance(fr::Time{9'000'000});
  EXPECT_EQ(ticks, 1);
  EXPECT_FALSE(loop.running());
}

TEST(StopWaits, WallLoopStoppedFromItsOwnTickEndsItsThread) {
  fr::WallClock clock;
  std::atomic<int> ticks{0};
  fr::PeriodicLoop* self = nullptr;
  auto loop = std::make_unique<fr::PeriodicLoop>("w", 1'000'000,
                                                 [&](const fr::TickInfo&) {
                                                   ++ticks;
                                                   self->Stop();  // must not join its own thread
                                                 },
                                                 &clock);
  self = loop.get();
  loop->Start();
  ASSERT_TRUE(ReturnsWithin(30, [&] {
    while (loop->running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    loop.reset();  // joins the finished thread
  })) << "deadlock";
  EXPECT_EQ(ticks.load(), 1);
}

TEST(StopWaits, TimerCancelWaitsForARunningCallback) {
  fr::ContextOptions o;
  o.enable_dds = false;
  o.clock = fr::ClockType::kSimulated;
  o.executor_threads = 2;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "c";
  fr::Component c(co);
  std::atomic<bool> inside{false}, cancelled{false}, seen_after{false};
  auto timer = c.create_timer(0.001, [&] {
    inside = true;
    std::this_thread::sleep_for(kLongCall);
    if (cancelled.load()) seen_after = true;
  });
  ctx.Start();
  ctx.sim_clock()->Advance(fr::Time{1'000'000});
  while (!inside.load()) std::this_thread::yield();
  timer->Cancel();
  cancelled = true;
  timer.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ctx.Stop();
  EXPECT_FALSE(seen_after.load()) << "Cancel returned while the callback ran";
}

TEST(StopWaits, TimerCancelledFromItsOwnCallbackFiresNoMore) {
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
  std::unique_ptr<fr::Timer> timer;
  timer = c.create_timer(0.001, [&] {
    ++fired;
    timer->Cancel();
  });
  ctx.Start();
  ASSERT_TRUE(ReturnsWithin(30, [&] {
    for (int ms = 1; ms <= 5; ++ms) {
      ctx.sim_clock()->Advance(fr::Time{ms * 1'000'000LL});
      ctx.executor().RunUntilIdle();
    }
  })) << "deadlock";
  EXPECT_EQ(fired, 1);
  ctx.Stop();
}
