// Loggers: one spdlog logger per component, named after it, writing to the terminal
// (stderr) and the log file; log_output.hpp says which lines each gets.
// Not for the real-time path (formatting allocates): loops return a status instead.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace footfall::runtime {

using Logger = std::shared_ptr<spdlog::logger>;

/// The logger named `name`, created on first use. Level from FOOTFALL_LOG_LEVEL
/// (trace, debug, info, warn, error; default info), lowered by SetTerminalLogLevel.
Logger GetLogger(const std::string& name);

}  // namespace footfall::runtime
