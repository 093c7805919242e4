// The Foxglove WebSocket protocol's messages: what the bridge sends, and every kind of
// client frame it must refuse (each with its reason).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "footfall/bridge/foxglove_protocol.hpp"

namespace fb = footfall::bridge;

namespace {

std::string ErrorOf(const std::string& text) {
  try {
    fb::ParseClientText(text);
  } catch (const fb::ProtocolError& e) {
    return e.what();
  }
  return "accepted";
}

std::string BinaryErrorOf(const std::vector<std::uint8_t>& frame) {
  try {
    fb::ParseClientBinary(frame.data(), frame.size());
  } catch (const fb::ProtocolError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(FoxgloveProtocol, MessageDataIsOpcodeSubscriptionTimestampPayloadLittleEndian) {
  const std::uint8_t payload[] = {0, 1, 0, 0, 42};
  const auto f = fb::MessageDataFrame(0x04030201u, 0x0807060504030201ull, payload, sizeof(payload));
  const std::vector<std::uint8_t> expected = {1, 1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8, 0, 1, 0, 0, 42};
  EXPECT_EQ(f, expected);
}

TEST(FoxgloveProtocol, ServerInfoAndAdvertiseCarryWhatTheSpecAsks) {
  auto info = nlohmann::json::parse(fb::ServerInfoJson("b", false, "s1"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_TRUE(info["capabilities"].empty());
  EXPECT_FALSE(info.contains("supportedEncodings"));
  info = nlohmann::json::parse(fb::ServerInfoJson("b", true, "s1"));
  EXPECT_EQ(info["capabilities"], nlohmann::json::array({"clientPublish"}));
  EXPECT_EQ(info["supportedEncodings"], nlohmann::json::array({"cdr"}));
  fb::ServerChannel c;
  c.id = 3;
  c.topic = "/planning/footsteps";
  c.schema_name = "footfall/msg/FootstepPlan";
  c.schema = "IDL text";
  const auto adv = nlohmann::json::parse(fb::AdvertiseJson({c}));
  EXPECT_EQ(adv["op"], "advertise");
  ASSERT_EQ(adv["channels"].size(), 1u);
  EXPECT_EQ(adv["channels"][0]["id"], 3);
  EXPECT_EQ(adv["channels"][0]["encoding"], "cdr");
  EXPECT_EQ(adv["channels"][0]["schemaEncoding"], "ros2idl");
  EXPECT_EQ(adv["channels"][0]["schemaName"], "footfall/msg/FootstepPlan");
}

TEST(FoxgloveProtocol, ParsesTheClientOpsItServes) {
  const auto s = fb::ParseClientText(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})");
  ASSERT_TRUE(std::holds_alternative<fb::Subscribe>(s));
  EXPECT_EQ(std::get<fb::Subscribe>(s).subscriptions, (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 3}, {1, 5}}));
  const auto u = fb::ParseClientText(R"({"op":"unsubscribe","subscriptionIds":[0,1]})");
  EXPECT_EQ(std::get<fb::Unsubscribe>(u).subscription_ids, (std::vector<std::uint32_t>{0, 1}));
  const auto a = fb::ParseClientText(
      R"({"op":"advertise","channels":[{"id":2,"topic":"/cmd","encoding":"cdr","schemaName":"footfall/msg/X"}]})");
  ASSERT_EQ(std::get<fb::ClientAdvertise>(a).channels.size(), 1u);
  EXPECT_EQ(std::get<fb::ClientAdvertise>(a).channels[0].topic, "/cmd");
  EXPECT_EQ(std::get<fb::UnsupportedOp>(fb::ParseClientText(R"({"op":"getParameters","parameterNames":[]})")).op,
            "getParameters");
  const std::vector<std::uint8_t> data = {1, 7, 0, 0, 0, 9, 9};
  const auto m = fb::ParseClientBinary(data.data(), data.size());
  EXPECT_EQ(m.channel_id, 7u);
  EXPECT_EQ(m.size, 2u);
}

TEST(FoxgloveProtocol, RefusesMalformedTextFramesWithTheReason) {
  EXPECT_EQ(ErrorOf("{not json").rfind("a text frame that is not JSON", 0), 0u);
  EXPECT_EQ(ErrorOf("[1,2]"), "a text frame that is not a JSON object");
  EXPECT_EQ(ErrorOf(R"({"subscriptions":[]})"), "a text frame: no field 'op'");
  EXPECT_EQ(ErrorOf(R"({"op":7})"), "a text frame: 'op' must be a string, got 7");
  EXPECT_EQ(ErrorOf(R"({"op":"dance"})"), "unknown op 'dance'");
  EXPECT_EQ(ErrorOf(R"({"op":"subscribe"})"), "subscribe: no field 'subscriptions'");
  EXPECT_EQ(ErrorOf(R"({"op":"subscribe","subscriptions":{}})"), "subscribe: 'subscriptions' must be an array");
  EXPECT_EQ(ErrorOf(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})"),
            "subscribe: 'id' must be an integer in [0, 2^32), got -1");
  EXPECT_EQ(ErrorOf(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":4294967296}]})"),
            "subscribe: 'channelId' must be an integer in [0, 2^32), got 4294967296");
  EXPECT_EQ(ErrorOf(R"({"op":"unsubscribe","subscriptionIds":["a"]})"), "unsubscribe: 'subscriptionIds' holds \"a\", not an id");
  EXPECT_EQ(ErrorOf(R"({"op":"advertise","channels":[{"id":1,"topic":"/x","encoding":"cdr"}]})"),
            "advertise: no field 'schemaName'");
}

TEST(FoxgloveProtocol, RefusesMalformedBinaryFramesWithTheReason) {
  EXPECT_EQ(BinaryErrorOf({}), "an empty binary frame");
  EXPECT_EQ(BinaryErrorOf({1, 2, 3}), "a client message data frame of 3 bytes (at least 5: opcode, channel id)");
  EXPECT_EQ(BinaryErrorOf({9, 0, 0, 0, 0}), "a binary frame with unknown opcode 0x09");
  EXPECT_EQ(BinaryErrorOf({2, 0, 0, 0, 0, 0, 0, 0, 0}), "a service call request (opcode 0x02): this server offers no services");
}
