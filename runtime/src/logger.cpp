#include "footfall/runtime/logger.hpp"

#include <mutex>

#include "log_output.hpp"
#include "realtime_log_relay.hpp"

namespace footfall::runtime {

Logger GetLogger(const std::string& name) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto existing = spdlog::get(name)) return existing;
  // One sink, the relay: it writes to the shared outputs at once, or, on a real-time
  // thread, hands the line to its relay thread (realtime_log_relay.hpp).
  auto logger = std::make_shared<spdlog::logger>(name, detail::TheRealtimeLogRelay());
  logger->set_level(detail::RecordLevel());
  // Each line is written out at once (by the relay, for a real-time thread's), so the log
  // file of a run that crashed still ends with its last line.
  logger->flush_on(spdlog::level::trace);
  spdlog::register_logger(logger);
  return logger;
}

}  // namespace footfall::runtime
