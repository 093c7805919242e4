#include "footfall/bridge/foxglove_protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

namespace footfall::bridge {
namespace {

using nlohmann::json;

void PutLe(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint32_t GetLe32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
         static_cast<std::uint32_t>(p[3]) << 24;
}

const json& Field(const json& j, const char* name, const std::string& where) {
  auto it = j.find(name);
  if (it == j.end()) throw ProtocolError(fmt::format("{}: no field '{}'", where, name));
  return *it;
}

std::uint32_t Id(const json& j, const char* name, const std::string& where) {
  const json& v = Field(j, name, where);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
    throw ProtocolError(fmt::format("{}: '{}' must be an integer in [0, 2^32), got {}", where, name, v.dump()));
  return v.get<std::uint32_t>();
}

std::string Text(const json& j, const char* name, const std::string& where) {
  const json& v = Field(j, name, where);
  if (!v.is_string()) throw ProtocolError(fmt::format("{}: '{}' must be a string, got {}", where, name, v.dump()));
  return v.get<std::string>();
}

const json& Array(const json& j, const char* name, const std::string& where) {
  const json& v = Field(j, name, where);
  if (!v.is_array()) throw ProtocolError(fmt::format("{}: '{}' must be an array", where, name));
  return v;
}

std::vector<std::uint32_t> Ids(const json& j, const char* name, const std::string& op) {
  std::vector<std::uint32_t> ids;
  for (const auto& v : Array(j, name, op)) {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
      throw ProtocolError(fmt::format("{}: '{}' holds {}, not an id", op, name, v.dump()));
    ids.push_back(v.get<std::uint32_t>());
  }
  return ids;
}

}  // namespace

std::string ServerInfoJson(const std::string& name, bool client_publish, const std::string& session_id) {
  json j = {{"op", "serverInfo"}, {"name", name}, {"capabilities", json::array()}, {"sessionId", session_id}};
  if (client_publish) {
    j["capabilities"].push_back("clientPublish");
    j["supportedEncodings"] = {"cdr"};
  }
  return j.dump();
}

std::string AdvertiseJson(const std::vector<ServerChannel>& channels) {
  json list = json::array();
  for (const auto& c : channels)
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string UnadvertiseJson(const std::vector<std::uint32_t>& channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", channel_ids}}.dump();
}

std::string StatusJson(int level, const std::string& message) {
  return json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

std::vector<std::uint8_t> MessageDataFrame(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                           const std::uint8_t* payload, std::size_t size) {
  std::vector<std::uint8_t> out;
  out.reserve(13 + size);
  out.push_back(0x01);
  PutLe(out, subscription_id, 4);
  PutLe(out, timestamp_ns, 8);
  out.insert(out.end(), payload, payload + size);
  return out;
}

ClientText ParseClientText(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw ProtocolError(fmt::format("a text frame that is not JSON ({})", e.what()));
  }
  if (!j.is_object()) throw ProtocolError("a text frame that is not a JSON object");
  const std::string op = Text(j, "op", "a text frame");
  if (op == "subscribe") {
    Subscribe s;
    for (const auto& e : Array(j, "subscriptions", op)) {
      if (!e.is_object()) throw ProtocolError("subscribe: a subscription that is not an object");
      s.subscriptions.emplace_back(Id(e, "id", op), Id(e, "channelId", op));
    }
    return s;
  }
  if (op == "unsubscribe") return Unsubscribe{Ids(j, "subscriptionIds", op)};
  if (op == "advertise") {
    ClientAdvertise a;
    for (const auto& e : Array(j, "channels", op)) {
      if (!e.is_object()) throw ProtocolError("advertise: a channel that is not an object");
      a.channels.push_back({Id(e, "id", op), Text(e, "topic", op), Text(e, "encoding", op), Text(e, "schemaName", op)});
    }
    return a;
  }
  if (op == "unadvertise") return ClientUnadvertise{Ids(j, "channelIds", op)};
  static const char* kOffered[] = {"getParameters",           "setParameters",
                                   "subscribeParameterUpdates", "unsubscribeParameterUpdates",
                                   "subscribeConnectionGraph",  "unsubscribeConnectionGraph",
                                   "fetchAsset"};
  if (std::find_if(std::begin(kOffered), std::end(kOffered), [&](const char* o) { return op == o; }) != std::end(kOffered))
    return UnsupportedOp{op};
  throw ProtocolError(fmt::format("unknown op '{}'", op));
}

ClientMessageData ParseClientBinary(const std::uint8_t* frame, std::size_t size) {
  if (size == 0) throw ProtocolError("an empty binary frame");
  if (frame[0] == 0x02) throw ProtocolError("a service call request (opcode 0x02): this server offers no services");
  if (frame[0] != 0x01) throw ProtocolError(fmt::format("a binary frame with unknown opcode 0x{:02x}", frame[0]));
  if (size < 5) throw ProtocolError(fmt::format("a client message data frame of {} bytes (at least 5: opcode, channel id)", size));
  return {GetLe32(frame + 1), frame + 5, size - 5};
}

}  // namespace footfall::bridge
