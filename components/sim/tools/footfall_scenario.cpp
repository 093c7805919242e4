// `footfall scenario FILE|DIR`: runs a scenario (or every *.yaml of a folder, sorted) with
// the whole graph in one process, judges each trial, and writes a report;
// `footfall scenario generate --family F --seed S --count N --out DIR` writes course files
// from the documented course families (sim/course_families.hpp). The `footfall` tool hands
// `scenario` to this program.
#include <CLI/CLI.hpp>
#include <csignal>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "footfall/bag/bag_recorder.hpp"
#include "footfall/bag/lockstep_recorder.hpp"
#include "footfall/sim/course_families.hpp"
#include "footfall/runtime/install_layout.hpp"
#include "footfall/runtime/log_output.hpp"
#include "footfall/runtime/logger.hpp"
#include "footfall/sim/scenario.hpp"
#include "scenario_report.hpp"
#include "scenario_run.hpp"
#include "scenario_video.hpp"

namespace {

namespace fs = std::filesystem;

std::string FamilyList() {
  std::string list;
  for (const auto& f : footfall::sim::CourseFamilyNames()) list += (list.empty() ? "" : ", ") + f;
  return list;
}

int Generate(int argc, char** argv) {
  CLI::App app{"footfall scenario generate: write course files from a course family (docs/scenarios.md)"};
  std::string family, out;
  std::uint64_t seed = 1;
  int count = 1;
  app.add_option("--family", family, "course family: " + FamilyList())->required();
  app.add_option("--seed", seed, "first seed; course i has seed S + i");
  app.add_option("--count", count, "courses to write")->check(CLI::Range(1, 10000));
  app.add_option("--out", out, "folder for course_<family>_<seed>.yaml (created if missing)")->required();
  CLI11_PARSE(app, argc, argv);
  const auto& names = footfall::sim::CourseFamilyNames();
  if (std::find(names.begin(), names.end(), family) == names.end()) {
    fmt::print(stderr, "footfall scenario generate: unknown course family '{}' (families: {})\n", family, FamilyList());
    return 2;
  }
  try {
    fs::create_directories(out);
    for (int i = 0; i < count; ++i) {
      const std::uint64_t s = seed + static_cast<std::uint64_t>(i);
      const fs::path path = fs::path(out) / footfall::sim::CourseFileName(family, s);
      std::ofstream file(path);
      file << footfall::sim::CourseFileText(family, s);
      if (!file.flush()) throw std::runtime_error("cannot write " + path.string());
      fmt::print("{}\n", path.string());
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall scenario generate: {}\n", e.what());
    return 2;
  }
  return 0;
}

// The scenario files a FILE|DIR argument names: the file, or the folder's *.yaml sorted.
std::vector<std::string> ScenarioFiles(const std::string& path) {
  if (!fs::is_directory(path)) return {path};
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(path))
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(path + ": no *.yaml scenario files in the folder");
  return files;
}

std::string TrialLine(int i, const footfall::sim::ScenarioRunResult& r) {
  return fmt::format("trial {} (seed {}): {}{} | {:.2f} m in {:.1f} s sim ({:.1f} s wall), {} steps, {} plans, {} replans", i,
                     r.seed, r.outcome, r.reason.empty() ? "" : " (" + r.reason + ")", r.distance_m, r.sim_time_s,
                     r.wall_time_s, r.steps, r.plans, r.replans);
}

}  // namespace

