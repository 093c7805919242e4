// `footfall`: the one command-line tool. `footfall run CONFIG [NAME:=VALUE ...]` is the container;
// `footfall topic list|echo|hz|info` inspects a running graph over DDS, like `ros2 topic`.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <mutex>
#include <thread>
#include <unistd.h>

#include <climits>
#include <filesystem>

#include "footfall/runtime/container.hpp"
#include "footfall/runtime/dds_inspector.hpp"
#include "footfall/runtime/idl_schema.hpp"
#include "footfall/runtime/launch_config.hpp"
#include "footfall/runtime/log_output.hpp"

namespace fr = footfall::runtime;

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

void SleepUntilStop(double duration_s) {
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop) {
    if (duration_s > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= duration_s)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

struct RunFlags {
  std::string config, container;
  std::vector<std::string> args;  // NAME:=VALUE
  double duration_s = 0;
  bool stats = false;
  bool print_params = false;
  std::string dump_params;  // file
  std::string log_level;    // empty: FOOTFALL_LOG_LEVEL or info
  std::string log_file;
};

int Run(const RunFlags& f) {
  fr::LaunchConfig config;
  std::unique_ptr<fr::Graph> graph;
  const bool params_only = f.print_params || !f.dump_params.empty();
  try {
    if (!f.log_level.empty()) fr::SetTerminalLogLevel(fr::ParseLogLevel(f.log_level));
    if (!f.log_file.empty()) fr::SetLogFile(f.log_file);
    config = fr::LoadLaunchConfig(f.config, fr::ParseLaunchArguments(f.args));
    fmt::print(stderr, "footfall run: launch arguments: {}\n", config.ArgsSummary());
    // Listing parameters needs the components built (their declared defaults), not DDS.
    if (params_only) config.dds_enabled = false;
    graph = std::make_unique<fr::Graph>(config, f.container);
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall run: {}\nnothing was started.\n", e.what());
    return 2;
  }
  if (params_only) {
    if (f.print_params) fmt::print("{}", fr::EffectiveParametersText(*graph));
    if (!f.dump_params.empty()) {
      std::ofstream out(f.dump_params);
      out << fr::EffectiveParametersJson(*graph) << "\n";
      if (!out) {
        fmt::print(stderr, "footfall run: cannot write '{}'\n", f.dump_params);
        return 2;
      }
      fmt::print(stderr, "footfall run: effective parameters written to {}\n", f.dump_params);
    }
    return 0;  // nothing started
  }
  std::size_t n = 0;
  for (const auto& c : graph->containers()) n += c->components().size();
  fmt::print(stderr, "footfall run: {} container(s), {} component(s) from {}{}\n", graph->containers().size(), n,
             f.config, f.container.empty() ? "" : " (container " + f.container + ")");
  graph->Start();
  SleepUntilStop(f.duration_s);
  if (f.stats) {
    for (const auto& s : graph->context().AllLoopStats())
      fmt::print(stderr,
                 "loop {}: {} ticks at {:.0f} us, misses {}, lateness p50 {:.0f} p99 {:.0f} max {:.0f} us, "
                 "tick p99 {:.0f} us{}\n",
                 s.name, s.ticks, s.period_us, s.deadline_misses, s.lateness_p50_us, s.lateness_p99_us,
                 s.lateness_max_us, s.tick_p99_us, s.realtime_granted ? ", SCHED_FIFO" : "");
    for (const auto& t : graph->context().Topics())
      fmt::print(stderr, "topic {} [{}]: published {}, to DDS {}, from DDS {}, local subs {}, remote readers {}\n",
                 t.name, t.dds_type_name, t.counters.published, t.counters.sent_to_dds, t.counters.received_from_dds,
                 t.local_subscriptions, t.remote_readers);
  }
  graph->Stop();
  graph.reset();
  return 0;
}

struct DomainFlags {
  int domain = 0;
  std::string server;
  double wait_s = 2.0;
  std::string enclave, keystore;  // DDS Security: --enclave NAME [--keystore DIR]
  fr::DdsOptions Options() const {
    fr::DdsOptions o;
    o.domain_id = domain;
    if (!server.empty()) {
      o.discovery = fr::DdsOptions::Discovery::kServer;
      o.server = server;
    }
    // --enclave is what a launch config's security entry is to `footfall run`: it turns
    // security on (Enforce unless ROS_SECURITY_STRATEGY says otherwise); without it,
    // ROS_SECURITY_ENABLE=true with ROS_SECURITY_ENCLAVE_OVERRIDE works as in ROS 2.
    fr::SecurityConfig sc;
    if (!enclave.empty()) {
      sc.present = true;
      sc.enclave = fr::NormalizeEnclaveName(enclave);
      sc.keystore = keystore;
      sc.where = "--enclave " + enclave;
    } else if (!keystore.empty()) {
      throw fr::SecurityError("--keystore needs --enclave NAME (the identity to inspect with)");
    }
    std::string warning;
    o.security = fr::ResolveSecurity(sc, "", fr::SecurityEnvironment::FromProcess(), &warning);
    if (!warning.empty()) fmt::print(stderr, "footfall topic: {}\n", warning);
    return o;
  }
};

void AddDomainFlags(CLI::App* app, DomainFlags* f) {
  if (const char* env = std::getenv("ROS_DOMAIN_ID")) f->domain = std::atoi(env);
  app->add_option("--domain", f->domain, "DDS domain id (default: ROS_DOMAIN_ID or 0)")->check(CLI::Range(0, 232));
  app->add_option("--server", f->server, "discovery server address:port (default: multicast discovery)");
  app->add_option("--wait", f->wait_s, "seconds to wait for discovery")->check(CLI::NonNegativeNumber);
  app->add_option("--enclave", f->enclave,
                  "DDS Security: inspect a secured graph as this enclave of the keystore (e.g. operator)");
  app->add_option("--keystore", f->keystore, "DDS Security: the keystore (default: ROS_SECURITY_KEYSTORE)")
      ->check(CLI::ExistingDirectory);
}

// Polls discovery until a topic satisfies `match` or wait_s passes; returns it, or a topic
// with an empty type_name.
template <class Match>
fr::DiscoveredTopic WaitForTopic(fr::DdsInspector& inspector, double wait_s, Match match) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    for (const auto& t : inspector.Topics())
      if (match(t)) return t;
    if (g_stop || std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > wait_s) return {};
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// Waits until `topic` has a publisher; returns it, or a topic with an empty type_name.
fr::DiscoveredTopic WaitForPublisher(fr::DdsInspector& inspector, const std::string& topic, double wait_s) {
  return WaitForTopic(inspector, wait_s, [&](const fr::DiscoveredTopic& t) { return t.ros_name == topic && t.writers > 0; });
}

int TopicList(const DomainFlags& f, bool types) {
  fr::DdsInspector inspector(f.Options());
  std::this_thread::sleep_for(std::chrono::duration<double>(f.wait_s));
  for (const auto& t : inspector.Topics()) {
    if (types) fmt::print("{} [{}]\n", t.ros_name, t.type_name);
    else fmt::print("{}\n", t.ros_name);
  }
  return 0;
}

// Returns as soon as `topic` is seen (any endpoint), after a short settle so that the
// other endpoints announced in the same discovery burst are counted too; a loaded machine
// may need most of --wait, an idle one a fraction of a second.
int TopicInfo(const DomainFlags& f, const std::string& topic, bool verbose) {
  fr::DdsInspector inspector(f.Options());
  const auto named = [&](const fr::DiscoveredTopic& t) { return t.ros_name == topic || t.dds_name == topic; };
  const auto start = std::chrono::steady_clock::now();
  fr::DiscoveredTopic t = WaitForTopic(inspector, f.wait_s, named);
  if (!t.type_name.empty()) {
    const double left = f.wait_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::this_thread::sleep_for(std::chrono::duration<double>(std::clamp(left, 0.0, 0.5)));
    t = WaitForTopic(inspector, 0.0, named);  // the counts after the settle
  }
  if (!t.type_name.empty()) {
    fmt::print("Topic: {} (DDS: {})\nType: {}\nPublisher count: {}\nSubscription count: {}\n", t.ros_name, t.dds_name,
               t.type_name, t.writers, t.readers);
    if (verbose)
      for (const auto& e : t.endpoints)
        fmt::print("  {} participant {}: {}, {}\n", e.writer ? "publisher " : "subscriber", e.participant_guid,
                   e.reliable ? "reliable" : "best_effort", e.transient_local ? "transient_local" : "volatile");
    return 0;
  }
  fmt::print(stderr, "footfall topic info: no topic '{}' seen on domain {} within {} s\n", topic, f.domain, f.wait_s);
  return 1;
}

int TopicEcho(const DomainFlags& f, const std::string& topic, int count, double timeout_s, bool full,
              const std::vector<std::string>& idl_files) {
  fr::IdlSchema schema = fr::IdlSchema::BuiltIn();
  for (const auto& path : idl_files) {
    std::ifstream in(path);
    if (!in) {
      fmt::print(stderr, "footfall topic echo: cannot read IDL file '{}'\n", path);
      return 2;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    schema.AddFile(ss.str(), path);
  }
  fr::DdsInspector inspector(f.Options());
  const auto t = WaitForPublisher(inspector, topic, f.wait_s);
  if (t.type_name.empty()) {
    fmt::print(stderr, "footfall topic echo: no publisher of '{}' seen on domain {} within {} s\n", topic, f.domain,
               f.wait_s);
    return 1;
  }
  if (!schema.Has(t.type_name)) {
    fmt::print(stderr, "footfall topic echo: '{}' has type '{}', whose IDL is unknown (give it with --idl FILE)\n",
               topic, t.type_name);
    return 2;
  }
  std::mutex mutex;
  std::deque<std::vector<std::uint8_t>> samples;
  inspector.Subscribe(topic, t.type_name, [&](const std::vector<std::uint8_t>& data, std::int64_t) {
    std::lock_guard<std::mutex> lock(mutex);
    samples.push_back(data);
  });
  int printed = 0;
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop && (count <= 0 || printed < count)) {
    std::vector<std::uint8_t> data;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!samples.empty()) {
        data = std::move(samples.front());
        samples.pop_front();
      }
    }
    if (data.empty()) {
      if (timeout_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout_s)
        break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    try {
      fmt::print("{}---\n", schema.DecodeToYaml(t.type_name, data.data(), data.size(), full ? SIZE_MAX : 32));
    } catch (const fr::IdlError& e) {
      fmt::print(stderr, "footfall topic echo: cannot decode a sample of {}: {}\n", t.type_name, e.what());
      return 3;
    }
    std::fflush(stdout);
    ++printed;
  }
  if (count > 0 && printed < count) {
    fmt::print(stderr, "footfall topic echo: {} of {} samples within {} s\n", printed, count, timeout_s);
    return 1;
  }
  return 0;
}

