// Inside the runtime: the shared outputs every logger writes to (log_output.cpp), which
// GetLogger (logger.cpp) attaches to each logger it creates.
#pragma once

#include <spdlog/common.h>

#include <vector>

namespace footfall::runtime::detail {

/// The terminal and the log file, in that order.
std::vector<spdlog::sink_ptr> SharedLogSinks();
/// The level loggers record at: FOOTFALL_LOG_LEVEL, info by default, lowered by a lower
/// SetTerminalLogLevel.
spdlog::level::level_enum RecordLevel();

}  // namespace footfall::runtime::detail
