#include "footfall/bag/bag_recover.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "footfall/bag/mcap_reader.hpp"

namespace footfall::bag {

BagRecoverResult RecoverBag(const std::string& in, const std::string& out, McapWriterOptions options) {
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && std::filesystem::equivalent(in, out, ec))
    throw std::invalid_argument(fmt::format("bag recover: input and output are the same file '{}'", in));
  McapReader reader(in);
  options.profile = reader.header().profile;
  BagRecoverResult result;
  McapWriter writer(out, options);
  // Old ids to new: the writer numbers schemas and channels itself.
  std::map<std::uint16_t, std::uint16_t> schema_ids, channel_ids;
  auto channel_for = [&](const mcap::Channel& c) {
    auto it = channel_ids.find(c.id);
    if (it != channel_ids.end()) return it->second;
    std::uint16_t schema = 0;
    if (c.schema_id != 0) {
      auto s = schema_ids.find(c.schema_id);
      if (s == schema_ids.end()) {
        const auto& src = reader.schemas().at(c.schema_id);
        s = schema_ids.emplace(c.schema_id, writer.AddSchema(src.name, src.encoding, src.data)).first;
      }
      schema = s->second;
    }
    return channel_ids[c.id] = writer.AddChannel(schema, c.topic, c.message_encoding, c.metadata);
  };
  const McapScanResult scan = reader.Scan(
      [&](const mcap::Channel& c, const mcap::MessageView& m) {
        writer.Write(channel_for(c), m.sequence, m.log_time, m.publish_time, m.data, m.size);
      },
      true);
  // Channels that never got a message are kept too.
  for (const auto& [id, c] : reader.channels()) channel_for(c);
  writer.Close();
  result.messages = scan.messages;
  result.chunks_read = scan.chunks;
  result.channels = channel_ids.size();
  if (scan.truncation) result.truncation = scan.truncation->what();
  return result;
}

}  // namespace footfall::bag