int TopicHz(const DomainFlags& f, const std::string& topic, double window_s, double duration_s) {
  fr::DdsInspector inspector(f.Options());
  const auto t = WaitForPublisher(inspector, topic, f.wait_s);
  if (t.type_name.empty()) {
    std::string seen;
    for (const auto& other : inspector.Topics()) seen += (seen.empty() ? "" : ", ") + other.ros_name;
    fmt::print(stderr,
               "footfall topic hz: no publisher of '{}' seen on domain {} within {} s (topics seen there: {}); "
               "a graph on another domain needs --domain N or ROS_DOMAIN_ID, a slow discovery a longer --wait\n",
               topic, f.domain, f.wait_s, seen.empty() ? "none" : seen);
    return 1;
  }
  std::mutex mutex;
  std::deque<double> arrivals;
  inspector.Subscribe(topic, t.type_name, [&](const std::vector<std::uint8_t>&, std::int64_t) {
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    std::lock_guard<std::mutex> lock(mutex);
    arrivals.push_back(now);
  });
  const auto start = std::chrono::steady_clock::now();
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    std::lock_guard<std::mutex> lock(mutex);
    while (!arrivals.empty() && arrivals.front() < now - window_s) arrivals.pop_front();
    if (arrivals.size() >= 2) {
      std::vector<double> gaps;
      for (std::size_t i = 1; i < arrivals.size(); ++i) gaps.push_back(arrivals[i] - arrivals[i - 1]);
      double mean = (arrivals.back() - arrivals.front()) / static_cast<double>(gaps.size());
      double var = 0;
      for (double g : gaps) var += (g - mean) * (g - mean);
      const auto [mn, mx] = std::minmax_element(gaps.begin(), gaps.end());
      fmt::print("average rate: {:.3f}\n\tmin: {:.6f}s max: {:.6f}s std dev: {:.6f}s window: {}\n", 1.0 / mean, *mn,
                 *mx, std::sqrt(var / static_cast<double>(gaps.size())), arrivals.size());
    } else {
      fmt::print("no new messages\n");
    }
    std::fflush(stdout);
    if (duration_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= duration_s)
      break;
  }
  return 0;
}

}  // namespace

