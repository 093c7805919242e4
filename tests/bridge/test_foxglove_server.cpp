// The bridge's WebSocket server with a plain Beast client: the handshake, advertise,
// subscribe and forward, and the refusals (no subprotocol, malformed frames, publishing
// clients), and a slow client that skips messages instead of holding the publisher.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <condition_variable>
#include <nlohmann/json.hpp>

#include "footfall/bridge/foxglove_server.hpp"

namespace fb = footfall::bridge;
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

class Client {
 public:
  explicit Client(std::uint16_t port, bool subprotocol = true) : ws_(io_) {
    tcp::resolver resolver(io_);
    asio::connect(ws_.next_layer(), resolver.resolve("127.0.0.1", std::to_string(port)));
    if (subprotocol)
      ws_.set_option(websocket::stream_base::decorator([](websocket::request_type& req) {
        req.set(beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
      }));
    ws_.handshake(response_, "127.0.0.1", "/");
  }
  std::string selected() const { return std::string(response_[beast::http::field::sec_websocket_protocol]); }
  void SendText(const std::string& s) {
    ws_.text(true);
    ws_.write(asio::buffer(s));
  }
  void SendBinary(const std::vector<std::uint8_t>& b) {
    ws_.binary(true);
    ws_.write(asio::buffer(b));
  }
  // The next frame: text as JSON, binary as bytes. Throws beast::system_error when closed.
  bool Read(nlohmann::json* text, std::vector<std::uint8_t>* binary) {
    beast::flat_buffer b;
    ws_.read(b);
    const auto* p = static_cast<const std::uint8_t*>(b.cdata().data());
    if (ws_.got_text()) {
      *text = nlohmann::json::parse(std::string(reinterpret_cast<const char*>(p), b.size()));
      return true;
    }
    binary->assign(p, p + b.size());
    return false;
  }
  nlohmann::json ReadText() {
    nlohmann::json j;
    std::vector<std::uint8_t> bin;
    while (!Read(&j, &bin)) {
    }
    return j;
  }
  // Reads until the server closes; returns its close code.
  int ReadUntilClosed() {
    try {
      for (;;) {
        nlohmann::json j;
        std::vector<std::uint8_t> bin;
        Read(&j, &bin);
      }
    } catch (const beast::system_error& e) {
      EXPECT_EQ(e.code(), websocket::error::closed) << e.what();
    }
    reason_ = ws_.reason().reason.c_str();
    return ws_.reason().code;
  }
  const std::string& reason() const { return reason_; }
  // A frame whose answer proves every frame before it was handled.
  void Sync() {
    SendText(R"({"op":"getParameters","parameterNames":[]})");
    for (;;) {
      const auto j = ReadText();
      if (j["op"] == "status" && j["message"].get<std::string>().find("getParameters") != std::string::npos) return;
    }
  }

 private:
  asio::io_context io_;
  websocket::stream<tcp::socket> ws_;
  websocket::response_type response_;
  std::string reason_;
};

fb::FoxgloveServerOptions AnyPort() {
  fb::FoxgloveServerOptions o;
  o.address = "127.0.0.1";
  o.port = 0;
  return o;
}

fb::ServerChannel Channel(const std::string& topic) {
  fb::ServerChannel c;
  c.topic = topic;
  c.schema_name = "footfall/msg/FootstepPlan";
  c.schema = "module footfall { module msg { struct FootstepPlan { uint32 x; }; }; };";
  return c;
}

}  // namespace

TEST(FoxgloveServer, RefusesAHandshakeWithoutItsSubprotocol) {
  fb::FoxgloveServer server(AnyPort());
  EXPECT_THROW(Client(server.port(), false), beast::system_error);
}

TEST(FoxgloveServer, AdvertisesSubscribesAndForwardsTheBytes) {
  fb::FoxgloveServer server(AnyPort());
  const auto id = server.AddChannel(Channel("/planning/footsteps"));
  Client c(server.port());
  EXPECT_EQ(c.selected(), "foxglove.websocket.v1");
  const auto info = c.ReadText();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_TRUE(info["capabilities"].empty()) << "client publishing must be off by default";
  const auto adv = c.ReadText();
  ASSERT_EQ(adv["op"], "advertise");
  ASSERT_EQ(adv["channels"].size(), 1u);
  EXPECT_EQ(adv["channels"][0]["id"], id);
  EXPECT_EQ(adv["channels"][0]["topic"], "/planning/footsteps");
  // A channel added later is advertised to connected clients too.
  const auto later = server.AddChannel(Channel("/later"));
  EXPECT_EQ(c.ReadText()["channels"][0]["id"], later);

  c.SendText(nlohmann::json{{"op", "subscribe"}, {"subscriptions", {{{"id", 7}, {"channelId", id}}}}}.dump());
  c.Sync();
  const std::vector<std::uint8_t> payload = {0, 1, 0, 0, 0xde, 0xad};
  server.Publish(later, 5, payload.data(), payload.size());  // not subscribed: not sent
  server.Publish(id, 123456789, payload.data(), payload.size());
  nlohmann::json j;
  std::vector<std::uint8_t> frame;
  ASSERT_FALSE(c.Read(&j, &frame)) << j.dump();
  EXPECT_EQ(frame, fb::MessageDataFrame(7, 123456789, payload.data(), payload.size()));

  // Subscribing to a missing channel, or reusing an id, is answered with a warning.
  c.SendText(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":2},{"id":8,"channelId":99}]})");
  EXPECT_EQ(c.ReadText()["message"], "subscription 7: the id is in use");
  EXPECT_EQ(c.ReadText()["message"], "subscription 8: no channel 99");
}

