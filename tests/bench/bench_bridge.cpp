// bench_bridge: the Foxglove bridge's WebSocket server (components/bridge) with one client
// on loopback, in one process: latency from Publish() to the client holding the message,
// at a 500 Hz pace (the control loop's rate), and throughput of a burst, per message size.
// The DDS side is left out (its own latencies are bench_runtime's).
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cstring>
#include <thread>

#include "bench_report.hpp"
#include "footfall/bridge/foxglove_server.hpp"

namespace fb = footfall::bridge;
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;

namespace {

std::int64_t Now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Run {
  std::vector<double> latency_us;
  double seconds = 0;
  std::uint64_t received = 0, dropped = 0;
};

// Publishes `count` messages of `size` bytes, `period_us` apart (0: as fast as possible),
// to one subscribed client; the client notes each message's latency.
Run Measure(std::size_t size, int count, int period_us) {
  fb::FoxgloveServerOptions o;
  o.address = "127.0.0.1";
  o.port = 0;
  o.max_queue_messages = period_us == 0 ? static_cast<std::size_t>(count) : 256;
  o.max_queue_bytes = std::size_t(4) << 30;
  fb::FoxgloveServer server(o);
  fb::ServerChannel c;
  c.topic = "/bench";
  c.schema_name = "footfall/msg/Bench";
  const auto channel = server.AddChannel(c);

  asio::io_context io;
  websocket::stream<asio::ip::tcp::socket> ws(io);
  asio::ip::tcp::resolver resolver(io);
  asio::connect(ws.next_layer(), resolver.resolve("127.0.0.1", std::to_string(server.port())));
  ws.next_layer().set_option(asio::ip::tcp::no_delay(true));
  ws.set_option(websocket::stream_base::decorator(
      [](websocket::request_type& r) { r.set(beast::http::field::sec_websocket_protocol, fb::kSubprotocol); }));
  ws.handshake("127.0.0.1", "/");
  beast::flat_buffer b;
  ws.read(b);  // serverInfo
  b.clear();
  ws.read(b);  // advertise
  b.clear();
  ws.text(true);
  ws.write(asio::buffer(std::string(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)") + std::to_string(channel) + "}]}"));
  ws.write(asio::buffer(std::string(R"({"op":"getParameters","parameterNames":[]})")));
  ws.read(b);  // the status answering getParameters: the subscription is in place
  b.clear();

  Run run;
  run.latency_us.reserve(count);
  std::thread reader([&] {
    while (run.received < static_cast<std::uint64_t>(count)) {
      ws.read(b);
      std::int64_t stamp = 0;
      std::memcpy(&stamp, static_cast<const std::uint8_t*>(b.cdata().data()) + 13, sizeof(stamp));
      run.latency_us.push_back((Now() - stamp) * 1e-3);
      ++run.received;
      int index = 0;
      std::memcpy(&index, static_cast<const std::uint8_t*>(b.cdata().data()) + 21, sizeof(index));
      b.clear();
      if (index == count - 1) break;  // the last one: the rest were dropped
    }
  });
  std::vector<std::uint8_t> payload(std::max<std::size_t>(size, 16), 0x5a);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    const std::int64_t now = Now();
    std::memcpy(payload.data(), &now, sizeof(now));
    std::memcpy(payload.data() + 8, &i, sizeof(i));
    server.Publish(channel, static_cast<std::uint64_t>(now), payload.data(), payload.size());
    if (period_us > 0) std::this_thread::sleep_until(t0 + std::chrono::microseconds(period_us) * (i + 1));
  }
  reader.join();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.dropped = server.stats().dropped;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  const auto args = footfall::bench::ParseBenchArgs(argc, argv, "bench_bridge: Foxglove bridge server latency and throughput");
  footfall::bench::BenchReport report("bench_bridge (one client, loopback, in process)");
  const int paced = args.quick ? 200 : 2000;
  const int burst = args.quick ? 500 : 5000;
  for (std::size_t size : {std::size_t(256), std::size_t(16) << 10, std::size_t(256) << 10}) {
    const std::string s = size >= 1024 ? std::to_string(size >> 10) + "KiB" : std::to_string(size) + "B";
    const Run p = Measure(size, paced, 2000);
    report.Add("latency_" + s, p.latency_us, "us",
               std::to_string(paced) + " messages of " + s + " at 500 Hz, Publish() to the client's read");
    const int n = size > (64u << 10) ? burst / 10 : burst;
    const Run b = Measure(size, n, 0);
    report.AddValue("burst_" + s + "_msgs_per_s", b.received / b.seconds, "msg/s", b.received,
                    std::to_string(n) + " messages published at once, unbounded queue");
    report.AddValue("burst_" + s + "_MB_per_s", b.received * size / b.seconds / 1e6, "MB/s", b.received);
  }
  return report.Finish(args);
}
