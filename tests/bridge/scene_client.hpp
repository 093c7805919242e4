// The scene tests' client of the bridge: a plain Beast WebSocket client speaking
// foxglove.websocket.v1 that subscribes to /footfall/scene as soon as it is advertised.
#pragma once

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "footfall/bridge/scene_update.hpp"

namespace footfall::bridge::test {

class SceneClient {
 public:
  explicit SceneClient(std::uint16_t port) : ws_(io_) {
    namespace beast = boost::beast;
    boost::asio::ip::tcp::resolver resolver(io_);
    boost::asio::connect(ws_.next_layer(), resolver.resolve("127.0.0.1", std::to_string(port)));
    ws_.set_option(beast::websocket::stream_base::decorator([](beast::websocket::request_type& req) {
      req.set(beast::http::field::sec_websocket_protocol, "foxglove.websocket.v1");
    }));
    ws_.handshake("127.0.0.1", "/");
    ws_.next_layer().non_blocking(false);
  }

  /// Reads frames until the next binary one (Message Data: opcode 1, subscription id (4),
  /// timestamp (8), payload) and returns its bytes; advertisements on the way are taken,
  /// and the scene channel is subscribed once it appears. Blocks until a frame comes.
  std::string NextMessageData() {
    for (;;) {
      boost::beast::flat_buffer b;
      ws_.read(b);
      std::string text = boost::beast::buffers_to_string(b.cdata());
      if (!ws_.got_text()) return text;
      const nlohmann::json j = nlohmann::json::parse(text);
      if (j["op"] != "advertise") continue;
      for (const auto& c : j["channels"])
        if (c["topic"] == kSceneTopic) scene_channel_ = c;
      if (!scene_channel_.is_null() && !subscribed_) {
        ws_.text(true);
        const nlohmann::json sub = {{"op", "subscribe"},
                                    {"subscriptions", {{{"id", 1}, {"channelId", scene_channel_["id"]}}}}};
        ws_.write(boost::asio::buffer(sub.dump()));
        subscribed_ = true;
      }
    }
  }

  /// The advertised /footfall/scene channel (null until advertised).
  const nlohmann::json& scene_channel() const { return scene_channel_; }

 private:
  boost::asio::io_context io_;
  boost::beast::websocket::stream<boost::asio::ip::tcp::socket> ws_;
  nlohmann::json scene_channel_;
  bool subscribed_ = false;
};

}  // namespace footfall::bridge::test