TEST(FoxgloveServer, ClosesAClientSendingMalformedFrames) {
  fb::FoxgloveServer server(AnyPort());
  for (const std::string bad : {"{not json", R"({"op":"dance"})", R"({"op":"subscribe","subscriptions":[{"id":"x"}]})"}) {
    Client c(server.port());
    c.SendText(bad);
    EXPECT_EQ(c.ReadUntilClosed(), websocket::close_code::policy_error) << bad;
  }
  Client c(server.port());
  c.SendBinary({9, 0, 0, 0, 0});
  EXPECT_EQ(c.ReadUntilClosed(), websocket::close_code::policy_error);
  EXPECT_EQ(c.reason(), "a binary frame with unknown opcode 0x09");
  EXPECT_EQ(server.stats().closed_malformed, 4u);
  // The server still serves others.
  Client ok(server.port());
  EXPECT_EQ(ok.ReadText()["op"], "serverInfo");
}

TEST(FoxgloveServer, RefusesClientPublishingUnlessTheTopicIsAllowed) {
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> got;
  auto handler = [&](const fb::ClientChannel& ch, const std::uint8_t* d, std::size_t n) {
    std::lock_guard<std::mutex> lock(m);
    got.emplace_back(ch.topic, std::vector<std::uint8_t>(d, d + n));
    cv.notify_all();
  };
  const std::string advertise = R"({"op":"advertise","channels":[{"id":3,"topic":"/cmd","encoding":"cdr","schemaName":"footfall/msg/X"}]})";
  {
    fb::FoxgloveServer server(AnyPort(), handler);
    Client c(server.port());
    c.ReadText();
    c.ReadText();
    c.SendText(advertise);
    const auto status = c.ReadText();
    EXPECT_EQ(status["level"], 2);
    EXPECT_EQ(status["message"].get<std::string>().rfind("client publishing refused on /cmd", 0), 0u) << status.dump();
    c.SendBinary({1, 3, 0, 0, 0, 0, 1, 0, 0});
    EXPECT_EQ(c.ReadUntilClosed(), websocket::close_code::policy_error);
    EXPECT_EQ(c.reason(), "message data on client channel 3, which is not advertised (or was refused)");
  }
  auto o = AnyPort();
  o.client_publish_topics = {"/cmd"};
  fb::FoxgloveServer server(o, handler);
  Client c(server.port());
  EXPECT_EQ(c.ReadText()["capabilities"], nlohmann::json::array({"clientPublish"}));
  c.ReadText();
  c.SendText(R"({"op":"advertise","channels":[{"id":4,"topic":"/other","encoding":"cdr","schemaName":"footfall/msg/X"}]})");
  EXPECT_EQ(c.ReadText()["message"].get<std::string>().rfind("client publishing refused on /other", 0), 0u);
  c.SendText(advertise);
  c.SendBinary({1, 3, 0, 0, 0, 0, 1, 0, 0, 42});
  std::unique_lock<std::mutex> lock(m);
  ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return !got.empty(); }));
  EXPECT_EQ(got[0].first, "/cmd");
  EXPECT_EQ(got[0].second, (std::vector<std::uint8_t>{0, 1, 0, 0, 42}));
}

// A client that stops reading: the server's queue for it stays bounded, Publish returns at
// once each time (the loop below would block otherwise), the oldest messages are dropped,
// and once the client reads again it gets the newest message last, in order.
TEST(FoxgloveServer, ASlowClientSkipsMessagesInsteadOfHoldingThePublisher) {
  auto o = AnyPort();
  o.max_queue_messages = 4;
  fb::FoxgloveServer server(o);
  const auto id = server.AddChannel(Channel("/big"));
  Client c(server.port());
  c.ReadText();
  c.ReadText();
  c.SendText(nlohmann::json{{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", id}}}}}.dump());
  c.Sync();
  constexpr int kMessages = 300;
  std::vector<std::uint8_t> payload(64 * 1024, 0);
  for (int i = 0; i < kMessages; ++i) {
    payload[0] = static_cast<std::uint8_t>(i & 0xff);
    payload[1] = static_cast<std::uint8_t>(i >> 8);
    server.Publish(id, static_cast<std::uint64_t>(i), payload.data(), payload.size());
  }
  EXPECT_GT(server.stats().dropped, 0u) << "19 MB to a client that reads nothing, with a 4-message queue";
  int received = 0;
  long last = -1;
  for (;;) {
    nlohmann::json j;
    std::vector<std::uint8_t> f;
    if (c.Read(&j, &f)) continue;
    const long index = f[13] | f[14] << 8;
    EXPECT_GT(index, last);
    last = index;
    ++received;
    if (index == kMessages - 1) break;
  }
  EXPECT_LT(received, kMessages);
  EXPECT_EQ(static_cast<std::uint64_t>(received) + server.stats().dropped, static_cast<std::uint64_t>(kMessages));
}
