#include "footfall/runtime/log_output.hpp"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/dist_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "log_output.hpp"

namespace footfall::runtime {

namespace {

constexpr const char* kPattern = "[%H:%M:%S.%e] [%n] [%^%l%$] %v";

// stderr, with the level coloured on a terminal, and the progress line kept at the bottom:
// a log line clears it, prints, and draws it again (on a terminal), or ends it with a newline
// (in a file or a pipe, where a carriage return cannot take the line back).
class TerminalSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  TerminalSink() : tty_(isatty(fileno(stderr)) != 0) {}

  void Progress(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_ = text;
    Write("\r");
    Write(text);
    if (tty_) Write("\033[K");  // the rest of a longer previous line
    shown_ = true;
  }

  void EndProgress() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shown_) Write("\n");
    shown_ = false;
    progress_.clear();
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t line;
    formatter_->format(msg, line);
    if (shown_) {
      Write(tty_ ? "\r\033[K" : "\n");
      shown_ = tty_;
    }
    const std::string_view text(line.data(), line.size());
    if (tty_ && msg.color_range_end > msg.color_range_start) {
      Write(text.substr(0, msg.color_range_start));
      Write(Colour(msg.level));
      Write(text.substr(msg.color_range_start, msg.color_range_end - msg.color_range_start));
      Write("\033[0m");
      Write(text.substr(msg.color_range_end));
    } else {
      Write(text);
    }
    if (shown_) Write(progress_);
  }

  void flush_() override { std::fflush(stderr); }

 private:
  static std::string_view Colour(spdlog::level::level_enum level) {
    switch (level) {
      case spdlog::level::trace: return "\033[37m";
      case spdlog::level::debug: return "\033[36m";
      case spdlog::level::info: return "\033[32m";
      case spdlog::level::warn: return "\033[33m\033[1m";
      case spdlog::level::err: return "\033[31m\033[1m";
      case spdlog::level::critical: return "\033[1m\033[41m";
      default: return "";
    }
  }
  static void Write(std::string_view s) { std::fwrite(s.data(), 1, s.size(), stderr); }

  const bool tty_;
  bool shown_ = false;  // a progress line is on the terminal's last line
  std::string progress_;
};

spdlog::level::level_enum LevelFromEnvironment() {
  const char* text = std::getenv("FOOTFALL_LOG_LEVEL");
  if (!text) return spdlog::level::info;
  try {
    return ParseLogLevel(text);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "FOOTFALL_LOG_LEVEL: %s; logging at info\n", e.what());
    return spdlog::level::info;
  }
}

struct Outputs {
  std::shared_ptr<TerminalSink> terminal = std::make_shared<TerminalSink>();
  std::shared_ptr<spdlog::sinks::dist_sink_mt> file = std::make_shared<spdlog::sinks::dist_sink_mt>();
  std::atomic<spdlog::level::level_enum> record_level{LevelFromEnvironment()};
  std::mutex mutex;  // SetLogFile, SetTerminalLogLevel

  Outputs() {
    terminal->set_pattern(kPattern);
    terminal->set_level(record_level.load());
  }
};

Outputs& TheOutputs() {
  static Outputs outputs;
  return outputs;
}

}  // namespace

spdlog::level::level_enum ParseLogLevel(const std::string& text) {
  using L = spdlog::level::level_enum;
  static const std::pair<const char*, L> kLevels[] = {
      {"trace", L::trace}, {"debug", L::debug}, {"info", L::info},         {"warn", L::warn},
      {"warning", L::warn}, {"error", L::err},  {"critical", L::critical}, {"off", L::off}};
  for (const auto& [name, level] : kLevels)
    if (text == name) return level;
  throw std::invalid_argument("log level '" + text + "' is not one of trace, debug, info, warn, error, critical, off");
}

void SetTerminalLogLevel(spdlog::level::level_enum level) {
  Outputs& o = TheOutputs();
  std::lock_guard<std::mutex> lock(o.mutex);
  o.terminal->set_level(level);
  if (level < o.record_level) {
    o.record_level = level;
    spdlog::apply_all([level](const std::shared_ptr<spdlog::logger>& l) {
      if (l->level() > level) l->set_level(level);
    });
  }
}

spdlog::level::level_enum TerminalLogLevel() { return TheOutputs().terminal->level(); }

void SetLogFile(const std::string& path) {
  Outputs& o = TheOutputs();
  std::lock_guard<std::mutex> lock(o.mutex);
  if (path.empty()) {
    o.file->set_sinks({});
    return;
  }
  std::shared_ptr<spdlog::sinks::basic_file_sink_mt> file;
  try {
    file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, /*truncate=*/true);
  } catch (const spdlog::spdlog_ex& e) {
    throw std::runtime_error("cannot open the log file '" + path + "': " + e.what());
  }
  file->set_pattern(kPattern);
  o.file->set_sinks({file});
}

void ShowProgress(const std::string& text) { TheOutputs().terminal->Progress(text); }
void EndProgress() { TheOutputs().terminal->EndProgress(); }

namespace detail {

std::vector<spdlog::sink_ptr> SharedLogSinks() {
  Outputs& o = TheOutputs();
  return {o.terminal, o.file};
}

spdlog::level::level_enum RecordLevel() { return TheOutputs().record_level; }

}  // namespace detail

}  // namespace footfall::runtime
