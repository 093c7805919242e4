// A quiet main job (issue 13): `footfall scenario` shows one progress line and one result
// line per trial, and warnings; every log line goes to <report>/log.txt; --log-level on
// `footfall scenario` and `footfall run` changes what the terminal shows.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace ft = footfall::test;

namespace {

const std::string kFootfall = FOOTFALL_BINARY_DIR "/bin/footfall";
const std::string kFlat = FOOTFALL_SOURCE_DIR "/launch_configs/scenarios/flat.yaml";

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  return lines;
}

bool Has(const std::string& line, const std::string& what) { return line.find(what) != std::string::npos; }
bool IsWarning(const std::string& line) { return Has(line, "] [warning] ") || Has(line, "] [error] "); }

}  // namespace

TEST(QuietMainJob, TerminalShowsTwoLinesATrialAndTheLogFileEveryLine) {
  const std::string dir = ft::TempDir("quiet_main_job");
  ft::ChildProcess run({kFootfall, "scenario", kFlat, "--trials", "1", "--lockstep", "--report", dir + "/report"},
                       dir + "/terminal.txt");
  ASSERT_TRUE(run.Wait(240));
  const std::string terminal = run.Output();
  ASSERT_TRUE(run.exit_code() == 0 || run.exit_code() == 1) << terminal;  // 1: the trial failed, not the tool
  const auto lines = Lines(terminal);
  // The run's header ends with the line naming the log file; the summary follows the trials.
  std::size_t log_line = lines.size(), summary = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("log: ", 0) == 0 && log_line == lines.size()) log_line = i;
    if (lines[i].rfind("flat: ", 0) == 0) summary = i;
    EXPECT_FALSE(Has(lines[i], "] [info] ")) << "an info line on the terminal: " << lines[i];
  }
  ASSERT_LT(log_line, lines.size()) << terminal;
  ASSERT_LT(summary, lines.size()) << terminal;
  EXPECT_EQ(lines[log_line], "log: " + dir + "/report/log.txt; the terminal shows warn and above (--log-level)");
  std::vector<std::string> trial_lines;
  for (std::size_t i = log_line + 1; i < summary; ++i)
    if (!IsWarning(lines[i])) trial_lines.push_back(lines[i]);
  ASSERT_EQ(trial_lines.size(), 2u) << terminal;
  EXPECT_TRUE(Has(trial_lines[0], "[flat seed 1] t ")) << "the progress line: " << trial_lines[0];
  EXPECT_EQ(trial_lines[1].rfind("trial 1 (seed 1): ", 0), 0u) << trial_lines[1];
  EXPECT_EQ(lines.back(), "report: " + dir + "/report/report.json");

  const std::string log = ft::ReadFile(dir + "/report/log.txt");
  EXPECT_TRUE(Has(log, "[robot] [info] scenario 'flat'")) << log;
  EXPECT_TRUE(Has(log, "[footstep_planner] [info] ")) << log;
  EXPECT_TRUE(Has(log, "[scenario] [info] trial 1 (seed 1): ")) << log;
}

TEST(QuietMainJob, LogLevelInfoPutsTheInfoLinesOnTheTerminal) {
  const std::string dir = ft::TempDir("quiet_main_job");
  ft::ChildProcess quiet({kFootfall, "scenario", kFlat, "--dry-run"}, dir + "/quiet.txt");
  ft::ChildProcess loud({kFootfall, "scenario", kFlat, "--dry-run", "--log-level", "info"}, dir + "/loud.txt");
  ASSERT_TRUE(quiet.Wait(60) && loud.Wait(60));
  ASSERT_EQ(quiet.exit_code(), 0) << quiet.Output();
  ASSERT_EQ(loud.exit_code(), 0) << loud.Output();
  EXPECT_FALSE(Has(quiet.Output(), "[robot] [info] scenario 'flat'")) << quiet.Output();
  EXPECT_TRUE(Has(loud.Output(), "[robot] [info] scenario 'flat'")) << loud.Output();
  EXPECT_TRUE(Has(loud.Output(), "the terminal shows info and above")) << loud.Output();
}

TEST(QuietMainJob, FootfallRunTakesLogLevelToo) {
  const std::string dir = ft::TempDir("quiet_main_job");
  const std::string graph = FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml";
  ft::ChildProcess info({kFootfall, "run", graph, "scenario:=flat.yaml", "--print-params"}, dir + "/info.txt");
  ft::ChildProcess warn({kFootfall, "run", graph, "scenario:=flat.yaml", "--print-params", "--log-level", "warn",
                         "--log-file", dir + "/run_log.txt"},
                        dir + "/warn.txt");
  ASSERT_TRUE(info.Wait(60) && warn.Wait(60));
  ASSERT_EQ(info.exit_code(), 0) << info.Output();
  ASSERT_EQ(warn.exit_code(), 0) << warn.Output();
  EXPECT_TRUE(Has(info.Output(), "[robot] [info] scenario 'flat'")) << info.Output();  // footfall run shows info
  EXPECT_FALSE(Has(warn.Output(), "[robot] [info] scenario 'flat'")) << warn.Output();
  EXPECT_TRUE(Has(ft::ReadFile(dir + "/run_log.txt"), "[robot] [info] scenario 'flat'"));
}

TEST(QuietMainJob, AnUnknownLogLevelIsRefusedNamingIt) {
  const std::string dir = ft::TempDir("quiet_main_job");
  ft::ChildProcess sc({kFootfall, "scenario", kFlat, "--dry-run", "--log-level", "verbose"}, dir + "/sc.txt");
  ft::ChildProcess run({kFootfall, "run", FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml", "--print-params",
                        "--log-level", "verbose"},
                       dir + "/run.txt");
  ASSERT_TRUE(sc.Wait(60) && run.Wait(60));
  EXPECT_EQ(sc.exit_code(), 2);
  EXPECT_TRUE(Has(sc.Output(), "log level 'verbose' is not one of trace, debug, info, warn")) << sc.Output();
  EXPECT_EQ(run.exit_code(), 2);
  EXPECT_TRUE(Has(run.Output(), "log level 'verbose' is not one of trace, debug, info, warn")) << run.Output();
}
