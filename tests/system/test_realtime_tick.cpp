// The free-running robot's real-time tick (the SCHED_FIFO thread "robot.physics", which
// steps MuJoCo, runs the walking controller inline and publishes state, clock, world
// state, requests and status) takes no blocking lock and allocates nothing, in the
// default graph as `footfall run` runs it, walking a flat course.
//
// How: this executable defines pthread_mutex_lock and the global operator new, so every
// std::mutex::lock and every `new` of the process (libstdc++'s atomic shared_ptr mutex
// pool included) comes here first; while armed, a call on the physics thread is counted
// and its stack kept. pthread_mutex_trylock is not counted: a real-time thread may try a
// lock and go on (the controller's mailbox, Diagnostics' deferral).
#include <dlfcn.h>
#include <execinfo.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <thread>

#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"
#include "footfall_msgs/types.hpp"

namespace {

std::atomic<bool> g_armed{false};
std::atomic<std::uint64_t> g_locks{0}, g_allocs{0};

// The first few offending stacks, for the failure message (fixed storage: the hooks must
// not allocate).
constexpr int kKeep = 4, kDepth = 24;
struct Stack {
  void* frames[kDepth];
  int depth = 0;
  const char* kind = "";
};
Stack g_stacks[kKeep];
std::atomic<int> g_kept{0};

bool OnPhysicsThread() {
  char name[16] = {};
  prctl(PR_GET_NAME, name, 0, 0, 0);
  return std::strncmp(name, "robot.physics", 13) == 0;
}

void Note(std::atomic<std::uint64_t>* counter, const char* kind) {
  if (!g_armed.load(std::memory_order_relaxed) || !OnPhysicsThread()) return;
  counter->fetch_add(1, std::memory_order_relaxed);
  const int k = g_kept.fetch_add(1, std::memory_order_relaxed);
  if (k >= kKeep) return;
  g_stacks[k].kind = kind;
  g_stacks[k].depth = backtrace(g_stacks[k].frames, kDepth);
}

using LockFn = int (*)(pthread_mutex_t*);
LockFn RealLock() {
  static LockFn real = reinterpret_cast<LockFn>(dlsym(RTLD_NEXT, "pthread_mutex_lock"));
  return real;
}

// Resolved before any thread starts, and backtrace() warmed up (its first call loads
// libgcc_s, which allocates).
struct Init {
  Init() {
    RealLock();
    void* f[2];
    backtrace(f, 2);
  }
} g_init;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

extern "C" int pthread_mutex_lock(pthread_mutex_t* m) {
  Note(&g_locks, "pthread_mutex_lock");
  return RealLock()(m);
}

void* operator new(std::size_t n) {
  Note(&g_allocs, "operator new");
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
// Our operator new is malloc: free is its match (the compiler cannot see that).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace fr = footfall::runtime;

namespace {

// The controller's newest status, by queued delivery (the sender thread's, never the tick's).
class StatusWatcher : public fr::Component {
 public:
  explicit StatusWatcher(const fr::ComponentOptions& o) : Component(o) {
    sub_ = create_subscription<footfall::msg::ControllerStatus>(
        "/controller/status", fr::QosProfile::Reliable(1), [this](const std::shared_ptr<const footfall::msg::ControllerStatus>& s) {
          steps_.store(s->step_index());
          accepted_.store(s->plans_accepted());
        });
  }
  std::atomic<std::uint32_t> steps_{0}, accepted_{0};

 private:
  std::shared_ptr<fr::Subscription<footfall::msg::ControllerStatus>> sub_;
};

}  // namespace

TEST(RealtimeTick, FreeRunningPhysicsTickTakesNoLockAndAllocatesNothing) {
  // The default graph, free-running, on a domain of its own, walking the flat course (whose
  // floor is ground to step on).
  std::string text = ReadFile(FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml");
  const std::string from = "domain_id: 0";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "domain_id: 96");
  const fr::LaunchConfig config =
      fr::ParseLaunchConfig(text, FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml", {{"scenario", "flat.yaml"}, {"floor_policy", "steppable"}});
  fr::Graph graph(config);
  fr::SimClock* sim = graph.context().sim_clock();
  ASSERT_NE(sim, nullptr);
  fr::ComponentOptions wo;
  wo.context = &graph.context();
  wo.name = "status_watcher";
  StatusWatcher watcher(wo);
  graph.Start();
  // Warm-up: pools, queues and first-use keys settle; walking starts.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const double t0 = sim->Now().seconds();
  const std::uint32_t steps0 = watcher.steps_.load(), accepted0 = watcher.accepted_.load();
  g_armed.store(true);
  std::this_thread::sleep_for(std::chrono::seconds(4));
  g_armed.store(false);
  const double t1 = sim->Now().seconds();
  const std::uint32_t steps1 = watcher.steps_.load(), accepted1 = watcher.accepted_.load();
  graph.Stop();

  // The tick ran (about 2000 periods of 2 ms) on the physics thread, walking: steps taken
  // and plans accepted inside the window (requests, plans, status all on the hot path).
  ASSERT_GT(t1 - t0, 2.0) << "the free-running robot did not advance simulated time";
  EXPECT_GE(steps1, steps0 + 3) << "the robot did not walk in the window";
  EXPECT_GE(accepted1, accepted0 + 2) << "no plans were accepted in the window";
  std::string stacks;
  for (int k = 0; k < std::min(g_kept.load(), kKeep); ++k) {
    char** names = backtrace_symbols(g_stacks[k].frames, g_stacks[k].depth);
    stacks += std::string(g_stacks[k].kind) + " on the physics thread at:\n";
    for (int i = 0; i < g_stacks[k].depth && names; ++i) stacks += std::string("  ") + names[i] + "\n";
    std::free(names);
  }
  EXPECT_EQ(g_locks.load(), 0u) << "blocking locks on the real-time tick over " << (t1 - t0) << " s:\n" << stacks;
  EXPECT_EQ(g_allocs.load(), 0u) << "allocations on the real-time tick over " << (t1 - t0) << " s:\n" << stacks;
}
