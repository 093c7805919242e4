// bench_soak: the whole graph free-running for a long time, as deployed in one process
// (default.yaml: camera and mapper at 30 Hz, VIO, planner, the robot's own 500 Hz wall-clock
// loop with SCHED_FIFO where granted, the controller inline in it), walking a flat floor
// straight ahead at 0.3 m/s, with a thread spinning on the other core. It reports what a
// long run shows and a short test does not: the control loop's deadline misses, lateness
// (median, p99, p99.9, max) and tick time over every tick, the process's resident memory at
// the start, after the first minute and at the end, and samples lost per topic.
//
// The course is a loop: the simulated floor is a 100 m square (sim_scene.cpp), so a straight
// walk ends after 50 m (about 2.8 minutes; the planner then finds no steppable terrain and
// the robot stands). The bench steers the robot round a circle of 4 m radius instead, with a
// goal pose (/goal_pose, the controller's steering) 1.5 m ahead of it on the circle, moved
// every half second: about 84 s a lap at 0.3 m/s.
//
//   bench_soak [--minutes M] [--no-hog] [--json FILE] [--quick]
//
// The loop's own counters (LoopStats: lateness and tick time histograms, misses of a whole
// period) give the median, p99 and max of its lateness. The p99.9 and the ticks late by
// 1 ms or more need every tick: a probe's inline subscription to RobotState runs at the end
// of each robot tick (after the controller's, which subscribed first) and notes the time.
// The loop's deadlines are absolute and a whole number of periods apart (a stall skips whole
// periods), so every tick's end falls at the same phase modulo 2 ms plus its lateness and
// work: the phase where the ends start to cluster (the deadline plus the shortest work) is
// taken as on time, and a tick's lateness is its end's phase after it: the loop's lateness
// plus how much longer than the shortest this tick's work was, modulo one period. A tick
// late by a whole period or more is the loop's own deadline miss, counted there and added to
// the 1 ms count. The table prints the loop's own median, p99 and max beside it as a check.
//
// Lost samples per topic: gaps in the sequence numbers the probe's inline subscriptions
// see (they drop nothing themselves, so a gap is a sample never published) on the topics
// that carry one (/robot/state, /robot/command, /terrain/map, /planning/request). What the
// components' own keep-last queues drop is not visible from outside them and not counted.
#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bench_report.hpp"
#include "footfall/msg_conversion/geometry.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"
#include "footfall/sim/scenario.hpp"
#include "scenario_graph_args.hpp"

namespace fr = footfall::runtime;
namespace fs = footfall::sim;

