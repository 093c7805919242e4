// bench_bag: how fast the MCAP writer records the graph's traffic, with and without
// compression, beside the raw size.
//
// The traffic is one simulated second of the default graph's DDS topics at their rates
// (table kTraffic): the 512 x 512 32FC1 depth image at 30 Hz dominates (a stepping-stone
// surface with 1 mm noise, as the camera renders it), then the mapper's points, the
// controller's and robot's 500 Hz topics (random doubles: state barely compresses) and
// the rest. Each run writes `seconds` of it to a file in /tmp (page cache; the disk's own
// speed is not measured) and is timed from the first Write to the end of Close.
//
// Then the same over DDS, end to end: a 500 Hz wall-clock loop (SCHED_FIFO when granted,
// as the robot's) publishes RobotState while another thread publishes the 1 MiB depth
// image at 30 Hz; the loop's lateness is measured without a recorder and with a
// BagRecorder (zstd) recording both topics, in the same run, and the recorder's received
// rate and drops are reported.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <thread>
#include <string>
#include <vector>

#include "bench_report.hpp"
#include "footfall/bag/bag_recorder.hpp"
#include "footfall/bag/mcap_reader.hpp"
#include "footfall/bag/mcap_writer.hpp"
#include "footfall/runtime/component.hpp"
#include "footfall/runtime/context.hpp"
#include "footfall/runtime/periodic_loop.hpp"

namespace fb = footfall::bag;
using footfall::bench::NowUs;

