// `footfall bag record|info|play|recover`: MCAP bags of a running graph, as `ros2 bag`.
// `footfall bag ...` runs this executable (footfall-bag, beside footfall).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include "footfall/bag/bag_info.hpp"
#include "footfall/bag/bag_player.hpp"
#include "footfall/bag/bag_recorder.hpp"
#include "footfall/bag/bag_recover.hpp"
#include "footfall/bag/lockstep_player.hpp"
#include "footfall/runtime/install_layout.hpp"

namespace fb = footfall::bag;

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

struct DomainFlags {
  int domain = 0;
  std::string server;
  footfall::runtime::DdsOptions Options() const {
    footfall::runtime::DdsOptions o;
    o.domain_id = domain;
    if (!server.empty()) {
      o.discovery = footfall::runtime::DdsOptions::Discovery::kServer;
      o.server = server;
    }
    return o;
  }
};

void AddDomainFlags(CLI::App* app, DomainFlags* f) {
  if (const char* env = std::getenv("ROS_DOMAIN_ID")) f->domain = std::atoi(env);
  app->add_option("--domain", f->domain, "DDS domain id (default: ROS_DOMAIN_ID or 0)")->check(CLI::Range(0, 232));
  app->add_option("--server", f->server, "discovery server address:port (default: multicast discovery)");
}

