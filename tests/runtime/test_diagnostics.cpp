// Diagnostics: what a component refused and why reaches /diagnostics as ROS 2's
// DiagnosticArray once a period (never once per refusal), counted exactly from several
// threads, without allocating once a key is known, and readable by `footfall topic echo`
// in another process.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "child_process.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/periodic_loop.hpp"

// Allocations made by the thread that asked for counting (this binary only). g++ 12 sees
// the replaced new and delete inlined into one function and warns that free() meets a
// pointer from operator new: here both are malloc and free, so the warning is wrong.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
thread_local bool t_counting = false;
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

// The whole family is replaced, so every delete meets memory of the same allocator:
// with only new(size_t) replaced, AddressSanitizer's own new[] and nothrow new handed
// memory to this free() and it stopped the test (alloc-dealloc-mismatch), the asan preset
// found it.
namespace {
void* Allocate(std::size_t n) {
  if (t_counting) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* AllocateAligned(std::size_t n, std::align_val_t a) {
  if (t_counting) g_allocations.fetch_add(1);
  const std::size_t align = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align)) return p;
  throw std::bad_alloc();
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
namespace ft = footfall::test;
using diagnostic_msgs::msg::DiagnosticArray;
using diagnostic_msgs::msg::DiagnosticStatus;

namespace {

fr::ContextOptions LockStep() {
  fr::ContextOptions o;
  o.enable_dds = false;
  o.executor_threads = 0;
  o.clock = fr::ClockType::kSimulated;
  o.follow_clock_topic = false;
  return o;
}

// The value of `key` in `s`, or "<missing>".
std::string Value(const DiagnosticStatus& s, const std::string& key) {
  for (const auto& kv : s.values())
    if (kv.key() == key) return kv.value();
  return "<missing>";
}

class DiagnosticsTest : public ::testing::Test {
 protected:
  DiagnosticsTest() : ctx_(LockStep()) {
    fr::ComponentOptions o;
    o.context = &ctx_;
    o.name = "reporter";
    reporter_ = std::make_unique<fr::Component>(o);
    o.name = "probe";
    probe_ = std::make_unique<fr::Component>(o);
    sub_ = probe_->create_subscription<DiagnosticArray>(
        "/diagnostics", fr::Diagnostics::Qos(), [this](const std::shared_ptr<const DiagnosticArray>& m) { got_.push_back(m); });
    reporter_->diagnostics();  // its timer starts now, at t = 0
    ctx_.Start();
  }
  ~DiagnosticsTest() override {
    reporter_.reset();
    sub_.reset();
    probe_.reset();
  }

  void AdvanceTo(double t) {
    ctx_.sim_clock()->Advance(fr::Time::FromSeconds(t));
    ctx_.executor().RunUntilIdle();
  }
  fr::Diagnostics& diag() { return reporter_->diagnostics(); }

