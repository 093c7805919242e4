#include "footfall/bag/bag_player.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "footfall/bag/mcap_reader.hpp"
#include "footfall/bag/raw_dds.hpp"
#include "footfall/bag/ros2_conventions.hpp"

namespace footfall::bag {

BagPlayResult PlayBag(const std::string& path, const BagPlayerOptions& options, const std::atomic<bool>* stop,
                      const std::function<void(const std::string&)>& on_progress) {
  if (!(options.rate >= 0)) throw std::invalid_argument(fmt::format("bag play: rate {} must be >= 0", options.rate));
  if (options.writer_depth < 1) throw std::invalid_argument("bag play: writer depth must be >= 1");
  BagPlayResult result;
  McapReader reader(path);
  if (!reader.ReadSummary()) {
    // No summary: the channels are found by a first pass over the readable part.
    result.warnings.push_back(reader.summary_problem());
    reader.Scan([](const mcap::Channel&, const mcap::MessageView&) {}, true,
                [](const mcap::Channel&) { return false; });
  }
  for (const auto& t : options.topics) {
    const bool known = std::any_of(reader.channels().begin(), reader.channels().end(),
                                   [&](const auto& c) { return c.second.topic == t; });
    if (!known) throw std::invalid_argument(fmt::format("bag play: '{}' has no topic '{}'", path, t));
  }
  auto wanted = [&](const mcap::Channel& c) {
    return options.topics.empty() || std::find(options.topics.begin(), options.topics.end(), c.topic) != options.topics.end();
  };

  runtime::DdsOptions dds = options.dds;
  dds.participant_name = "footfall_bag_player";
  runtime::DdsParticipant participant(dds);
  std::map<std::uint16_t, std::unique_ptr<runtime::DdsWriter>> writers;
  for (const auto& [id, c] : reader.channels()) {
    if (!wanted(c)) continue;
    auto schema = reader.schemas().find(c.schema_id);
    if (c.message_encoding != "cdr" || schema == reader.schemas().end()) {
      result.warnings.push_back(fmt::format("{}: not played (encoding '{}', {})", c.topic, c.message_encoding,
                                            schema == reader.schemas().end() ? "no schema" : "schema " + schema->second.name));
      continue;
    }
    std::string dds_type;
    try {
      dds_type = DdsTypeName(schema->second.name);
    } catch (const std::invalid_argument& e) {
      result.warnings.push_back(fmt::format("{}: not played ({})", c.topic, e.what()));
      continue;
    }
    auto meta = c.metadata.find("offered_qos_profiles");
    const OfferedQos offered = PlaybackQos(meta == c.metadata.end() ? "" : meta->second);
    runtime::QosProfile qos;
    qos.reliability = offered.reliable ? runtime::Reliability::kReliable : runtime::Reliability::kBestEffort;
    qos.durability = offered.transient_local ? runtime::Durability::kTransientLocal : runtime::Durability::kVolatile;
    qos.depth = offered.transient_local ? std::max(1, offered.depth) : options.writer_depth;
    writers[id] = participant.CreateWriter(c.topic, dds_type, RawTypeFactory(dds_type), qos);
    result.topics.push_back(c.topic);
  }

  const auto start_wait = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start_wait).count() <
         options.wait_for_readers_s) {
    if (stop && *stop) break;
    const bool all = std::all_of(writers.begin(), writers.end(), [&](const auto& w) {
      return w.second->remote_readers() >= options.readers_per_topic;
    });
    if (all) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  RawSample sample;
  bool first = true;
  std::uint64_t first_log = 0, last_log = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  struct Stop {};
  try {
    const McapScanResult scan = reader.Scan(
        [&](const mcap::Channel& c, const mcap::MessageView& m) {
          if (stop && *stop) throw Stop{};
          auto w = writers.find(c.id);
          if (w == writers.end()) return;
          if (first) {
            first_log = m.log_time;
            first = false;
          }
          last_log = std::max(last_log, m.log_time);
          if (options.rate > 0 && m.log_time > first_log) {
            const auto due = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                         std::chrono::duration<double, std::nano>(
                                             static_cast<double>(m.log_time - first_log) / options.rate));
            while (std::chrono::steady_clock::now() < due) {
              if (stop && *stop) throw Stop{};
              std::this_thread::sleep_until(std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
            }
          }
          sample.assign(m.data, m.data + m.size);
          if (w->second->Write(&sample)) ++result.published;
          else ++result.failed_writes;
          if (on_progress) on_progress(c.topic);
        },
        true, wanted);
    if (scan.truncation) result.warnings.push_back(scan.truncation->what());
  } catch (const Stop&) {
    result.warnings.push_back("stopped before the end");
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!(stop && *stop)) std::this_thread::sleep_for(std::chrono::duration<double>(options.linger_s));
  result.bag_s = first ? 0.0 : static_cast<double>(last_log - first_log) * 1e-9;
  return result;
}

}  // namespace footfall::bag