int Record(const DomainFlags& d, const std::vector<std::string>& topics, const std::vector<std::string>& exclude,
           const std::string& out, const std::string& compression, std::size_t chunk_kib, double duration_s,
           int max_messages) {
  fb::BagRecorderOptions o;
  o.dds = d.Options();
  o.topics = topics;
  o.exclude = exclude;
  o.writer.compression = fb::ParseCompression(compression);
  o.writer.chunk_size = chunk_kib * 1024;
  fb::BagRecorder recorder(out, o);
  fmt::print(stderr, "footfall bag record: recording {} on domain {} into {} ({}), Ctrl-C to stop\n",
             topics.empty() ? "every topic" : fmt::format("{} topic(s)", topics.size()), d.domain, out,
             compression.empty() ? "uncompressed" : compression);
  const auto start = std::chrono::steady_clock::now();
  std::size_t announced = 0;
  while (!g_stop && !recorder.failed()) {
    if (duration_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= duration_s)
      break;
    const auto s = recorder.status();
    if (max_messages > 0 && s.messages >= static_cast<std::uint64_t>(max_messages)) break;
    for (; announced < s.topics.size(); ++announced) fmt::print(stderr, "  recording {}\n", s.topics[announced]);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto s = recorder.Stop();
  for (const auto& k : s.skipped) fmt::print(stderr, "  note: {}\n", k);
  fmt::print(stderr, "footfall bag record: {} messages ({} bytes) on {} topic(s) into {}; {} dropped\n", s.messages,
             s.bytes, s.topics.size(), out, s.dropped);
  if (s.failed) {
    fmt::print(stderr, "footfall bag record: STOPPED: {}\n", s.error);
    return 1;
  }
  return 0;
}

int Info(const std::string& file) {
  const fb::BagInfo info = fb::ReadBagInfo(file);
  fmt::print("{}", fb::FormatBagInfo(info));
  return 0;
}

int Play(const DomainFlags& d, const std::string& file, double rate, const std::vector<std::string>& topics,
         double wait_s) {
  fb::BagPlayerOptions o;
  o.dds = d.Options();
  o.rate = rate;
  o.topics = topics;
  o.wait_for_readers_s = wait_s;
  const auto r = fb::PlayBag(file, o, &g_stop);
  for (const auto& w : r.warnings) fmt::print(stderr, "footfall bag play: warning: {}\n", w);
  fmt::print(stderr, "footfall bag play: {} messages on {} topic(s), {:.3f} s of bag in {:.3f} s{}\n", r.published,
             r.topics.size(), r.bag_s, r.wall_s,
             r.failed_writes ? fmt::format(", {} writes FAILED", r.failed_writes) : "");
  return r.failed_writes ? 1 : 0;
}

// `play --lockstep`: the graph in this process, fed and clocked by the bag (lockstep_player.hpp).
int PlayLockstep(const std::string& file, const std::string& graph, const std::vector<std::string>& args,
                 const std::vector<std::string>& topics, const std::string& out, bool expect_identical) {
  fb::LockstepPlayOptions o;
  o.graph_path = graph;
  o.topics = topics;
  o.output_path = out;
  for (const auto& a : args) {
    const auto sep = a.find(":=");
    if (sep == std::string::npos || sep == 0) throw std::invalid_argument("--arg '" + a + "' must be NAME:=VALUE");
    o.args[a.substr(0, sep)] = a.substr(sep + 2);
  }
  const auto r = fb::PlayBagLockstep(file, o, &g_stop);
  for (const auto& w : r.warnings) fmt::print(stderr, "footfall bag play: warning: {}\n", w);
  std::string inputs;
  for (const auto& t : r.inputs) inputs += (inputs.empty() ? "" : " ") + t;
  fmt::print("footfall bag play --lockstep: {} into {}: {} messages on {} ({} control periods, {:.3f} s simulated in {:.3f} s{})\n",
             file, graph, r.delivered, inputs, r.clock_steps, r.sim_s, r.wall_s,
             r.clock_resets ? fmt::format(", the clock restarted {} times", r.clock_resets) : "");
  if (!r.exact) {
    fmt::print("  not a lock-step recording: played in file order, outputs not compared\n");
    return 0;
  }
  fmt::print("outputs (compared byte for byte but for TerrainMap.processing_time_us and FootstepPlan.planning_time_us):\n{}",
             fb::FormatLockstepResult(r));
  if (!out.empty()) fmt::print("recorded the outputs into {}\n", out);
  if (!expect_identical) return 0;
  bool same = true;
  for (const auto& o : r.outputs) same = same && o.recorded == o.replayed && o.identical == o.recorded;
  if (!same) fmt::print(stderr, "footfall bag play: the replay differs from the recording\n");
  return same ? 0 : 1;
}

int Recover(const std::string& in, const std::string& out, const std::string& compression) {
  fb::McapWriterOptions o;
  o.compression = fb::ParseCompression(compression);
  const auto r = fb::RecoverBag(in, out, o);
  if (!r.truncation.empty()) fmt::print(stderr, "footfall bag recover: {}: readable up to: {}\n", in, r.truncation);
  fmt::print(stderr, "footfall bag recover: {} messages on {} channel(s) from {} chunk(s) written to {}\n", r.messages,
             r.channels, r.chunks_read, out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  // A file size limit (ulimit -f) makes write() fail with EFBIG instead of killing us,
  // so the recorder can stop with a readable file and say why.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"footfall bag: record a graph's topics into MCAP files, inspect and play them back"};
  app.name("footfall bag");
  app.require_subcommand(1);
  DomainFlags domain;

  std::vector<std::string> topics, exclude;
  std::string out, compression = fb::CompressionName(fb::DefaultCompression());
  std::size_t chunk_kib = 1024;
  double duration = 0;
  int max_messages = 0;
  auto* record = app.add_subcommand("record", "record topics (all by default) into an MCAP file");
  AddDomainFlags(record, &domain);
  record->add_option("topics", topics, "topics to record (default: every topic seen, as it appears)");
  record->add_option("-o,--output", out, "the MCAP file to write")->required();
  record->add_option("-x,--exclude", exclude, "topics not to record");
  record->add_option("--compression", compression, "chunk compression: none, zstd, lz4 (default: the best built in)");
  record->add_option("--chunk-kib", chunk_kib, "uncompressed chunk size, KiB")->check(CLI::Range(1, 1 << 20));
  record->add_option("--duration", duration, "stop after this many seconds (default: Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  record->add_option("--max-messages", max_messages, "stop after this many messages")->check(CLI::NonNegativeNumber);

  std::string file;
  auto* info = app.add_subcommand("info", "channels, types, counts, duration and compression of a bag");
  info->add_option("file", file, "MCAP file")->required();

  double rate = 1.0, wait = 2.0;
  auto* play = app.add_subcommand("play", "republish a bag's messages on DDS");
  AddDomainFlags(play, &domain);
  play->add_option("file", file, "MCAP file")->required();
  play->add_option("--rate", rate, "playback speed; 1 = as recorded, 0 = as fast as possible")
      ->check(CLI::NonNegativeNumber);
  play->add_option("--topics", topics, "play only these topics");
  play->add_option("--wait-for-readers", wait, "seconds to wait for each topic's readers before playing")
      ->check(CLI::NonNegativeNumber);
  bool lockstep = false, expect_identical = false;
  std::string graph = footfall::runtime::DataDir() + "/launch_configs/replay.yaml";
  std::vector<std::string> graph_args;
  play->add_flag("--lockstep", lockstep,
                 "feed the graph of --graph in this process, in lock step, clocked by the bag's /clock; compare its "
                 "outputs with the recorded ones (docs/watching.md)");
  play->add_option("--graph", graph, "--lockstep: launch config with the components to feed (default: replay.yaml)")
      ->check(CLI::ExistingFile);
  play->add_option("--arg", graph_args, "--lockstep: a launch argument of --graph, NAME:=VALUE (repeatable)");
  play->add_option("-o,--output", out, "--lockstep: record what the graph publishes into this MCAP file");
  play->add_flag("--expect-identical", expect_identical,
                 "--lockstep: exit 1 unless every recorded output was replayed, identical");

  std::string in;
  auto* recover = app.add_subcommand("recover", "rewrite a cut or summary-less bag as a complete one");
  recover->add_option("in", in, "the damaged MCAP file")->required()->check(CLI::ExistingFile);
  recover->add_option("out", out, "the MCAP file to write")->required();
  recover->add_option("--compression", compression, "chunk compression of OUT: none, zstd, lz4");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*record) return Record(domain, topics, exclude, out, compression, chunk_kib, duration, max_messages);
    if (*info) return Info(file);
    if (*play && lockstep) return PlayLockstep(file, graph, graph_args, topics, out, expect_identical);
    if (*play) {
      if (!out.empty() || expect_identical || !graph_args.empty())
        throw std::invalid_argument("-o, --arg and --expect-identical go with --lockstep");
      return Play(domain, file, rate, topics, wait);
    }
    if (*recover) return Recover(in, out, compression);
  } catch (const fb::mcap::McapError& e) {
    fmt::print(stderr, "footfall bag: {} (record: {}, offset {})\n", e.what(), e.record(), e.offset());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall bag: {}\n", e.what());
    return 2;
  }
  return 0;
}
