#include "footfall/bag/lockstep_player.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <set>

#include "footfall/bag/lockstep_recorder.hpp"
#include "footfall/bag/mcap_reader.hpp"
#include "footfall/bag/replay_compare.hpp"
#include "footfall/bag/ros2_conventions.hpp"
#include "footfall/bag/typed_cdr.hpp"
#include "footfall/runtime/container.hpp"
#include "footfall/runtime/launch_config.hpp"

namespace footfall::bag {

namespace fr = footfall::runtime;

namespace {

constexpr const char* kClockTopic = "/clock";

// Publishes recorded samples into the graph's process, one publisher per input channel,
// from the player's (the lock-step driver's) thread.
class Injector : public fr::Component {
 public:
  explicit Injector(const fr::ComponentOptions& o) : Component(o) {}

  /// A publisher of `dds_type` on `topic`; false if Footfall has no such type.
  bool Add(std::uint16_t channel, const std::string& topic, const std::string& dds_type, bool latched) {
    return VisitMessageType(dds_type, [&](auto* type) {
      using T = std::remove_pointer_t<decltype(type)>;
      fr::QosProfile qos = latched ? fr::QosProfile::Latched() : fr::QosProfile::Reliable(10);
      auto pub = create_publisher<T>(topic, qos.IntraProcessOnly(), 4);
      deliver_[channel] = [pub](const std::uint8_t* data, std::size_t size) {
        auto msg = std::make_shared<T>();
        if (!FromCdr(data, size, msg.get())) return false;
        pub->Publish(std::shared_ptr<const T>(std::move(msg)));
        return true;
      };
    });
  }
  bool Deliver(std::uint16_t channel, const std::uint8_t* data, std::size_t size) { return deliver_.at(channel)(data, size); }
  bool Has(std::uint16_t channel) const { return deliver_.count(channel) > 0; }