namespace {

enum class Content { kDepth, kPoints, kDoubles };
struct Stream {
  const char* topic;
  const char* type;
  double rate_hz;
  std::size_t bytes;
  Content content;
};
// Sizes: the image is 512 x 512 x 4 bytes plus its header; the others are the serialized
// sizes of typical samples of their types.
const Stream kTraffic[] = {
    {"/camera/depth/image_raw", "sensor_msgs/msg/Image", 30, 512 * 512 * 4 + 64, Content::kDepth},
    {"/terrain/points", "sensor_msgs/msg/PointCloud2", 30, 20000 * 16 + 200, Content::kPoints},
    {"/terrain/map", "footfall/msg/TerrainMap", 30, 6000, Content::kDoubles},
    {"/robot/state", "footfall/msg/RobotState", 500, 640, Content::kDoubles},
    {"/robot/command", "footfall/msg/JointCommand", 500, 420, Content::kDoubles},
    {"/clock", "rosgraph_msgs/msg/Clock", 500, 12, Content::kDoubles},
    {"/sim/world", "footfall/msg/WorldState", 200, 360, Content::kDoubles},
    {"/vio/pose", "geometry_msgs/msg/PoseStamped", 200, 96, Content::kDoubles},
    {"/controller/status", "footfall/msg/ControllerStatus", 100, 300, Content::kDoubles},
    {"/planning/request", "footfall/msg/FootstepRequest", 2, 400, Content::kDoubles},
    {"/planning/footsteps", "footfall/msg/FootstepPlan", 2, 700, Content::kDoubles},
};

std::vector<std::uint8_t> Payload(const Stream& s, std::mt19937& rng) {
  std::vector<std::uint8_t> b(s.bytes);
  b[0] = 0;
  b[1] = 1;  // CDR little endian
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::size_t body = 64;
  if (s.content == Content::kDepth) {
    // Depth of a floor 0.8 m away with 20 cm stones on a 0.4 m grid, 1 mm noise, in rows.
    for (std::size_t i = 0; (body + 4 * i + 4) <= b.size(); ++i) {
      const double u = static_cast<double>(i % 512) / 512.0, v = static_cast<double>(i / 512) / 512.0;
      const bool stone = std::fmod(u * 2.5, 1.0) < 0.6 && std::fmod(v * 2.5, 1.0) < 0.6;
      const float d = static_cast<float>((stone ? 0.6 : 0.8) + 0.001 * noise(rng));
      std::memcpy(&b[body + 4 * i], &d, 4);
    }
  } else if (s.content == Content::kPoints) {
    for (std::size_t i = 0; body + 16 * i + 16 <= b.size(); ++i) {
      const float xyz[4] = {static_cast<float>((i % 200) * 0.01), static_cast<float>((i / 200) * 0.01),
                            static_cast<float>(0.2 * ((i / 40) % 2) + 0.001 * noise(rng)), 0.0f};
      std::memcpy(&b[body + 16 * i], xyz, 16);
    }
  } else {
    for (std::size_t k = 4; k + 8 <= b.size(); k += 8) {
      const double x = noise(rng);
      std::memcpy(&b[k], &x, 8);
    }
  }
  return b;
}

struct Message {
  std::uint16_t channel;
  std::uint64_t t_ns;
  const std::vector<std::uint8_t>* data;
};

// The loop's lateness (us) for `seconds` of the 500 Hz loop and 30 Hz images on `domain`;
// with `record`, a recorder takes both topics meanwhile (its final status in *status).
std::vector<double> LoopLateness(int domain, double seconds, bool record, footfall::bag::BagRecorderStatus* status) {
  namespace fr = footfall::runtime;
  fr::ContextOptions co;
  co.dds.domain_id = domain;
  fr::Context ctx(co);
  fr::ComponentOptions opts;
  opts.context = &ctx;
  opts.name = "traffic";
  fr::Component node(opts);
  auto state_pub = node.create_publisher<footfall::msg::RobotState>("/robot/state", fr::QosProfile::BestEffort(1));
  auto image_pub = node.create_publisher<sensor_msgs::msg::Image>("/camera/depth/image_raw", fr::QosProfile::BestEffort(2));
  ctx.Start();
  std::unique_ptr<fb::BagRecorder> recorder;
  const std::string path = fmt::format("/tmp/bench_bag_live_{}.mcap", getpid());
  if (record) {
    fb::BagRecorderOptions ro;
    ro.dds.domain_id = domain;
    recorder = std::make_unique<fb::BagRecorder>(path, ro);
    const double t0 = NowUs();
    while (recorder->status().topics.size() < 2 && NowUs() - t0 < 10e6)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::seconds(1));  // readers matched
  }
  std::atomic<bool> stop{false};
  std::thread camera([&] {
    sensor_msgs::msg::Image img;
    img.width(512);
    img.height(512);
    img.encoding("32FC1");
    img.step(512 * 4);
    img.data().assign(512 * 512 * 4, 0x3F);
    while (!stop) {
      image_pub->Publish(img);
      std::this_thread::sleep_for(std::chrono::milliseconds(33));
    }
  });
  fr::WallClock clock;
  std::vector<double> lateness;
  const int ticks = static_cast<int>(500 * seconds);
  lateness.reserve(static_cast<std::size_t>(ticks) + 16);
  std::atomic<int> n{0};
  fr::RealtimeOptions rt;
  rt.sched_fifo = true;
  footfall::msg::RobotState state;
  fr::PeriodicLoop loop(
      "bench_bag_500hz", 2'000'000,
      [&](const fr::TickInfo& info) {
        if (n.load() < ticks) lateness.push_back(static_cast<double>(info.now.ns - info.deadline.ns) * 1e-3);
        state_pub->Publish(state);
        n++;
      },
      &clock, rt);
  loop.Start();
  while (n.load() < ticks) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  loop.Stop();
  stop = true;
  camera.join();
  if (recorder) *status = recorder->Stop();
  ctx.Stop();
  ::unlink(path.c_str());
  lateness.resize(static_cast<std::size_t>(ticks));
  return lateness;
}

}  // namespace

