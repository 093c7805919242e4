// Inside the runtime: the one sink every logger writes to (GetLogger attaches it). Off a
// real-time thread it writes to the outputs (terminal, log file) at once, as before. On a
// real-time thread (OnRealtimeThread(): the robot's SCHED_FIFO tick and the controller it
// runs inline) it takes no lock and waits on nothing: the formatted line is copied into a
// fixed slot of a lock-free ring (BoundedMpscRing), and a relay thread of normal priority
// writes it to the outputs. The outputs' own mutexes are then never shared with the tick
// (issue 9: the tick "takes no lock shared with normal-priority threads").
//
// What the tick still pays for a line: formatting into spdlog's stack buffer (250 bytes;
// longer lines allocate there, before this sink) and one sem_post. A line longer than a
// slot is cut and marked " [cut]"; a full ring drops the line and counts it, and the relay
// says how many it dropped.
#pragma once

#include <spdlog/sinks/sink.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace footfall::runtime::detail {

class RealtimeLogRelay final : public spdlog::sinks::sink {
 public:
  static constexpr std::size_t kSlots = 256;       // lines in flight from real-time threads
  static constexpr std::size_t kLineBytes = 400;   // payload kept per line
  static constexpr std::size_t kNameBytes = 48;    // logger name kept per line

  explicit RealtimeLogRelay(std::vector<spdlog::sink_ptr> outputs);
  /// Writes what real-time threads queued, then stops the relay thread.
  ~RealtimeLogRelay() override;
  RealtimeLogRelay(const RealtimeLogRelay&) = delete;
  RealtimeLogRelay& operator=(const RealtimeLogRelay&) = delete;

  void log(const spdlog::details::log_msg& msg) override;
  /// Off a real-time thread: waits until every line queued before it is written, then
  /// flushes the outputs. On one: nothing (the relay flushes after each line it writes).
  void flush() override;
  /// The outputs keep their own patterns and formatters (set in log_output.cpp).
  void set_pattern(const std::string&) override {}
  void set_formatter(std::unique_ptr<spdlog::formatter>) override {}

  /// Lines from real-time threads: queued, written by the relay, dropped (ring full).
  std::uint64_t queued() const;
  std::uint64_t relayed() const;
  std::uint64_t dropped() const;

 private:
  struct State;
  void WriteToOutputs(const spdlog::details::log_msg& msg);
  std::unique_ptr<State> state_;
};

/// The relay every logger shares (created with the shared outputs on first use).
std::shared_ptr<RealtimeLogRelay> TheRealtimeLogRelay();

}  // namespace footfall::runtime::detail