 private:
  std::map<std::uint16_t, std::function<bool(const std::uint8_t*, std::size_t)>> deliver_;
};

// The recorded and replayed samples of one output topic, compared pair by pair in order.
struct OutputTrack {
  LockstepOutputReport report;
  std::string dds_type;
  std::deque<RawSample> recorded, replayed;  // masked, waiting for their partner
  void Match() {
    while (!recorded.empty() && !replayed.empty()) {
      const long at = FirstDifference(recorded.front(), replayed.front());
      const std::uint64_t k = report.identical + (report.first_mismatch.empty() ? 0 : 1);
      if (at < 0) {
        ++report.identical;
      } else if (report.first_mismatch.empty()) {
        report.first_mismatch = fmt::format("sample {} differs at byte {} ({} bytes recorded, {} replayed)", k, at,
                                            recorded.front().size(), replayed.front().size());
      }
      recorded.pop_front();
      replayed.pop_front();
    }
  }
};

std::uint64_t ClockNs(const std::uint8_t* data, std::size_t size) {
  rosgraph_msgs::msg::Clock c;
  if (!FromCdr(data, size, &c)) throw std::invalid_argument("bag play --lockstep: a /clock sample does not decode");
  return static_cast<std::uint64_t>(c.clock().sec()) * 1000000000ull + c.clock().nanosec();
}

}  // namespace

LockstepPlayResult PlayBagLockstep(const std::string& path, const LockstepPlayOptions& options, const std::atomic<bool>* stop) {
  LockstepPlayResult result;
  McapReader reader(path);
  if (!reader.ReadSummary()) {
    result.warnings.push_back(reader.summary_problem());
    reader.Scan([](const mcap::Channel&, const mcap::MessageView&) {}, true, [](const mcap::Channel&) { return false; });
  }
  for (const auto& t : options.topics) {
    const bool known = std::any_of(reader.channels().begin(), reader.channels().end(),
                                   [&](const auto& c) { return c.second.topic == t; });
    if (!known) throw std::invalid_argument(fmt::format("bag play --lockstep: '{}' has no topic '{}'", path, t));
  }

  // The graph as `footfall scenario` runs it in lock step: one thread, simulated time, no
  // DDS (nothing outside can disturb the order; the outputs go to a file).
  fr::LaunchConfig cfg = fr::LoadLaunchConfig(options.graph_path, options.args);
  cfg.clock = fr::ClockType::kSimulated;
  for (auto& c : cfg.containers) c.threads = 0;
  cfg.dds_enabled = false;
  std::set<std::string> components;
  for (const auto& c : cfg.containers)
    for (const auto& n : c.nodes) components.insert(n.name);
  fr::Graph graph(cfg);
  fr::Context& context = graph.context();
  fr::SimClock* clock = context.sim_clock();
  std::map<std::string, std::string> subscribed;  // topic -> DDS type, what the graph listens to
  std::map<std::string, std::string> graph_types;
  for (const auto& t : context.Topics()) {
    graph_types[t.name] = t.dds_type_name;
    if (t.local_subscriptions > 0) subscribed[t.name] = t.dds_type_name;
  }

  // Which recorded channel is what: a lock-step recording names each channel's publisher.
  result.exact = !reader.channels().empty() &&
                 std::all_of(reader.channels().begin(), reader.channels().end(),
                             [](const auto& c) { return c.second.metadata.count(kPublisherMetadataKey) > 0; });
  if (!result.exact && options.topics.empty())
    throw std::invalid_argument(fmt::format(
        "bag play --lockstep: '{}' was not recorded in lock step (no channel says which component published it): name the "
        "inputs with --topics; it then plays in file order and nothing is compared",
        path));
  fr::ComponentOptions io;
  io.context = &context;
  io.name = "bag_lockstep_player";
  Injector injector(io);
  std::map<std::uint16_t, std::string> output_channels;  // channel -> topic
  std::map<std::string, OutputTrack> tracks;
  std::uint16_t clock_channel = 0;
  for (const auto& [id, c] : reader.channels()) {
    auto schema = reader.schemas().find(c.schema_id);
    std::string dds_type;
    if (schema != reader.schemas().end()) {
      try {
        dds_type = DdsTypeName(schema->second.name);
      } catch (const std::invalid_argument&) {
      }
    }
    if (c.topic == kClockTopic) clock_channel = id;
    auto pub = c.metadata.find(kPublisherMetadataKey);
    const bool output = result.exact && pub != c.metadata.end() && components.count(pub->second) > 0;
    if (output) {
      output_channels[id] = c.topic;
      OutputTrack& tr = tracks[c.topic];
      tr.report.topic = c.topic;
      tr.report.ros_type = schema == reader.schemas().end() ? "" : schema->second.name;
      tr.dds_type = dds_type;
      continue;
    }
    const bool wanted = options.topics.empty()
                            ? subscribed.count(c.topic) > 0
                            : std::find(options.topics.begin(), options.topics.end(), c.topic) != options.topics.end();
    if (!wanted) continue;
    if (c.message_encoding != "cdr" || dds_type.empty()) {
      result.warnings.push_back(fmt::format("{}: not delivered (encoding '{}', schema '{}')", c.topic, c.message_encoding,
                                            schema == reader.schemas().end() ? "" : schema->second.name));
      continue;
    }
    auto g = graph_types.find(c.topic);
    if (g != graph_types.end() && g->second != dds_type)
      throw std::invalid_argument(fmt::format("bag play --lockstep: {} is {} in the bag but {} in {}", c.topic,
                                              RosTypeName(dds_type), RosTypeName(g->second), options.graph_path));
    auto meta = c.metadata.find("offered_qos_profiles");
    const bool latched = PlaybackQos(meta == c.metadata.end() ? "" : meta->second).transient_local;
    if (!injector.Add(id, c.topic, dds_type, latched)) {
      result.warnings.push_back(fmt::format("{}: not delivered (type {} is not one of Footfall's)", c.topic, RosTypeName(dds_type)));
      continue;
    }
    result.inputs.push_back(c.topic);
  }
  if (result.exact && clock_channel == 0) throw std::invalid_argument("bag play --lockstep: '" + path + "' has no /clock");

  // What the graph's own components publish: compared, and recorded when asked.
  std::unique_ptr<LockstepRecorder> out;
  if (!options.output_path.empty()) out = std::make_unique<LockstepRecorder>(options.output_path, options.writer);
  std::map<std::string, std::uint64_t> produced, expected;
  GraphTap tap(&context, "bag_lockstep_outputs", [&](const TappedSample& s) {
    if (components.count(s.publisher) == 0) return;  // the player's own deliveries
    ++produced[s.topic];
    if (out) out->Write(s);
    auto tr = tracks.find(s.topic);
    if (tr == tracks.end()) {
      // Published here but never in the recording: reported, with nothing to compare.
      OutputTrack& t = tracks[s.topic];
      t.report.topic = s.topic;
      t.report.ros_type = RosTypeName(s.dds_type);
      t.dds_type = s.dds_type;
      tr = tracks.find(s.topic);
    }
    ++tr->second.report.replayed;
    tr->second.replayed.push_back(MaskWallClockFields(s.dds_type, s.cdr.data(), s.cdr.size()));
    tr->second.Match();
  });

  fr::CallbackExecutor& executor = context.executor();
  graph.Start();
  const auto wall0 = std::chrono::steady_clock::now();
  bool first_clock = true;
  std::uint64_t clock0 = 0, clock_last = 0;
  struct Stop {};
  try {
    const McapScanResult scan = reader.Scan(
        [&](const mcap::Channel& c, const mcap::MessageView& m) {
          if (stop && *stop) throw Stop{};
          if (c.id == clock_channel && clock != nullptr) {
            // The recorded period is over: everything it set off runs before time moves.
            executor.RunUntilIdle();
            // A lock-step recording stamps each sample with the SimClock's own integer.
            const std::uint64_t t = result.exact ? m.log_time : ClockNs(m.data, m.size);
            const fr::Time now = clock->Now();
            if (static_cast<std::int64_t>(t) > now.ns) {
              clock->Advance(fr::Time{static_cast<std::int64_t>(t)});
            } else if (static_cast<std::int64_t>(t) < now.ns) {
              clock->Reset(fr::Time{static_cast<std::int64_t>(t)});  // a new trial: the components start again
              ++result.clock_resets;
            }
            ++result.clock_steps;
            if (first_clock) clock0 = t;
            first_clock = false;
            clock_last = t;
          }
          auto o = output_channels.find(c.id);
          if (o != output_channels.end()) {
            OutputTrack& tr = tracks[o->second];
            ++tr.report.recorded;
            tr.recorded.push_back(MaskWallClockFields(tr.dds_type, m.data, m.size));
            tr.Match();
            // The recorded graph had published this by now: so must this one, no sooner.
            const std::uint64_t want = ++expected[o->second];
            while (produced[o->second] < want && executor.RunUntilIdle(1) > 0) {
            }
            return;
          }
          if (!injector.Has(c.id)) return;
          if (!injector.Deliver(c.id, m.data, m.size)) {
            result.warnings.push_back(fmt::format("{}: a sample that does not decode was skipped", c.topic));
            return;
          }
          ++result.delivered;
          // Without the recorded outputs to pace it, each input is handled before the next.
          if (!result.exact) executor.RunUntilIdle();
        },
        true);
    if (scan.truncation) result.warnings.push_back(scan.truncation->what());
  } catch (const Stop&) {
    result.warnings.push_back("stopped before the end");
  }
  executor.RunUntilIdle();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  result.sim_s = static_cast<double>(clock_last - clock0) * 1e-9;
  graph.Stop();
  if (out) out->Close();
  for (auto& [topic, tr] : tracks) {
    if (tr.report.replayed == 0 && tr.report.recorded == 0) continue;
    result.outputs.push_back(tr.report);
  }
  return result;
}

std::string FormatLockstepResult(const LockstepPlayResult& r) {
  std::string s;
  for (const auto& o : r.outputs) {
    s += fmt::format("  {:<24} {:<32} recorded {:>6}  replayed {:>6}  identical {:>6}{}\n", o.topic, o.ros_type, o.recorded,
                     o.replayed, o.identical, o.first_mismatch.empty() ? "" : "  first mismatch: " + o.first_mismatch);
  }
  return s;
}

}  // namespace footfall::bag
