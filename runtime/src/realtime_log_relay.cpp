#include "realtime_log_relay.hpp"

#include <pthread.h>
#include <semaphore.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "footfall/runtime/bounded_mpsc_ring.hpp"
#include "footfall/runtime/periodic_loop.hpp"
#include "log_output.hpp"

namespace footfall::runtime::detail {

namespace {

constexpr const char kCut[] = " [cut]";

// One line as a real-time thread left it: fixed storage, copied in and out.
struct Line {
  spdlog::log_clock::time_point time;
  spdlog::level::level_enum level = spdlog::level::info;
  std::size_t thread_id = 0;
  std::size_t name_size = 0, text_size = 0;
  char name[RealtimeLogRelay::kNameBytes];
  char text[RealtimeLogRelay::kLineBytes];
};

std::size_t CopyCut(spdlog::string_view_t from, char* to, std::size_t room, bool mark) {
  if (from.size() <= room) {
    std::memcpy(to, from.data(), from.size());
    return from.size();
  }
  const std::size_t keep = mark ? room - (sizeof(kCut) - 1) : room;
  std::memcpy(to, from.data(), keep);
  if (mark) std::memcpy(to + keep, kCut, sizeof(kCut) - 1);
  return room;
}

}  // namespace

struct RealtimeLogRelay::State {
  std::vector<spdlog::sink_ptr> outputs;
  BoundedMpscRing<Line, kSlots> ring;
  sem_t items;
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> queued{0}, relayed{0}, dropped{0};
  std::atomic<std::uint64_t> dropped_said{0};  // drops the relay has written a line about
  std::thread thread;
};

RealtimeLogRelay::RealtimeLogRelay(std::vector<spdlog::sink_ptr> outputs) : state_(std::make_unique<State>()) {
  state_->outputs = std::move(outputs);
  sem_init(&state_->items, 0, 0);
  state_->thread = std::thread([this] {
    pthread_setname_np(pthread_self(), "log.relay");
    State& s = *state_;
    for (;;) {
      while (sem_wait(&s.items) != 0 && errno == EINTR) {
      }
      // Read before draining (as DdsSendQueue does): once stop is seen, every line was
      // queued before it, so this drain writes them all.
      const bool stopping = s.stop.load(std::memory_order_acquire);
      while (s.ring.TryPop([&](Line& line) {
        spdlog::details::log_msg msg(line.time, spdlog::source_loc{}, spdlog::string_view_t(line.name, line.name_size),
                                     line.level, spdlog::string_view_t(line.text, line.text_size));
        msg.thread_id = line.thread_id;
        WriteToOutputs(msg);
      }))
        s.relayed.fetch_add(1, std::memory_order_release);
      const std::uint64_t dropped = s.dropped.load(std::memory_order_acquire);
      const std::uint64_t said = s.dropped_said.load(std::memory_order_relaxed);
      if (dropped > said) {
        const std::string text = std::to_string(dropped - said) +
                                 " log line(s) from a real-time thread dropped: the relay's ring of " +
                                 std::to_string(kSlots) + " lines was full (" + std::to_string(dropped) + " so far)";
        WriteToOutputs(spdlog::details::log_msg("log", spdlog::level::warn, text));
      }
      for (const auto& out : s.outputs) out->flush();
      s.dropped_said.store(dropped, std::memory_order_release);
      if (stopping) return;
    }
  });
}

RealtimeLogRelay::~RealtimeLogRelay() {
  state_->stop.store(true, std::memory_order_release);
  sem_post(&state_->items);
  if (state_->thread.joinable()) state_->thread.join();
  sem_destroy(&state_->items);
}

void RealtimeLogRelay::WriteToOutputs(const spdlog::details::log_msg& msg) {
  for (const auto& out : state_->outputs)
    if (out->should_log(msg.level)) out->log(msg);
}

void RealtimeLogRelay::log(const spdlog::details::log_msg& msg) {
  if (!OnRealtimeThread()) {
    WriteToOutputs(msg);
    return;
  }
  State& s = *state_;
  const bool pushed = s.ring.TryPush([&](Line& line) {
    line.time = msg.time;
    line.level = msg.level;
    line.thread_id = msg.thread_id;
    line.name_size = CopyCut(msg.logger_name, line.name, kNameBytes, false);
    line.text_size = CopyCut(msg.payload, line.text, kLineBytes, true);
  });
  if (!pushed) {
    s.dropped.fetch_add(1, std::memory_order_release);
  } else {
    s.queued.fetch_add(1, std::memory_order_release);
  }
  sem_post(&s.items);  // wakes the relay (also to say what it dropped); never blocks
}

void RealtimeLogRelay::flush() {
  if (OnRealtimeThread()) return;
  State& s = *state_;
  // Lines queued before this call are written first: a test (or a crash handler) that
  // flushes reads every line the tick logged. Bounded: a relay stuck for a second is not
  // waited for.
  const std::uint64_t queued = s.queued.load(std::memory_order_acquire);
  const std::uint64_t dropped = s.dropped.load(std::memory_order_acquire);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while ((s.relayed.load(std::memory_order_acquire) < queued || s.dropped_said.load(std::memory_order_acquire) < dropped) &&
         std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  for (const auto& out : s.outputs) out->flush();
}

std::uint64_t RealtimeLogRelay::queued() const { return state_->queued.load(); }
std::uint64_t RealtimeLogRelay::relayed() const { return state_->relayed.load(); }
std::uint64_t RealtimeLogRelay::dropped() const { return state_->dropped.load(); }

std::shared_ptr<RealtimeLogRelay> TheRealtimeLogRelay() {
  static const auto relay = std::make_shared<RealtimeLogRelay>(SharedLogSinks());
  return relay;
}

}  // namespace footfall::runtime::detail