// The graph is built and its DDS writers announced, but simulated time has not started:
// wait until the recorder has subscribed to what it found (no new topic for 0.5 s, at
// most 5 s) and give its readers a moment to match, so the run is recorded from its start.
void WaitForRecorder(footfall::bag::BagRecorder& recorder) {
  const auto start = std::chrono::steady_clock::now();
  std::size_t seen = 0;
  auto stable_since = start;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(5)) {
    const std::size_t n = recorder.status().topics.size();
    if (n != seen) {
      seen = n;
      stable_since = std::chrono::steady_clock::now();
    } else if (n > 0 && std::chrono::steady_clock::now() - stable_since > std::chrono::milliseconds(500)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "generate") return Generate(argc - 1, argv + 1);
  CLI::App app{"footfall scenario: run a scenario (the whole graph in one process), judge it, report"};
  footfall::sim::ScenarioRunOptions o;
  int trials = 1;
  int seed_offset = 0;
  std::string target, report_dir;
  bool lockstep = false;
  std::vector<std::string> params;
  // Footfall's data folder: the source tree, or an installed prefix's share/footfall.
  o.graph_path = footfall::runtime::DataDir() + "/launch_configs/default.yaml";
  app.add_option("file", target,
                 "scenario file (YAML), or a folder: every *.yaml in it, sorted (not found here: looked up in Footfall's "
                 "launch_configs/scenarios and launch_configs)")
      ->required();
  app.add_option("--trials", trials, "trials (per file); trial i uses sensor seed S + i")->check(CLI::Range(1, 1000));
  app.add_option("--seed", seed_offset, "first trial index (added to the scenario's seed)")->check(CLI::NonNegativeNumber);
  app.add_flag("--lockstep", lockstep, "as fast as the computer goes (the default)");
  app.add_flag("--realtime", o.realtime,
               "free-running, as deployed: executor threads, the robot's 500 Hz wall-clock loop, the planner's time budget");
  app.add_option("--dump-params", o.dump_params_path, "write every component's effective parameters (JSON) of the first trial");
  app.add_flag("--dry-run", o.dry_run, "build the graph of trial 1, print its launch arguments (and --dump-params), run nothing");
  app.add_flag("--two-host", o.two_host,
               "vision host as a separate process over DDS/UDP, in two network namespaces when root (implies --realtime)");
  bool loopback = false;
  app.add_flag("--loopback", loopback, "--two-host without network namespaces, even as root");
  app.add_option("--discovery", o.discovery, "--two-host discovery: multicast or server (a fastdds discovery server)")
      ->check(CLI::IsMember({"multicast", "server"}));
  app.add_option("--report", report_dir, "write report.json and pictures here");
  app.add_option("--graph", o.graph_path, "launch config with the components")->check(CLI::ExistingFile);
  app.add_option("--param", params, "component.param=value, over the graph's (repeatable)");
  app.add_flag("--dds", o.dds, "keep DDS on, to watch the run with `footfall topic`");
  app.add_option("--domain", o.domain_id, "DDS domain with --dds")->check(CLI::Range(0, 232));
  std::string record_path;
  app.add_option("--record", record_path,
                 "record every topic of the runs into this MCAP file: in lock step from inside the process, exactly (for "
                 "`footfall bag play --lockstep`); free-running over DDS (implies --dds)");
  bool video = false;
  app.add_flag("--video", video,
               "render each trial into trial_<seed>.mp4 in the --report folder (or here): MuJoCo's renderer, offscreen, "
               "640x480 at 30 fps, lock step only (docs/watching.md)");
  std::string log_level = "warn";
  app.add_option("--log-level", log_level,
                 "lowest level the terminal shows (trace, debug, info, warn, error, off); every line goes to "
                 "<report>/log.txt whatever this is");
  app.footer("Also: footfall scenario generate --family F --seed S --count N --out DIR (families: " + FamilyList() + ")");
  CLI11_PARSE(app, argc, argv);
  try {
    footfall::runtime::SetTerminalLogLevel(footfall::runtime::ParseLogLevel(log_level));
    // The report folder keeps every log line; the terminal keeps one progress line and one
    // result line per trial, and the warnings.
    if (!report_dir.empty()) {
      fs::create_directories(report_dir);
      footfall::runtime::SetLogFile(report_dir + "/log.txt");
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall scenario: --log-level/--report: {}\n", e.what());
    return 2;
  }
  // A scenario or folder not found from here is looked up in Footfall's launch_configs.
  target = footfall::runtime::ResolveDataFile(target, "scenarios");
  o.use_netns = !loopback;
  o.work_dir = report_dir.empty() ? "" : report_dir;
  if (lockstep && (o.realtime || o.two_host)) {
    fmt::print(stderr, "footfall scenario: --lockstep and --realtime exclude each other\n");
    return 2;
  }
  for (const auto& p : params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || p.find('.') > eq) {
      fmt::print(stderr, "footfall scenario: --param '{}' must be component.param=value\n", p);
      return 2;
    }
    o.params[p.substr(0, eq)] = p.substr(eq + 1);
  }
  const bool folder = fs::is_directory(target);
  const auto log = footfall::runtime::GetLogger("scenario");
  std::vector<footfall::sim::ScenarioRunResult> runs;
  struct Course {
    std::string name;
    int trials = 0, successes = 0;
  };
  std::vector<Course> courses;
  std::map<std::string, int> outcomes;
  std::unique_ptr<footfall::bag::BagRecorder> recorder;
  std::unique_ptr<footfall::bag::LockstepRecorder> lockstep_recorder;
  try {
    if (!record_path.empty() && (o.realtime || o.two_host)) {
      o.dds = true;
      footfall::bag::BagRecorderOptions ro;
      ro.dds.domain_id = o.domain_id;
      recorder = std::make_unique<footfall::bag::BagRecorder>(record_path, ro);
    } else if (!record_path.empty()) {
      // A file size limit (ulimit -f) makes write() fail with EFBIG instead of killing us,
      // so the recorder stops with a readable file and says why (as `footfall bag record`).
      std::signal(SIGXFSZ, SIG_IGN);
      // Lock step: recorded from inside the process, in publication order, none lost, on
      // simulated time, so `footfall bag play --lockstep` can replay it exactly.
      lockstep_recorder = std::make_unique<footfall::bag::LockstepRecorder>(record_path);
      o.attach = [&lockstep_recorder](footfall::runtime::Context& c) -> std::shared_ptr<void> {
        return lockstep_recorder->Attach(&c);
      };
    }
    const std::vector<std::string> files = ScenarioFiles(target);
    // Every file is checked before the first run, so a bad file costs no minutes.
    for (const auto& f : files) footfall::sim::LoadScenario(f);
    for (const auto& f : files) {
      o.scenario_path = f;
      Course c;
      std::string detail;
      for (int i = 0; i < trials; ++i) {
        o.trial = seed_offset + i;
        o.on_setup = [&](const footfall::sim::ScenarioRunResult& r) {
          if (i > 0 || (folder && f != files.front())) return;
          // No hidden overrides: everything the scenario sets in the graph, and why.
          fmt::print("{} ({}), graph {}; launch arguments of trial 1 (trial i adds i to trial and seed):\n", r.scenario, r.mode,
                     o.graph_path);
          for (const auto& a : r.graph_args) fmt::print("  {} := {}  ({})\n", a.name, a.value, a.why);
          for (const auto& [k, v] : o.params) fmt::print("  --param {}={}\n", k, v);
          if (o.realtime && !o.two_host)
            fmt::print("  the same graph by hand: {}\n", footfall::sim::FootfallRunCommand(o.graph_path, r.graph_args));
          if (o.two_host) fmt::print("  vision host: {}\n", r.vision_host_command);
          fmt::print("log: {}; the terminal shows {} and above (--log-level)\n",
                     report_dir.empty() ? "no file (--report DIR keeps every line in DIR/log.txt)" : report_dir + "/log.txt",
                     log_level);
          std::fflush(stdout);
        };
        if (recorder) o.on_setup = [setup = o.on_setup, &recorder](const footfall::sim::ScenarioRunResult& r) {
          setup(r);
          WaitForRecorder(*recorder);
        };
        log->info("trial {} of {}: {} (trial index {})", i + 1, trials, f, o.trial);
        if (video)
          o.video_path = footfall::sim::VideoPath(report_dir, footfall::sim::LoadScenario(f).seed + static_cast<std::uint64_t>(o.trial));
        runs.push_back(footfall::sim::RunScenario(o));
        o.dump_params_path.clear();
        if (o.dry_run) return 0;
        const auto& r = runs.back();
        c.name = r.scenario;
        ++c.trials;
        c.successes += r.outcome == "success";
        ++outcomes[r.outcome];
        log->info("{}", TrialLine(i + 1, r));
        if (!r.video_path.empty()) {
          const double trial_s = r.wall_time_s - r.video_s;
          const std::string line = fmt::format("video: {} ({} frames, {}; rendering {:.1f} s = {:.2f}x the trial's {:.1f} s)",
                                               r.video_path, r.video_frames, r.video_codec, r.video_s,
                                               trial_s > 0 ? r.video_s / trial_s : 0.0, trial_s);
          log->info("{}", line);
          if (!folder) fmt::print("{}\n", line);
        }
        if (!folder) {
          fmt::print("{}\n", TrialLine(i + 1, r));
        } else if (trials == 1) {
          detail = fmt::format("{}{} | {:.2f} m in {:.1f} s sim ({:.1f} s wall), {} steps", r.outcome,
                               r.reason.empty() ? "" : " (" + r.reason + ")", r.distance_m, r.sim_time_s, r.wall_time_s, r.steps);
        } else {
          detail += (detail.empty() ? "" : ", ") + r.outcome;
        }
      }
      if (folder) fmt::print("{}: {} of {} | {}\n", c.name, c.successes, c.trials, detail);
      std::fflush(stdout);
      courses.push_back(c);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall scenario: {}\n", e.what());
    return 2;
  }
  if (recorder) {
    const auto s = recorder->Stop();
    fmt::print("recorded: {} messages on {} topics into {} ({} dropped){}\n", s.messages, s.topics.size(), record_path,
               s.dropped, s.failed ? "; STOPPED: " + s.error : "");
  }
  if (lockstep_recorder) {
    // As the DDS recorder: a recording that could not be finished is said, the runs count.
    std::string stopped = lockstep_recorder->error();
    try {
      lockstep_recorder->Close();
    } catch (const std::exception& e) {
      if (stopped.empty()) stopped = e.what();
      stopped += "; the file has no summary (`footfall bag recover` adds one)";
    }
    fmt::print("recorded: {} messages on {} channels into {} (in process, lock step: publication order, simulated time){}\n",
               lockstep_recorder->messages(), lockstep_recorder->channels(), record_path,
               stopped.empty() ? "" : "; STOPPED: " + stopped);
  }
  const auto ok = std::count_if(runs.begin(), runs.end(), [](const auto& r) { return r.outcome == "success"; });
  if (folder) {
    const auto all = std::count_if(courses.begin(), courses.end(), [](const Course& c) { return c.successes == c.trials; });
    std::string tally;
    for (const auto& [name, n] : outcomes) tally += (tally.empty() ? "" : ", ") + fmt::format("{} {}", name, n);
    fmt::print("total: {} of {} courses succeeded in every trial; {} of {} trials succeeded ({})\n", all, courses.size(), ok,
               runs.size(), tally);
  } else {
    fmt::print("{}: {} of {} trials succeeded\n", runs.front().scenario, ok, runs.size());
  }
  if (!report_dir.empty()) {
    footfall::sim::WriteScenarioReport(report_dir, runs);
    fmt::print("report: {}/report.json\n", report_dir);
  }
  return ok == static_cast<long>(runs.size()) ? 0 : 1;
}