// `footfall X ARGS` for a subcommand this file does not know runs `footfall-X ARGS` from
// the same folder (git's way), so `footfall scenario` lives with the simulator it drives.
void DispatchExternal(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string sub = argv[1];
  if (sub == "run" || sub == "topic") return;
  char exe[PATH_MAX] = {0};
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n <= 0) return;
  const auto path = std::filesystem::path(std::string(exe, static_cast<std::size_t>(n))).parent_path() / ("footfall-" + sub);
  if (!std::filesystem::exists(path)) return;  // CLI11 reports the unknown subcommand
  std::vector<char*> args;
  const std::string p = path.string();
  args.push_back(const_cast<char*>(p.c_str()));
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(p.c_str(), args.data());
  std::perror(p.c_str());
  std::exit(127);
}

int main(int argc, char** argv) {
  DispatchExternal(argc, argv);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  CLI::App app{"footfall: perceptive humanoid locomotion over uneven terrain, as a component graph over DDS"};
  app.require_subcommand(1);
  app.footer("More: footfall scenario FILE [--trials N] [--report DIR] ... (see footfall scenario --help)\n"
             "      footfall bag record|info|play|recover ... (MCAP bags; see footfall bag --help)\n"
             "      footfall bridge [--port 8765] ... (the graph live in Foxglove; see footfall bridge --help)");

  RunFlags rf;
  auto* run = app.add_subcommand("run", "run the containers of a launch config in this process");
  run->add_option("config", rf.config, "launch config (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("args", rf.args, "launch arguments, NAME:=VALUE (ROS 2 syntax)");
  run->add_option("--container", rf.container, "run only this container (one host's share of the graph)");
  run->add_option("--duration", rf.duration_s, "stop after this many seconds (default: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--stats", rf.stats, "print loop and topic statistics at exit");
  run->add_flag("--print-params", rf.print_params,
                "build the graph (no DDS), print every component's effective parameters and their sources, exit");
  run->add_option("--dump-params", rf.dump_params, "the same as JSON into this file, then exit");
  run->add_option("--log-level", rf.log_level, "lowest level the terminal shows: trace, debug, info (default), warn, error, off");
  run->add_option("--log-file", rf.log_file, "also write every log line to this file");

  auto* topic = app.add_subcommand("topic", "inspect the graph's topics over DDS");
  topic->require_subcommand(1);
  DomainFlags flags;
  bool types = false, verbose = false, full = false;
  std::string name;
  int count = 0;
  double timeout = 0, window = 5, hz_duration = 0;
  std::vector<std::string> idl_files;
  auto* list = topic->add_subcommand("list", "topics seen on the domain");
  AddDomainFlags(list, &flags);
  list->add_flag("-t,--show-types", types, "also print each topic's type");
  auto* info = topic->add_subcommand("info", "type, publishers and subscribers of a topic");
  AddDomainFlags(info, &flags);
  info->add_option("topic", name, "topic name (/planning/footsteps)")->required();
  info->add_flag("-v,--verbose", verbose, "list every endpoint with its QoS");
  auto* echo = topic->add_subcommand("echo", "print a topic's samples as YAML");
  AddDomainFlags(echo, &flags);
  echo->add_option("topic", name, "topic name")->required();
  echo->add_option("--count", count, "exit after this many samples (default: until Ctrl-C)")->check(CLI::NonNegativeNumber);
  echo->add_option("--timeout", timeout, "give up after this many seconds without enough samples")
      ->check(CLI::NonNegativeNumber);
  echo->add_flag("--full", full, "print long sequences whole");
  echo->add_option("--idl", idl_files, "extra IDL files for types Footfall does not ship")->check(CLI::ExistingFile);
  auto* hz = topic->add_subcommand("hz", "a topic's publishing rate");
  AddDomainFlags(hz, &flags);
  hz->add_option("topic", name, "topic name")->required();
  hz->add_option("--window", window, "seconds of arrivals to average over")->check(CLI::PositiveNumber);
  hz->add_option("--duration", hz_duration, "stop after this many seconds")->check(CLI::NonNegativeNumber);

  CLI11_PARSE(app, argc, argv);
  // hz waits for a publisher and its first samples: discovery on a loaded machine can take
  // longer than the 2 s that list and info wait.
  if (*hz && hz->count("--wait") == 0) flags.wait_s = 10.0;
  try {
    if (*run) return Run(rf);
    if (*list) return TopicList(flags, types);
    if (*info) return TopicInfo(flags, name, verbose);
    if (*echo) return TopicEcho(flags, name, count, timeout, full, idl_files);
    if (*hz) return TopicHz(flags, name, window, hz_duration);
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall: {}\n", e.what());
    return 2;
  }
  return 0;
}