int main(int argc, char** argv) {
  const auto args = footfall::bench::ParseBenchArgs(argc, argv, "MCAP record throughput of the graph's traffic");
  const double seconds = args.quick ? 1.0 : 3.0;
  const int runs = args.quick ? 2 : 5;

  // A few distinct payloads per stream (so compression cannot just see one sample), then
  // the schedule: every stream at its rate, merged in time order.
  std::mt19937 rng(5);
  std::vector<std::vector<std::vector<std::uint8_t>>> payloads;
  for (const auto& s : kTraffic) {
    payloads.emplace_back();
    for (int k = 0; k < 4; ++k) payloads.back().push_back(Payload(s, rng));
  }
  std::vector<Message> schedule;
  std::uint64_t raw_bytes = 0;
  for (std::size_t c = 0; c < std::size(kTraffic); ++c) {
    const auto n = static_cast<std::size_t>(kTraffic[c].rate_hz * seconds);
    for (std::size_t i = 0; i < n; ++i) {
      schedule.push_back({static_cast<std::uint16_t>(c + 1),
                          static_cast<std::uint64_t>(1e9 * static_cast<double>(i) / kTraffic[c].rate_hz),
                          &payloads[c][i % 4]});
      raw_bytes += kTraffic[c].bytes;
    }
  }
  std::stable_sort(schedule.begin(), schedule.end(), [](const Message& a, const Message& b) { return a.t_ns < b.t_ns; });

  footfall::bench::BenchReport report("bench_bag: MCAP writer, the default graph's traffic");
  const std::string setting = fmt::format("{:.0f} s of traffic, {} msgs, {:.1f} MB raw, 1 MiB chunks", seconds,
                                          schedule.size(), static_cast<double>(raw_bytes) * 1e-6);
  report.AddValue("traffic_raw_rate", static_cast<double>(raw_bytes) * 1e-6 / seconds, "MB/s", 1,
                  "the graph's DDS traffic per second of simulated time");
  report.AddValue("traffic_message_rate", static_cast<double>(schedule.size()) / seconds, "msgs/s", 1, "");
  const std::string path = fmt::format("/tmp/bench_bag_{}.mcap", getpid());
  for (auto c : {fb::Compression::kNone, fb::Compression::kLz4, fb::Compression::kZstd}) {
    if (!fb::CompressionAvailable(c)) continue;
    const std::string name = c == fb::Compression::kNone ? "none" : fb::CompressionName(c);
    std::vector<double> mbps, msgps, ratio, read_mbps;
    for (int run = 0; run < runs; ++run) {
      fb::McapWriterOptions o;
      o.compression = c;
      double t0 = 0, t1 = 0;
      {
        fb::McapWriter w(path, o);
        for (const auto& s : kTraffic) {
          const auto schema = w.AddSchema(s.type, "ros2idl", "");
          w.AddChannel(schema, s.topic, "cdr");
        }
        t0 = NowUs();
        for (std::size_t i = 0; i < schedule.size(); ++i)
          w.Write(schedule[i].channel, static_cast<std::uint32_t>(i), schedule[i].t_ns, schedule[i].t_ns,
                  schedule[i].data->data(), schedule[i].data->size());
        w.Close();
        t1 = NowUs();
        ratio.push_back(100.0 * static_cast<double>(w.stats().file_bytes) / static_cast<double>(raw_bytes));
      }
      const double s = (t1 - t0) * 1e-6;
      mbps.push_back(static_cast<double>(raw_bytes) * 1e-6 / s);
      msgps.push_back(static_cast<double>(schedule.size()) / s);
      // Reading back everything (decompress and CRC-check every chunk).
      const double r0 = NowUs();
      fb::McapReader reader(path);
      std::uint64_t n = 0;
      reader.Scan([&](const auto&, const auto&) { ++n; });
      const double r1 = NowUs();
      if (n != schedule.size()) {
        fmt::print(stderr, "bench_bag: read back {} of {} messages\n", n, schedule.size());
        return 1;
      }
      read_mbps.push_back(static_cast<double>(raw_bytes) * 1e-6 / ((r1 - r0) * 1e-6));
    }
    report.Add("record_" + name + "_throughput", mbps, "MB/s", setting + ", payload MB per wall second");
    report.Add("record_" + name + "_messages", msgps, "msgs/s", setting);
    report.Add("record_" + name + "_file_size", ratio, "% of raw", "file bytes / payload bytes");
    report.Add("read_" + name + "_throughput", read_mbps, "MB/s", "full scan, every chunk CRC-checked");
    report.AddValue("record_" + name + "_realtime_factor",
                    footfall::bench::Summarize(mbps).median / (static_cast<double>(raw_bytes) * 1e-6 / seconds), "x",
                    mbps.size(), "median throughput / the graph's traffic rate (> 1: keeps up on one core)");
  }
  ::unlink(path.c_str());

  const double live_s = args.quick ? 2.0 : 8.0;
  fb::BagRecorderStatus st;
  const auto without = LoopLateness(93, live_s, false, &st);
  const auto with = LoopLateness(93, live_s, true, &st);
  const std::string live = fmt::format("{:.0f} s: 500 Hz RobotState loop + 30 Hz 1 MiB images over DDS", live_s);
  report.Add("loop_lateness_without_recorder", without, "us", live);
  report.Add("loop_lateness_with_recorder", with, "us", live + ", a zstd BagRecorder on both topics");
  report.AddValue("live_recorded_messages", static_cast<double>(st.messages) / live_s, "msgs/s", 1,
                  fmt::format("received and written by the recorder, of 530 published ({} dropped in its queue)", st.dropped));
  report.AddValue("live_recorded_rate", static_cast<double>(st.bytes) * 1e-6 / live_s, "MB/s", 1,
                  "payload written by the recorder");
  return report.Finish(args);
}