  fr::Context ctx_;
  std::unique_ptr<fr::Component> reporter_, probe_;
  std::shared_ptr<fr::Subscription<DiagnosticArray>> sub_;
  std::vector<std::shared_ptr<const DiagnosticArray>> got_;
};

TEST_F(DiagnosticsTest, CountersAndReasonsAppearOnDiagnostics) {
  AdvanceTo(0.25);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(diag().Reject("image", "encoding 'rgb8' (32FC1 or 16UC1 expected)"), i + 1u);
  AdvanceTo(0.5);
  diag().Reject("vio_pose", "VIO pose in frame 'map' refused ('vio_odom' expected)");
  diag().Count("frames", 5);
  diag().Count("frames");
  AdvanceTo(1.0);
  ASSERT_EQ(got_.size(), 1u);
  const DiagnosticArray& a = *got_.back();
  EXPECT_EQ(a.header().stamp().sec(), 1);
  EXPECT_EQ(a.header().stamp().nanosec(), 0u);
  ASSERT_EQ(a.status().size(), 1u);
  const DiagnosticStatus& s = a.status()[0];
  EXPECT_EQ(s.name(), "reporter");
  EXPECT_EQ(s.level(), diagnostic_msgs::msg::dds_::DiagnosticStatus_Constants::WARN);
  EXPECT_EQ(s.message(), "4 rejected since the last status; last: vio_pose: VIO pose in frame 'map' refused ('vio_odom' expected)");
  EXPECT_EQ(Value(s, "rejected.image"), "3");
  EXPECT_EQ(Value(s, "rejected.image.last_reason"), "encoding 'rgb8' (32FC1 or 16UC1 expected)");
  EXPECT_EQ(Value(s, "rejected.image.last_time_s"), "0.250");
  EXPECT_EQ(Value(s, "rejected.vio_pose"), "1");
  EXPECT_EQ(Value(s, "rejected.vio_pose.last_time_s"), "0.500");
  EXPECT_EQ(Value(s, "frames"), "6");
  EXPECT_EQ(diag().rejected("image"), 3u);
  EXPECT_EQ(diag().counter("frames"), 6u);
  EXPECT_EQ(diag().rejected("frames"), 0u) << "a counter is not a rejection";
  EXPECT_EQ(diag().last_reason("nothing"), "");
}

TEST_F(DiagnosticsTest, LevelIsOkWithoutNewRejectionsAndErrorWhileTheComponentSaysSo) {
  AdvanceTo(1.0);
  ASSERT_EQ(got_.size(), 1u);
  EXPECT_EQ(got_.back()->status()[0].level(), fr::Diagnostics::kOk);
  EXPECT_EQ(got_.back()->status()[0].message(), "OK");
  EXPECT_TRUE(got_.back()->status()[0].values().empty());
  diag().Reject("image", "stale");
  AdvanceTo(2.0);
  EXPECT_EQ(got_.back()->status()[0].level(), fr::Diagnostics::kWarn);
  AdvanceTo(3.0);  // nothing new: OK again, the totals stay
  EXPECT_EQ(got_.back()->status()[0].level(), fr::Diagnostics::kOk);
  EXPECT_EQ(Value(got_.back()->status()[0], "rejected.image"), "1");
  diag().SetError("no CameraInfo for 5 s");
  AdvanceTo(4.0);
  EXPECT_EQ(got_.back()->status()[0].level(), fr::Diagnostics::kError);
  EXPECT_EQ(got_.back()->status()[0].message(), "no CameraInfo for 5 s");
  diag().ClearError();
  AdvanceTo(5.0);
  EXPECT_EQ(got_.back()->status()[0].level(), fr::Diagnostics::kOk);
}

// One status a period however many refusals: /diagnostics is never a per-refusal stream.
TEST_F(DiagnosticsTest, PublishesOncePerPeriodHoweverManyRejections) {
  for (int k = 1; k <= 350; ++k) {
    for (int i = 0; i < 100; ++i) diag().Reject("image", "bad");
    AdvanceTo(0.01 * k);
  }
  ASSERT_EQ(got_.size(), 3u);  // at 1, 2 and 3 s of simulated time
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(got_[static_cast<std::size_t>(i)]->header().stamp().sec(), i + 1);
    EXPECT_EQ(got_[static_cast<std::size_t>(i)]->status()[0].message().rfind("10000 rejected", 0), 0u)
        << got_[static_cast<std::size_t>(i)]->status()[0].message();
  }
  EXPECT_EQ(Value(got_.back()->status()[0], "rejected.image"), "30000");
}

TEST_F(DiagnosticsTest, TwoThreadsRejectingAreCountedExactly) {
  constexpr int kN = 100000;
  std::atomic<bool> go{false};
  auto work = [&](const char* own) {
    while (!go) {
    }
    for (int i = 0; i < kN; ++i) {
      reporter_->diagnostics().Reject("shared", own);
      reporter_->diagnostics().Reject(own, "mine");
      if (i % 1000 == 0) reporter_->diagnostics().Count("ticks");
    }
  };
  std::thread a(work, "a"), b(work, "b");
  go = true;
  // The status is taken meanwhile, as the timer would.
  std::uint64_t seen = 0;
  for (int i = 0; i < 50; ++i) {
    const DiagnosticStatus s = diag().TakeStatus();
    const std::string v = Value(s, "rejected.shared");
    if (v != "<missing>") seen = std::max<std::uint64_t>(seen, std::stoull(v));
  }
  a.join();
  b.join();
  EXPECT_EQ(diag().rejected("shared"), 2u * kN);
  EXPECT_EQ(diag().rejected("a"), static_cast<std::uint64_t>(kN));
  EXPECT_EQ(diag().rejected("b"), static_cast<std::uint64_t>(kN));
  EXPECT_EQ(diag().counter("ticks"), 2u * (kN / 1000));
  const std::string last = diag().last_reason("shared");
  EXPECT_TRUE(last == "a" || last == "b") << last;
  EXPECT_LE(seen, 2u * kN);
  const DiagnosticStatus s = diag().TakeStatus();
  EXPECT_EQ(Value(s, "rejected.shared"), std::to_string(2 * kN));
}

// The robot's tick sets and clears the controller's error (planner lost, planner back)
// without waiting for the status timer's lock: a real-time caller that finds it taken
// leaves the state for the next caller. Whatever interleaving, the newest state wins.
TEST_F(DiagnosticsTest, ErrorStateFromARealtimeLoopNeverWaitsAndTheNewestWins) {
  fr::WallClock clock;
  fr::RealtimeOptions rt;
  rt.sched_fifo = true;  // granted or not, the loop keeps the real-time rules
  constexpr int kTicks = 2000;
  std::atomic<int> n{0};
  fr::PeriodicLoop loop(
      "rt_diag", 100'000,
      [&](const fr::TickInfo&) {
        const int k = n.load();
        if (k >= kTicks) return;
        if (k == kTicks - 1)
          diag().SetError("planner lost: the newest state");
        else if (k % 2 == 0)
          diag().SetError("planner lost at tick " + std::to_string(k));
        else
          diag().ClearError();
        n.store(k + 1);
      },
      &clock, rt);
  loop.Start();
  int taken = 0;
  while (n.load() < kTicks) {  // the status is taken meanwhile, as the timer would
    diag().TakeStatus();
    ++taken;
  }
  loop.Stop();
  const DiagnosticStatus s = diag().TakeStatus();
  EXPECT_EQ(s.level(), fr::Diagnostics::kError);
  EXPECT_EQ(s.message(), "planner lost: the newest state") << "after " << taken << " statuses taken meanwhile";
  diag().ClearError();
  EXPECT_EQ(diag().TakeStatus().level(), fr::Diagnostics::kOk) << "a normal thread's call is newer than any deferred one";
}

TEST_F(DiagnosticsTest, RejectDoesNotAllocateOnceItsKeyIsKnown) {
  const std::string long_reason(1000, 'x');
  diag().Reject("image", "first use: this may allocate");
  diag().Count("frames");
  g_allocations = 0;
  t_counting = true;
  for (int i = 0; i < 1000; ++i) {
    diag().Reject("image", std::string_view(long_reason).substr(0, static_cast<std::size_t>(i)));
    diag().Count("frames");
  }
  t_counting = false;
  EXPECT_EQ(g_allocations.load(), 0u);
  // The count sees allocations: a new key costs some.
  t_counting = true;
  diag().Reject("a key not seen before", "reason");
  t_counting = false;
  EXPECT_GT(g_allocations.load(), 0u);
  // Long reasons are cut, not grown into.
  EXPECT_EQ(diag().last_reason("image").size(), fr::Diagnostics::kMaxReasonChars);
}

TEST_F(DiagnosticsTest, TheTopicFollowsTheComponentsRemapping) {
  fr::ComponentOptions o;
  o.context = &ctx_;
  o.name = "remapped";
  o.remappings["/diagnostics"] = "/vision/diagnostics";
  fr::Component c(o);
  std::vector<std::shared_ptr<const DiagnosticArray>> got;
  auto sub = probe_->create_subscription<DiagnosticArray>(
      "/vision/diagnostics", fr::Diagnostics::Qos(), [&](const std::shared_ptr<const DiagnosticArray>& m) { got.push_back(m); });
  c.diagnostics().Reject("x", "y");
  AdvanceTo(1.0);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]->status()[0].name(), "remapped");
  for (const auto& m : got_) EXPECT_NE(m->status()[0].name(), "remapped");
}

