// Where log lines go (log_output.hpp): the terminal shows lines at or above its level and
// keeps the progress line at its bottom; the log file gets every line the loggers record.
// Each TEST runs in a process of its own (gtest_discover_tests), so the global outputs
// start fresh in each.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "child_process.hpp"
#include "footfall/runtime/log_output.hpp"
#include "footfall/runtime/logger.hpp"

namespace fr = footfall::runtime;
namespace ft = footfall::test;

namespace {

// Sends stderr (the terminal) to a file while alive.
class CapturedStderr {
 public:
  explicit CapturedStderr(const std::string& path) : path_(path) {
    std::fflush(stderr);
    saved_ = dup(2);
    FILE* f = std::fopen(path.c_str(), "w");
    dup2(fileno(f), 2);
    std::fclose(f);
  }
  ~CapturedStderr() { Restore(); }
  std::string Text() {
    Restore();
    return ft::ReadFile(path_);
  }

 private:
  void Restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, 2);
    close(saved_);
    saved_ = -1;
  }
  std::string path_;
  int saved_ = -1;
};

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(LogOutput, ParsesLevelNamesAndRejectsOthersNamingThem) {
  EXPECT_EQ(fr::ParseLogLevel("debug"), spdlog::level::debug);
  EXPECT_EQ(fr::ParseLogLevel("warn"), spdlog::level::warn);
  EXPECT_EQ(fr::ParseLogLevel("warning"), spdlog::level::warn);
  EXPECT_EQ(fr::ParseLogLevel("off"), spdlog::level::off);
  try {
    fr::ParseLogLevel("verbose");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'verbose'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("trace, debug, info, warn"), std::string::npos) << e.what();
  }
}

TEST(LogOutput, TerminalShowsWarningsWhileTheFileKeepsEveryLine) {
  const std::string dir = ft::TempDir("log_output");
  fr::SetLogFile(dir + "/log.txt");
  fr::SetTerminalLogLevel(spdlog::level::warn);
  auto planner = fr::GetLogger("planner_probe");
  auto controller = fr::GetLogger("controller_probe");  // created after the file was opened
  CapturedStderr terminal(dir + "/terminal.txt");
  planner->info("map 3 invalidates step 1");
  controller->info("swing regenerated");
  controller->warn("plan refused: stale");
  const std::string shown = terminal.Text();
  fr::SetLogFile("");
  const std::string file = ft::ReadFile(dir + "/log.txt");
  EXPECT_EQ(Count(shown, "\n"), 1) << shown;
  EXPECT_NE(shown.find("[controller_probe] [warning] plan refused: stale"), std::string::npos) << shown;
  EXPECT_NE(file.find("[planner_probe] [info] map 3 invalidates step 1"), std::string::npos) << file;
  EXPECT_NE(file.find("[controller_probe] [info] swing regenerated"), std::string::npos) << file;
  EXPECT_NE(file.find("[controller_probe] [warning] plan refused: stale"), std::string::npos) << file;
}

TEST(LogOutput, ALowerTerminalLevelLowersTheLoggersToo) {
  unsetenv("FOOTFALL_LOG_LEVEL");  // read once, at the first logger
  auto logger = fr::GetLogger("debug_probe");
  ASSERT_EQ(logger->level(), spdlog::level::info);
  const std::string dir = ft::TempDir("log_output");
  CapturedStderr terminal(dir + "/terminal.txt");
  fr::SetTerminalLogLevel(spdlog::level::debug);
  EXPECT_EQ(logger->level(), spdlog::level::debug);
  EXPECT_EQ(fr::GetLogger("debug_probe_2")->level(), spdlog::level::debug);
  logger->debug("a debug line");
  EXPECT_NE(terminal.Text().find("[debug_probe] [debug] a debug line"), std::string::npos);
}

TEST(LogOutput, ALogLineEndsTheProgressLineInAFileOrPipe) {
  // stderr is a file here (not a terminal): a carriage return cannot take the line back, so
  // a warning ends the progress line and the next update starts a line of its own.
  const std::string dir = ft::TempDir("log_output");
  auto logger = fr::GetLogger("progress_probe");
  CapturedStderr terminal(dir + "/terminal.txt");
  fr::ShowProgress("t 0.5 s");
  fr::ShowProgress("t 1.0 s");
  logger->warn("slipped");
  fr::ShowProgress("t 1.5 s");
  fr::EndProgress();
  fr::EndProgress();  // a second end prints nothing
  const std::string shown = terminal.Text();
  std::vector<std::string> lines;
  std::stringstream ss(shown);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u) << shown;
  EXPECT_EQ(lines[0], "\rt 0.5 s\rt 1.0 s");
  EXPECT_NE(lines[1].find("[progress_probe] [warning] slipped"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[1][0], '[') << "the warning starts its own line";
  EXPECT_EQ(lines[2], "\rt 1.5 s");
}

TEST(LogOutput, ALogFileThatCannotBeOpenedIsAnErrorNamingIt) {
  // Under a plain file: no folder can be made there (missing folders are made).
  const std::string file = ft::TempDir("log_output") + "/plain_file";
  ft::WriteFile(file, "x");
  const std::string path = file + "/log.txt";
  try {
    fr::SetLogFile(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open the log file '" + path + "'"), std::string::npos) << e.what();
  }
}
