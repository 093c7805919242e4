// `footfall bridge [--port 8765]`: serves every DDS topic of the domain to Foxglove over
// the Foxglove WebSocket protocol (docs/watching.md). Runs until Ctrl-C.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <csignal>
#include <thread>

#include "footfall/bridge/dds_bridge.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"footfall bridge: the graph's DDS topics, live, in Foxglove (Foxglove WebSocket protocol)"};
  footfall::bridge::DdsBridgeOptions o;
  int port = 8765;
  double duration_s = 0;
  app.add_option("--port", port, "TCP port to listen on (0: any free one, printed)")->check(CLI::Range(0, 65535));
  app.add_option("--address", o.server.address, "address to listen on (127.0.0.1: this machine only)");
  app.add_option("--domain", o.dds.domain_id, "DDS domain")->check(CLI::Range(0, 232));
  app.add_option("--allow-client-publish", o.server.client_publish_topics,
                 "topics Foxglove may publish on (CDR); none by default");
  app.add_option("--queue", o.server.max_queue_messages, "messages queued per client before its oldest are dropped")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--duration", duration_s, "stop after this many seconds (default: until Ctrl-C)")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  o.server.port = static_cast<std::uint16_t>(port);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    footfall::bridge::DdsBridge bridge(o);
    fmt::print("footfall bridge: ws://{}:{} (foxglove.websocket.v1), DDS domain {}; client publishing: {}\n",
               o.server.address == "0.0.0.0" ? "localhost" : o.server.address, bridge.port(), o.dds.domain_id,
               o.server.client_publish_topics.empty() ? "refused" : fmt::format("{}", fmt::join(o.server.client_publish_topics, ", ")));
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    std::size_t shown_topics = 0, shown_skipped = 0;
    while (!g_stop) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const auto topics = bridge.topics();
      const auto skipped = bridge.skipped();
      if (topics.size() != shown_topics || skipped.size() != shown_skipped) {
        fmt::print("  {} topics advertised{}\n", topics.size(),
                   skipped.empty() ? "" : fmt::format("; not bridged: {}", fmt::join(skipped, "; ")));
        std::fflush(stdout);
        shown_topics = topics.size();
        shown_skipped = skipped.size();
      }
      if (duration_s > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= duration_s) break;
    }
    const auto s = bridge.stats();
    fmt::print("footfall bridge: {} messages sent, {} dropped for slow clients, {} clients closed for malformed frames, "
               "{} robot states not drawn (invalid)\n",
               s.sent, s.dropped, s.closed_malformed, bridge.robot_states_refused());
  } catch (const std::exception& e) {
    fmt::print(stderr, "footfall bridge: {}\n", e.what());
    return 2;
  }
  return 0;
}