// A ROS user's view: another process decodes /diagnostics with the IDL alone.
TEST(DiagnosticsProcesses, TopicEchoDecodesDiagnosticsFromAnotherProcess) {
  fr::ContextOptions o;
  o.dds.domain_id = 41;
  fr::Context ctx(o);
  fr::ComponentOptions co;
  co.context = &ctx;
  co.name = "terrain_mapper";
  fr::Component c(co);
  c.diagnostics().Reject("image", "frame_id 'map' ('camera_depth_optical' expected)");
  c.diagnostics().Reject("image", "frame_id 'map' ('camera_depth_optical' expected)");
  c.diagnostics().Count("maps", 7);
  ctx.Start();
  const std::string dir = ft::TempDir("diag_echo");
  ft::ChildProcess echo({FOOTFALL_BINARY_DIR "/bin/footfall", "topic", "echo", "/diagnostics", "--domain", "41", "--count",
                         "1", "--wait", "20", "--timeout", "20"},
                        dir + "/echo.log");
  // Keep rejecting so every status the echo can see is a WARN with these values.
  bool done = false;
  for (int i = 0; i < 450 && !done; ++i) {
    c.diagnostics().Reject("image", "frame_id 'map' ('camera_depth_optical' expected)");
    done = echo.Wait(0.1);
  }
  ASSERT_TRUE(done || echo.Wait(5)) << echo.Output();
  EXPECT_EQ(echo.exit_code(), 0) << echo.Output();
  const std::string out = echo.Output();
  EXPECT_NE(out.find("status:\n- level: 1\n  name: 'terrain_mapper'\n"), std::string::npos) << out;
  EXPECT_NE(out.find("- key: 'rejected.image.last_reason'\n    value: 'frame_id ''map'' (''camera_depth_optical'' expected)'"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("- key: 'maps'\n    value: '7'"), std::string::npos) << out;
  ctx.Stop();
}

}  // namespace
