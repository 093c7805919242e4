#include "footfall/runtime/logger.hpp"

#include <mutex>

#include "log_output.hpp"

namespace footfall::runtime {

Logger GetLogger(const std::string& name) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto existing = spdlog::get(name)) return existing;
  const auto sinks = detail::SharedLogSinks();
  auto logger = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
  logger->set_level(detail::RecordLevel());
  // Off the real-time path (see logger.hpp): each line is written out at once, so the log
  // file of a run that crashed still ends with its last line.
  logger->flush_on(spdlog::level::trace);
  spdlog::register_logger(logger);
  return logger;
}

}  // namespace footfall::runtime
