// Log lines written on a real-time loop (the robot's tick logs "planner lost", "goal
// reached", refused plans) take no blocking lock and allocate nothing on that thread, and
// every line still reaches the log file, in order (realtime_log_relay.hpp).
//
// How: this executable defines pthread_mutex_lock and the global operator new; while armed,
// a call on a thread where OnRealtimeThread() is true is counted. pthread_mutex_trylock is
// not counted (a real-time thread may try a lock and go on).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include "footfall/runtime/clock.hpp"
#include "footfall/runtime/log_output.hpp"
#include "footfall/runtime/logger.hpp"
#include "footfall/runtime/periodic_loop.hpp"

namespace {

std::atomic<bool> g_armed{false};
std::atomic<std::uint64_t> g_locks{0}, g_allocs{0};

void Note(std::atomic<std::uint64_t>* counter) {
  if (g_armed.load(std::memory_order_relaxed) && footfall::runtime::OnRealtimeThread())
    counter->fetch_add(1, std::memory_order_relaxed);
}

using LockFn = int (*)(pthread_mutex_t*);
LockFn RealLock() {
  static LockFn real = reinterpret_cast<LockFn>(dlsym(RTLD_NEXT, "pthread_mutex_lock"));
  return real;
}
struct Init {
  Init() { RealLock(); }
} g_init;

}  // namespace

extern "C" int pthread_mutex_lock(pthread_mutex_t* m) {
  Note(&g_locks);
  return RealLock()(m);
}

void* operator new(std::size_t n) {
  Note(&g_allocs);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace fr = footfall::runtime;

namespace {

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string TempLog(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "_" + std::to_string(getpid()) + ".txt")).string();
}

// Runs `per_tick(tick)` on a wall-clock loop that keeps the real-time rules (sched_fifo
// asked: granted or not, OnRealtimeThread() is true there), `ticks` times.
void RunRealtimeTicks(int ticks, const std::function<void(int)>& per_tick) {
  fr::WallClock clock;
  fr::RealtimeOptions rt;
  rt.sched_fifo = true;
  std::atomic<int> n{0};
  std::atomic<bool> done{false};
  fr::PeriodicLoop loop(
      "rt_log", 1'000'000,
      [&](const fr::TickInfo&) {
        const int k = n.load(std::memory_order_relaxed);
        if (k >= ticks) {
          done.store(true);
          return;
        }
        per_tick(k);
        n.store(k + 1, std::memory_order_relaxed);
      },
      &clock, rt);
  loop.Start();
  while (!done.load()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  loop.Stop();
}

}  // namespace

TEST(RealtimeLog, LinesFromARealtimeLoopTakeNoLockAllocateNothingAndAllArriveInOrder) {
  const std::string path = TempLog("footfall_rt_log");
  fr::SetLogFile(path);
  const fr::Logger log = fr::GetLogger("rt_test");
  // Warm-up outside the window: the loop's first tick (thread start, scheduling) and the
  // logger's first use allocate.
  RunRealtimeTicks(3, [&](int k) { log->info("warm-up {}", k); });
  std::atomic<bool> armed_once{false};
  RunRealtimeTicks(200, [&](int k) {
    if (!armed_once.exchange(true)) g_armed.store(true);
    log->warn("planner lost at {:.2f} s: tick {} of the real-time loop", 0.002 * k, k);
  });
  g_armed.store(false);
  log->flush();  // off the loop: waits for the relay to write what was queued
  fr::SetLogFile("");

  EXPECT_EQ(g_locks.load(), 0u) << "blocking locks taken by log lines on the real-time loop";
#if !defined(__SANITIZE_THREAD__)  // ThreadSanitizer's operator new wins over this file's
  EXPECT_EQ(g_allocs.load(), 0u) << "allocations made by log lines on the real-time loop";
#endif
  std::vector<int> ticks;
  for (const auto& line : ReadLines(path)) {
    const auto at = line.find("tick ");
    if (line.find("[rt_test]") == std::string::npos || at == std::string::npos) continue;
    ticks.push_back(std::stoi(line.substr(at + 5)));
    EXPECT_NE(line.find("[warning]"), std::string::npos) << line;
  }
  ASSERT_EQ(ticks.size(), 200u) << "lines lost between the loop and the log file";
  for (int k = 0; k < 200; ++k) EXPECT_EQ(ticks[k], k) << "out of order";
  std::filesystem::remove(path);
}

TEST(RealtimeLog, AFloodIsCutToTheRingAndTheRelaySaysHowManyItDropped) {
  const std::string path = TempLog("footfall_rt_flood");
  fr::SetLogFile(path);
  const fr::Logger log = fr::GetLogger("rt_flood");
  constexpr int kLines = 5000;  // in one tick: far more than the ring's 256 slots
  const std::string longest(600, 'x');  // over a slot's 400 bytes: cut and marked
  RunRealtimeTicks(1, [&](int) {
    log->warn("long {}", longest);
    for (int i = 0; i < kLines; ++i) log->warn("flood {}", i);
  });
  log->flush();
  fr::SetLogFile("");

  int flood = 0, cut = 0;
  long said_dropped = 0;
  for (const auto& line : ReadLines(path)) {
    if (line.find("[rt_flood]") != std::string::npos && line.find("flood ") != std::string::npos) ++flood;
    if (line.find("long xxx") != std::string::npos) {
      EXPECT_NE(line.find(" [cut]"), std::string::npos) << "a cut line is marked";
      EXPECT_LT(line.size(), 600u);
      ++cut;
    }
    const auto at = line.find(" log line(s) from a real-time thread dropped");
    if (at != std::string::npos) {
      const auto start = line.rfind(' ', at - 1) + 1;
      said_dropped += std::stol(line.substr(start, at - start));
    }
  }
  EXPECT_EQ(cut, 1);
  // Nothing vanishes unsaid: every line was written or counted as dropped, and said so.
  EXPECT_GT(flood, 0);
  EXPECT_EQ(flood + said_dropped, kLines) << flood << " written, " << said_dropped << " said dropped";
  std::filesystem::remove(path);
}

TEST(RealtimeLog, LinesOffTheRealtimeLoopAreWrittenAtOnce) {
  const std::string path = TempLog("footfall_normal_log");
  fr::SetLogFile(path);
  fr::GetLogger("normal_test")->info("written before the call returns");
  // No flush, no relay: a normal thread writes to the outputs itself (flushed per line).
  const auto lines = ReadLines(path);
  fr::SetLogFile("");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("written before the call returns"), std::string::npos);
  std::filesystem::remove(path);
}
