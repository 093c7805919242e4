// A WebSocket server speaking the Foxglove WebSocket protocol (foxglove_protocol.hpp), on
// Boost.Beast: it advertises channels, lets clients subscribe, and sends each published
// message to the clients subscribed to its channel.
//
// Never slows the publisher: Publish() only copies the message into each subscribed
// client's queue (bounded in messages and bytes; when full, that client's oldest queued
// messages are dropped and counted) and returns; one network thread does the writing. A
// client sending a frame the protocol does not allow is closed (close code 1008, policy
// violation, with the reason). Clients may publish only on the topics the options name;
// any other advertisement is refused with an error status.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "footfall/bridge/foxglove_protocol.hpp"

namespace footfall::bridge {

struct FoxgloveServerOptions {
  std::string address = "0.0.0.0";  ///< where to listen
  std::uint16_t port = 8765;         ///< 0: any free port (port() says which)
  std::string name = "footfall bridge";
  /// Topics clients may publish on (encoding "cdr"); empty: no client publishing at all.
  std::vector<std::string> client_publish_topics;
  std::size_t max_queue_messages = 256;      ///< per client, >= 1
  std::size_t max_queue_bytes = 64u << 20;   ///< per client, >= 1
  void Validate() const;  ///< @throws std::invalid_argument naming the field
};

struct FoxgloveServerStats {
  int clients = 0;                 ///< connected now
  std::uint64_t sent = 0;          ///< message data frames written to clients
  std::uint64_t dropped = 0;       ///< message data frames dropped from full client queues
  std::uint64_t closed_malformed = 0;  ///< clients closed for a malformed frame
  std::uint64_t client_messages = 0;   ///< client messages handed to the publish handler
};

class FoxgloveServer {
 public:
  /// A client's message on a channel it advertised on an allowed topic (network thread).
  using ClientPublish = std::function<void(const ClientChannel& channel, const std::uint8_t* data, std::size_t size)>;

  /// Listens and starts the network thread. @throws std::invalid_argument (options),
  /// std::runtime_error (cannot listen: the address, port and reason).
  explicit FoxgloveServer(const FoxgloveServerOptions& options, ClientPublish on_publish = {});
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  std::uint16_t port() const;
  /// Advertises a channel to every client, now and later; returns its id (the given id
  /// is ignored). Thread-safe.
  std::uint32_t AddChannel(ServerChannel channel);
  /// Queues the message for every client subscribed to `channel`. Thread-safe, never
  /// blocks on the network. An unknown channel is ignored.
  void Publish(std::uint32_t channel, std::uint64_t timestamp_ns, const std::uint8_t* data, std::size_t size);
  FoxgloveServerStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace footfall::bridge
