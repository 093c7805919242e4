// The Foxglove WebSocket protocol (subprotocol "foxglove.websocket.v1"), as its published
// specification (github.com/foxglove/ws-protocol, docs/spec.md) defines it: the server's
// JSON and binary messages this bridge sends, and the client's messages parsed and checked.
// No sockets here: FoxgloveServer moves the frames, these functions give them meaning.
//
// Binary integers are little-endian. A client frame that is not what the specification
// allows (not JSON, no "op", a field missing or of the wrong type, an unknown op or binary
// opcode, a short binary frame) throws ProtocolError: the server closes that client.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace footfall::bridge {

constexpr const char* kSubprotocol = "foxglove.websocket.v1";

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A channel the server advertises: one DDS topic.
struct ServerChannel {
  std::uint32_t id = 0;
  std::string topic;                 ///< "/planning/footsteps"
  std::string encoding = "cdr";      ///< how messages are encoded (ROS 2 CDR, with its 4-byte header)
  std::string schema_name;           ///< "footfall/msg/FootstepPlan"
  std::string schema;                ///< the schema text
  std::string schema_encoding = "ros2idl";
};

std::string ServerInfoJson(const std::string& name, bool client_publish, const std::string& session_id);
std::string AdvertiseJson(const std::vector<ServerChannel>& channels);
std::string UnadvertiseJson(const std::vector<std::uint32_t>& channel_ids);
/// level 0 info, 1 warning, 2 error.
std::string StatusJson(int level, const std::string& message);
/// Message Data (opcode 0x01): subscription id, timestamp (ns), payload.
std::vector<std::uint8_t> MessageDataFrame(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                           const std::uint8_t* payload, std::size_t size);

struct Subscribe {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  ///< (subscription id, channel id)
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct ClientChannel {
  std::uint32_t id = 0;
  std::string topic, encoding, schema_name;
};
struct ClientAdvertise {
  std::vector<ClientChannel> channels;
};
struct ClientUnadvertise {
  std::vector<std::uint32_t> channel_ids;
};
/// An op the specification defines but this server does not offer (parameters, services,
/// connection graph, assets): answered with an error status, not a reason to close.
struct UnsupportedOp {
  std::string op;
};
using ClientText = std::variant<Subscribe, Unsubscribe, ClientAdvertise, ClientUnadvertise, UnsupportedOp>;

/// Parses one text frame from a client. @throws ProtocolError saying what is wrong.
ClientText ParseClientText(const std::string& text);

/// Client Message Data (opcode 0x01): a client channel id and the payload (pointing into
/// the frame).
struct ClientMessageData {
  std::uint32_t channel_id = 0;
  const std::uint8_t* payload = nullptr;
  std::size_t size = 0;
};
/// Parses one binary frame from a client. @throws ProtocolError (empty, short, unknown
/// opcode, or a service call request, which this server does not offer).
ClientMessageData ParseClientBinary(const std::uint8_t* frame, std::size_t size);

}  // namespace footfall::bridge
