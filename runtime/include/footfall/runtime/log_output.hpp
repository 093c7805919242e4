// Where log lines go. Every logger (GetLogger) writes to two shared outputs:
// - the terminal (stderr), which shows the lines at or above the terminal level, and keeps
//   a progress line (ShowProgress) at its bottom, printing log lines above it;
// - the log file, while one is open (SetLogFile), which gets every line the loggers record.
// `footfall scenario` shows warnings only and keeps every line in <report>/log.txt;
// `footfall run` shows info. Both take --log-level.
#pragma once

#include <spdlog/common.h>

#include <string>

namespace footfall::runtime {

/// "trace", "debug", "info", "warn" (or "warning"), "error", "critical", "off".
/// Throws std::invalid_argument naming the text and the choices.
spdlog::level::level_enum ParseLogLevel(const std::string& text);

/// Lines below `level` no longer reach the terminal (the log file still gets them). A level
/// below the loggers' own (info unless FOOTFALL_LOG_LEVEL says otherwise) lowers every
/// logger's level to it, so `--log-level debug` shows debug lines. Default: the loggers' level.
void SetTerminalLogLevel(spdlog::level::level_enum level);
spdlog::level::level_enum TerminalLogLevel();

/// Every line the loggers record from now on also goes to `path` (truncated first, its folder
/// made if missing), flushed
/// line by line so a crash loses nothing. An empty path closes the file. Throws
/// std::runtime_error naming the path when it cannot be opened.
void SetLogFile(const std::string& path);

/// Replaces the terminal's progress line with `text` (one line, no newline). Log lines
/// printed while it is shown go above it (on a terminal) or end it (in a file or pipe).
void ShowProgress(const std::string& text);
/// Ends the progress line with a newline (nothing when none is shown).
void EndProgress();

}  // namespace footfall::runtime
