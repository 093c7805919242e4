// The real-time paths allocate nothing: this binary replaces the global operator new with
// one that counts, and each test counts the allocations of a loop after a warm-up.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fixtures/in_process.hpp"
#include "footfall/runtime/component.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* Allocate(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* AllocateAligned(std::size_t n, std::align_val_t a) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}

/// Heap allocations (any thread) while `fn` runs.
template <class Fn>
long CountAllocations(Fn&& fn) {
  g_allocations = 0;
  g_counting = true;
  fn();
  g_counting = false;
  return g_allocations.load();
}
}  // namespace

void* operator new(std::size_t n) { return Allocate(n); }
void* operator new[](std::size_t n) { return Allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) { return AllocateAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return AllocateAligned(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace fr = footfall::runtime;
using footfall::test::Named;
using footfall::msg::RobotState;


// ThreadSanitizer brings its own allocator and its operator new wins over this file's, so
// nothing here can count: the release and asan builds run these tests.
#if defined(__SANITIZE_THREAD__)
#define SKIP_UNDER_TSAN() GTEST_SKIP() << "ThreadSanitizer replaces operator new: counted in the release and asan builds"
#else
#define SKIP_UNDER_TSAN() (void)0
#endif

TEST(Allocations, TheCounterSeesAnAllocation) {
  SKIP_UNDER_TSAN();
  // The counter itself works (else every zero below would mean nothing).
  EXPECT_GE(CountAllocations([] { delete new int(3); }), 1);
}

TEST(Allocations, InlineDeliveryWithMessageInfoAllocatesNothing) {
  SKIP_UNDER_TSAN();
  fr::ContextOptions o;
  o.enable_dds = false;
  o.executor_threads = 0;
  fr::Context ctx(o);
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<RobotState>("/robot/state", fr::QosProfile::BestEffort().IntraProcessOnly(), 4);
  std::uint64_t ticks = 0;
  std::int64_t stamp = 0;
  auto with_info = c.create_subscription<RobotState>(
      "/robot/state", fr::QosProfile::BestEffort(),
      [&](const std::shared_ptr<const RobotState>& m, const fr::MessageInfo& i) {
        ticks += m->tick();
        stamp = i.source_timestamp_ns;
      },
      {fr::Delivery::kInline});
  auto plain = c.create_subscription<RobotState>(
      "/robot/state", fr::QosProfile::BestEffort(), [&](const std::shared_ptr<const RobotState>& m) { ticks += m->tick(); },
      {fr::Delivery::kInline});
  auto publish = [&](int n) {
    for (int i = 0; i < n; ++i) {
      auto m = pub->Borrow();
      m->tick(1);
      pub->Publish(std::move(m));
    }
  };
  publish(100);  // warm-up
  EXPECT_EQ(CountAllocations([&] { publish(1000); }), 0);
  EXPECT_EQ(ticks, 2u * 1100u);
  EXPECT_GT(stamp, 0);
}

TEST(Allocations, SimulatedTickWithObserversTimersAndLoopsAllocatesNothing) {
  SKIP_UNDER_TSAN();
  fr::ContextOptions o;
  o.enable_dds = false;
  o.clock = fr::ClockType::kSimulated;
  o.executor_threads = 0;
  fr::Context ctx(o);
  fr::Component c(Named(&ctx, "c"));
  int timer_a = 0, timer_b = 0, ticks = 0, observed = 0;
  auto ta = c.create_timer(0.001, [&] { ++timer_a; });
  auto tb = c.create_timer(0.004, [&] { ++timer_b; });
  c.create_loop("control", 0.002, [&](const fr::TickInfo&) { ++ticks; });
  const int id = ctx.sim_clock()->AddObserver([&](fr::Time) { ++observed; });
  ctx.Start();
  c.OnStart();
  std::int64_t t = 0;
  auto run = [&](int n) {
    for (int i = 0; i < n; ++i) {
      t += 1'000'000;  // 1 ms per Advance
      ctx.sim_clock()->Advance(fr::Time{t});
      ctx.executor().RunUntilIdle();
    }
  };
  run(1000);  // warm-up: the queues grow to their working size
  EXPECT_EQ(CountAllocations([&] { run(1000); }), 0);
  EXPECT_EQ(timer_a, 2000);
  EXPECT_EQ(timer_b, 500);
  EXPECT_EQ(ticks, 1000);
  EXPECT_EQ(observed, 2000);
  ctx.sim_clock()->RemoveObserver(id);
  c.OnStop();
  ctx.Stop();
}

TEST(Allocations, QueuedInProcessDeliveryAllocatesNothingAfterWarmUp) {
  SKIP_UNDER_TSAN();
  fr::ContextOptions o;
  o.enable_dds = false;
  o.executor_threads = 0;
  fr::Context ctx(o);
  fr::Component c(Named(&ctx, "c"));
  auto pub = c.create_publisher<RobotState>("/robot/state", fr::QosProfile::BestEffort(8).IntraProcessOnly(), 16);
  std::uint64_t sum = 0;
  auto sub = c.create_subscription<RobotState>("/robot/state", fr::QosProfile::BestEffort(8),
                                               [&](const std::shared_ptr<const RobotState>& m) { sum += m->tick(); });
  auto run = [&](int n) {
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        auto m = pub->Borrow();
        m->tick(1);
        pub->Publish(std::move(m));
      }
      ctx.executor().RunUntilIdle();
    }
  };
  run(100);
  EXPECT_EQ(CountAllocations([&] { run(1000); }), 0);
  EXPECT_EQ(sum, 3u * 1100u);
}
