// Loggers: one spdlog logger per component, named after it, writing to stderr.
// Not for the real-time path (formatting allocates): loops return a status instead.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace footfall::runtime {

using Logger = std::shared_ptr<spdlog::logger>;

/// The logger named `name`, created on first use. Level from FOOTFALL_LOG_LEVEL
/// (trace, debug, info, warn, error; default info).
Logger GetLogger(const std::string& name);

}  // namespace footfall::runtime