namespace {

// Resident set size of this process, MB (VmRSS of /proc/self/status).
double RssMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

// Counts gaps in one topic's sequence numbers.
struct SeqGaps {
  std::uint64_t received = 0, missing = 0;
  std::uint64_t last = 0;
  void See(std::uint64_t seq) {
    if (received > 0 && seq > last + 1) missing += seq - last - 1;
    last = seq;
    ++received;
  }
};

// Inline subscriptions beside the graph's own: sequence gaps on the topics that carry a
// sequence number, the newest WorldState (the robot's verdict and where it is).
class Probe : public fr::Component {
 public:
  static constexpr std::int64_t kPeriodNs = 2'000'000;  // the robot's 500 Hz
  Probe(const fr::ComponentOptions& o, std::size_t expected_ticks) : Component(o) {
    const fr::SubscriptionOptions inl{fr::Delivery::kInline};
    goal_ = create_publisher<geometry_msgs::msg::PoseStamped>("/goal_pose", fr::QosProfile::Latched());
    // On the robot's thread, every 2 ms: no lock, no allocation. Sized and written up front,
    // so its pages are resident from the start and never show as the graph's RSS growth
    // (reserved alone, the 10-minute run's 2.3 MB of ticks looked like growth).
    tick_end_ns_.assign(expected_ticks + 1024, 0);
    subs_.push_back(create_subscription<footfall::msg::RobotState>(
        "/robot/state", fr::QosProfile::BestEffort(1),
        [this](const std::shared_ptr<const footfall::msg::RobotState>& m) {
          const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
              std::chrono::steady_clock::now().time_since_epoch()).count();
          state_gaps_.See(m->tick());
          if (ticks_noted_ < tick_end_ns_.size()) tick_end_ns_[ticks_noted_++] = now;
        },
        inl));
    subs_.push_back(create_subscription<footfall::msg::JointCommand>(
        "/robot/command", fr::QosProfile::BestEffort(1),
        [this](const std::shared_ptr<const footfall::msg::JointCommand>& m) { Note("/robot/command", m->tick()); }, inl));
    subs_.push_back(create_subscription<footfall::msg::TerrainMap>(
        "/terrain/map", fr::QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::TerrainMap>& m) { Note("/terrain/map", m->frame_seq()); }, inl));
    subs_.push_back(create_subscription<footfall::msg::FootstepRequest>(
        "/planning/request", fr::QosProfile::Reliable(4),
        [this](const std::shared_ptr<const footfall::msg::FootstepRequest>& m) { Note("/planning/request", m->seq()); }, inl));
    subs_.push_back(create_subscription<footfall::msg::ControllerStatus>(
        "/controller/status", fr::QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::ControllerStatus>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          status_ = m;
        },
        inl));
    subs_.push_back(create_subscription<footfall::msg::WorldState>(
        "/sim/world", fr::QosProfile::Reliable(1),
        [this](const std::shared_ptr<const footfall::msg::WorldState>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          world_ = m;
        },
        inl));
  }
  // Call once the graph has stopped (the robot's thread is gone).
  std::map<std::string, SeqGaps> Gaps() {
    std::lock_guard<std::mutex> lock(mutex_);
    auto g = gaps_;
    g["/robot/state"] = state_gaps_;
    return g;
  }
  // Each tick's lateness at its end, us, modulo one period (see the file's comment).
  // After the graph stopped.
  std::vector<double> TickEndLatenessUs() const {
    std::vector<double> out;
    const std::vector<std::int64_t> t(tick_end_ns_.begin(), tick_end_ns_.begin() + static_cast<std::ptrdiff_t>(ticks_noted_));
    if (t.empty()) return out;
    // Phases in 10 us bins; from the fullest bin back to where the bins run (almost) empty.
    constexpr int kBins = static_cast<int>(kPeriodNs / 10'000);
    std::vector<std::uint64_t> bins(kBins, 0);
    for (const std::int64_t v : t) ++bins[static_cast<std::size_t>((v % kPeriodNs) / 10'000)];
    const int mode = static_cast<int>(std::max_element(bins.begin(), bins.end()) - bins.begin());
    const std::uint64_t sparse = std::max<std::uint64_t>(1, bins[static_cast<std::size_t>(mode)] / 1000);
    int edge = mode;
    for (int k = 1; k < kBins; ++k) {
      const int b = (mode - k + kBins) % kBins;
      if (bins[static_cast<std::size_t>(b)] < sparse) break;
      edge = b;
    }
    const std::int64_t phase = static_cast<std::int64_t>(edge) * 10'000;
    out.reserve(t.size());
    for (const std::int64_t v : t) out.push_back(static_cast<double>(((v - phase) % kPeriodNs + kPeriodNs) % kPeriodNs) * 1e-3);
    return out;
  }
  // A goal pose on the circle of `radius_m` through the start (centre to the left), `lead_m`
  // ahead of where the robot is, in the controller's start frame.
  void LeadAround(double radius_m, double lead_m) {
    const auto w = World();
    if (!w) return;
    const double x = w->pelvis().position().x(), y = w->pelvis().position().y();
    const double a = std::atan2(y - radius_m, x) + lead_m / radius_m;
    geometry_msgs::msg::PoseStamped g;
    g.header().frame_id("start");
    g.pose().position().x(radius_m * std::cos(a));
    g.pose().position().y(radius_m + radius_m * std::sin(a));
    g.pose().orientation().w(1.0);
    goal_->Publish(g);
  }

  std::shared_ptr<const footfall::msg::WorldState> World() {
    std::lock_guard<std::mutex> lock(mutex_);
    return world_;
  }
  std::shared_ptr<const footfall::msg::ControllerStatus> Status() {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }

 private:
  void Note(const char* topic, std::uint64_t seq) {
    std::lock_guard<std::mutex> lock(mutex_);
    gaps_[topic].See(seq);
  }
  std::vector<std::shared_ptr<void>> subs_;
  std::shared_ptr<fr::Publisher<geometry_msgs::msg::PoseStamped>> goal_;
  SeqGaps state_gaps_;
  std::vector<std::int64_t> tick_end_ns_;
  std::size_t ticks_noted_ = 0;
  std::mutex mutex_;
  std::map<std::string, SeqGaps> gaps_;
  std::shared_ptr<const footfall::msg::WorldState> world_;
  std::shared_ptr<const footfall::msg::ControllerStatus> status_;
};

// A thread that keeps one core busy (the last one), at normal priority.
class CpuHog {
 public:
  CpuHog() {
    thread_ = std::thread([this] {
      cpu_set_t set;
      CPU_ZERO(&set);
      const long n = sysconf(_SC_NPROCESSORS_ONLN);
      CPU_SET(static_cast<int>(n > 1 ? n - 1 : 0), &set);
      pinned_ = pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
      volatile std::uint64_t x = 0;
      while (!stop_.load(std::memory_order_relaxed)) x = x + 1;
    });
  }
  ~CpuHog() {
    stop_ = true;
    thread_.join();
  }
  bool pinned() const { return pinned_; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> pinned_{false};
  std::thread thread_;
};

std::string MetricName(const std::string& topic) {
  std::string s = topic.substr(1);
  for (char& c : s)
    if (c == '/') c = '_';
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  double minutes = 10.0;
  bool hog = true;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--minutes") == 0 && i + 1 < argc) {
      char* end = nullptr;
      minutes = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(minutes > 0.0) || minutes > 24 * 60.0) {
        fmt::print(stderr, "bench_soak: --minutes takes a number of minutes in (0, 1440], got '{}'\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--no-hog") == 0) {
      hog = false;
    } else {
      rest.push_back(argv[i]);
    }
  }
  const auto args = footfall::bench::ParseBenchArgs(
      static_cast<int>(rest.size()), rest.data(),
      "bench_soak: the whole graph free-running for --minutes M (10), flat floor, other core busy (--no-hog: idle);\n"
      "deadline misses, lateness, tick time, memory and lost samples per topic");
  if (args.quick) minutes = std::min(minutes, 0.5);
  const double run_s = minutes * 60.0;

  // The flat floor; the scenario's own goal lies far ahead (the judge never calls the run
  // done) and is replaced by the circle's goal poses within half a second.
  const double speed = 0.3;
  const double radius_m = 4.0, lead_m = 1.5;
  const std::string dir = std::filesystem::temp_directory_path().string() + fmt::format("/bench_soak_{}", getpid());
  std::filesystem::create_directories(dir);
  const std::string scenario_path = dir + "/soak_flat.yaml";
  {
    std::ofstream out(scenario_path);
    out << fmt::format(
        "name: soak_flat\ndescription: flat floor, walked round a circle for {:.1f} min (bench_soak)\nseed: 1\n"
        "time_limit_s: {:.0f}\nforbidden_ground: false\nrobot: {{start: [0.0, 0.0, 0.0], speed: {}}}\n"
        "terrain: []\ngoal: {{x: {:.1f}}}\n",
        minutes, run_s + 120.0, speed, 900.0);
  }
  const fs::Scenario scenario = fs::LoadScenario(scenario_path);
  std::map<std::string, std::string> graph_args;
  for (const auto& a : fs::ScenarioGraphArgs(scenario, scenario_path, 0, fs::RunMode::kFreeRunning)) graph_args[a.name] = a.value;
  fr::LaunchConfig cfg = fr::LoadLaunchConfig(FOOTFALL_SOURCE_DIR "/launch_configs/default.yaml", graph_args);
  cfg.dds_enabled = false;  // one process, as `footfall scenario --realtime` runs it

  fr::Graph graph(cfg);
  fr::ComponentOptions po;
  po.context = &graph.context();
  po.name = "soak_probe";
  Probe probe(po, static_cast<std::size_t>(run_s * 500.0 * 1.05));
  std::unique_ptr<CpuHog> hog_thread;
  if (hog) hog_thread = std::make_unique<CpuHog>();

  graph.Start();
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // "Start": after the graph's first seconds (the first maps and plans allocate their
  // working size); "first minute": the reference the growth is measured from.
  const double start_at = std::min(5.0, run_s / 4);
  const double reference_at = run_s >= 120.0 ? 60.0 : run_s / 2;
  double rss_start = 0, rss_reference = 0;
  std::vector<double> rss_samples;
  std::string outcome = "running", reason;
  double next_progress = 0, next_goal = 0;
  while (elapsed() < run_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    const double t = elapsed();
    if (t >= next_goal) {
      probe.LeadAround(radius_m, lead_m);
      next_goal = t + 0.5;
    }
    const double rss = RssMb();
    rss_samples.push_back(rss);
    if (rss_start == 0 && t >= start_at) rss_start = rss;
    if (rss_reference == 0 && t >= reference_at) rss_reference = rss;
    const auto w = probe.World();
    if (w && w->outcome() != "running" && outcome == "running") {
      outcome = w->outcome();
      reason = w->outcome_reason();
      fmt::print(stderr, "bench_soak: the robot's verdict at {:.1f} s: {} ({}); measuring on\n", t, outcome, reason);
    }
    if (t >= next_progress) {
      const auto loops = graph.context().AllLoopStats();
      fmt::print(stderr, "bench_soak: {:5.0f} / {:.0f} s  at ({:5.2f}, {:5.2f}) m  rss {:6.1f} MB  loop misses {}\n", t, run_s,
                 w ? w->pelvis().position().x() : 0.0, w ? w->pelvis().position().y() : 0.0, rss,
                 loops.empty() ? 0 : loops.front().deadline_misses);
      next_progress = t + 30.0;
    }
  }
  const double rss_end = RssMb();
  const auto loops = graph.context().AllLoopStats();
  const auto topics = graph.context().Topics();
  const auto status = probe.Status();
  const std::uint32_t steps = status ? status->step_index() : 0;
  const double wall_s = elapsed();
  graph.Stop();
  const auto gaps = probe.Gaps();
  const std::vector<double> tick_end_late = probe.TickEndLatenessUs();
  hog_thread.reset();
  std::filesystem::remove_all(dir);

  if (loops.empty()) {
    fmt::print(stderr, "bench_soak: the graph ran no periodic loop (is the robot's realtime off?)\n");
    return 1;
  }
  const fr::LoopStats& l = loops.front();  // one loop in this graph: the robot's
  const std::string sched = l.realtime_granted ? "SCHED_FIFO 80" : "SCHED_OTHER (SCHED_FIFO refused)";
  const std::string setting = fmt::format("{:.1f} min, robot loop 500 Hz {}, {}", wall_s / 60.0, sched,
                                          hog ? "a thread spinning on the last core" : "other core idle");

  footfall::bench::BenchReport report(
      fmt::format("bench_soak: whole graph free-running {:.1f} min, flat floor at {} m/s (2 cores shared)", wall_s / 60.0, speed));
  footfall::bench::Summary lat;
  lat.median = l.lateness_p50_us;
  lat.p99 = l.lateness_p99_us;
  lat.max = l.lateness_max_us;
  lat.n = l.ticks;
  report.AddSummary("control_lateness", lat, "us", setting + "; the loop's own histogram, 1 us bins");
  report.Add("tick_end_lateness", tick_end_late, "us",
             "every tick's end after the deadline phase, modulo 2 ms: the loop's lateness + the tick's work");
  std::vector<double> sorted = tick_end_late;
  std::sort(sorted.begin(), sorted.end());
  const double p999 = sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(std::ceil(0.999 * sorted.size())) - 1)];
  const auto over_1ms = static_cast<double>(std::count_if(sorted.begin(), sorted.end(), [](double us) { return us >= 1000.0; }) +
                                            l.deadline_misses);
  report.AddValue("control_lateness_p999", p999, "us", sorted.size(), "p99.9 of tick_end_lateness");
  footfall::bench::Summary tick;
  tick.median = l.tick_p50_us;
  tick.p99 = l.tick_p99_us;
  tick.max = l.tick_max_us;
  tick.n = l.ticks;
  report.AddSummary("control_tick", tick, "us", "robot period: 4 mj_step, sensors, the controller inline");
  report.AddValue("deadline_misses_over_1ms", over_1ms, "ticks", sorted.size(),
                  "ticks ending 1-2 ms after their deadline (tick_end_lateness) + the loop's misses of a whole period");
  report.AddValue("deadline_misses_over_period", static_cast<double>(l.deadline_misses), "ticks", l.ticks,
                  "ticks that started a whole period (2 ms) or more late");
  report.AddValue("control_overruns", static_cast<double>(l.overruns), "ticks", l.ticks, "ticks that computed longer than 2 ms");
  report.AddValue("rss_start_mb", rss_start, "MB", 1, fmt::format("VmRSS {:.0f} s after the start", start_at));
  report.AddValue("rss_end_mb", rss_end, "MB", 1, "VmRSS at the end");
  report.AddValue("rss_growth_mb", rss_end - rss_reference, "MB", rss_samples.size(),
                  fmt::format("VmRSS at the end minus at {:.0f} s", reference_at));
  for (const auto& t : topics) {
    const auto g = gaps.find(t.name);
    if (g == gaps.end()) continue;  // no sequence number to count gaps in
    report.AddValue("dropped_" + MetricName(t.name), static_cast<double>(g->second.missing), "samples", g->second.received,
                    fmt::format("sequence gaps in {} received ({} published)", g->second.received, t.counters.published));
  }
  report.AddValue("steps", static_cast<double>(steps), "steps", 1,
                   fmt::format("steps completed (ControllerStatus.step_index); one every 0.7 s (0.5 s swing + 0.2 s double "
                               "support, the planner's defaults) would be {:.0f}; the robot's verdict: {}{}",
                               wall_s / 0.7, outcome, reason.empty() ? "" : " (" + reason + ")"));
  const auto m = gaps.find("/terrain/map");
  report.AddValue("map_rate_hz", m == gaps.end() ? 0.0 : static_cast<double>(m->second.received) / wall_s, "Hz", 1,
                  "terrain maps received per wall second (camera at 30 Hz)");
  return report.Finish(args);
}
