#include "footfall/bag/bag_info.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "footfall/bag/lockstep_recorder.hpp"
#include "footfall/bag/mcap_reader.hpp"

namespace footfall::bag {

BagInfo ReadBagInfo(const std::string& path) {
  McapReader reader(path);
  BagInfo info;
  info.path = path;
  info.file_bytes = reader.file_size();
  info.profile = reader.header().profile;
  info.library = reader.header().library;
  std::map<std::uint16_t, std::uint64_t> counts;
  if (reader.ReadSummary() && reader.statistics()) {
    info.from_summary = true;
    const auto& s = *reader.statistics();
    info.messages = s.message_count;
    info.start_ns = s.message_start_time;
    info.end_ns = s.message_end_time;
    counts = s.channel_message_counts;
    info.chunks = reader.chunk_indexes().size();
    for (const auto& ci : reader.chunk_indexes()) {
      ++info.chunk_compression[ci.compression];
      info.compressed_bytes += ci.compressed_size;
      info.uncompressed_bytes += ci.uncompressed_size;
    }
  } else {
    info.summary_problem = reader.summary_problem().empty() ? "the summary has no Statistics record"
                                                            : reader.summary_problem();
    bool first = true;
    const McapScanResult scan = reader.Scan(
        [&](const mcap::Channel& c, const mcap::MessageView& m) {
          ++counts[c.id];
          if (first || m.log_time < info.start_ns) info.start_ns = m.log_time;
          info.end_ns = std::max(info.end_ns, m.log_time);
          first = false;
        },
        true);
    info.messages = scan.messages;
    info.chunks = scan.chunks;
    info.chunk_compression = scan.chunk_compression;
    info.compressed_bytes = scan.compressed_bytes;
    info.uncompressed_bytes = scan.uncompressed_bytes;
    if (scan.truncation) info.truncation = scan.truncation->what();
  }
  for (const auto& [id, c] : reader.channels()) {
    BagChannelInfo ch;
    ch.id = id;
    ch.topic = c.topic;
    ch.message_encoding = c.message_encoding;
    auto s = reader.schemas().find(c.schema_id);
    if (s != reader.schemas().end()) {
      ch.type = s->second.name;
      ch.schema_encoding = s->second.encoding;
    }
    auto n = counts.find(id);
    ch.messages = n == counts.end() ? 0 : n->second;
    if (auto pub = c.metadata.find(kPublisherMetadataKey); pub != c.metadata.end()) ch.publisher = pub->second;
    info.channels.push_back(std::move(ch));
  }
  return info;
}

std::string FormatBagInfo(const BagInfo& info) {
  std::string out;
  const double duration = info.messages ? static_cast<double>(info.end_ns - info.start_ns) * 1e-9 : 0.0;
  out += fmt::format("Files:             {}\n", info.path);
  const double kib = static_cast<double>(info.file_bytes) / 1024.0;
  out += fmt::format("Bag size:          {} ({} bytes)\n",
                     kib < 1024 ? fmt::format("{:.1f} KiB", kib) : fmt::format("{:.1f} MiB", kib / 1024.0), info.file_bytes);
  out += fmt::format("Storage id:        mcap (profile '{}', written by '{}')\n", info.profile, info.library);
  out += fmt::format("Duration:          {:.3f} s\n", duration);
  out += fmt::format("Start:             {:.9f}\n", static_cast<double>(info.start_ns) * 1e-9);
  out += fmt::format("End:               {:.9f}\n", static_cast<double>(info.end_ns) * 1e-9);
  out += fmt::format("Messages:          {}\n", info.messages);
  std::string compression;
  for (const auto& [name, n] : info.chunk_compression)
    compression += fmt::format("{}{} x{}", compression.empty() ? "" : ", ", name.empty() ? "none" : name, n);
  out += fmt::format("Chunks:            {}{}\n", info.chunks, compression.empty() ? "" : " (" + compression + ")");
  if (info.uncompressed_bytes > 0)
    out += fmt::format("Chunk data:        {} bytes stored, {} uncompressed ({:.1f} %)\n", info.compressed_bytes,
                       info.uncompressed_bytes,
                       100.0 * static_cast<double>(info.compressed_bytes) / static_cast<double>(info.uncompressed_bytes));
  std::size_t width = 0, twidth = 0;
  for (const auto& c : info.channels) {
    width = std::max(width, c.topic.size());
    twidth = std::max(twidth, c.type.size());
  }
  std::set<std::string> topics;
  for (const auto& c : info.channels) topics.insert(c.topic);
  // A lock-step recording has a channel per topic and publishing component.
  if (topics.size() == info.channels.size())
    out += fmt::format("Topic information: {} topics\n", info.channels.size());
  else
    out += fmt::format("Topic information: {} topics on {} channels\n", topics.size(), info.channels.size());
  for (const auto& c : info.channels)
    out += fmt::format("  Topic: {:<{}} | Type: {:<{}} | Count: {:>8} | Serialization: {}{}{}\n", c.topic, width,
                       c.type.empty() ? "(no schema)" : c.type, std::max<std::size_t>(twidth, 11), c.messages,
                       c.message_encoding, c.schema_encoding.empty() ? "" : " (schema " + c.schema_encoding + ")",
                       !c.publisher ? "" : " | Published by: " + (c.publisher->empty() ? std::string("(lock-step driver)") : *c.publisher));
  if (!info.from_summary) {
    out += fmt::format("Summary:           none: {}\n", info.summary_problem);
    out += "                   the counts above come from reading the file's complete records;\n"
           "                   `footfall bag recover IN OUT` writes a copy with a summary\n";
  }
  if (!info.truncation.empty()) out += fmt::format("Readable up to:    {}\n", info.truncation);
  return out;
}

}  // namespace footfall::bag
