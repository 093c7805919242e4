#include "footfall/bridge/foxglove_server.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace footfall::bridge {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

// A frame waiting to be written to one client.
struct Frame {
  bool text = false;
  bool data = false;  // message data: may be dropped when the client falls behind
  std::vector<std::uint8_t> bytes;
};

Frame TextFrame(const std::string& s) { return {true, false, std::vector<std::uint8_t>(s.begin(), s.end())}; }

// The close frame's reason is limited to 123 bytes by RFC 6455.
std::string CloseReason(const std::string& why) { return why.size() <= 123 ? why : why.substr(0, 120) + "..."; }

}  // namespace

void FoxgloveServerOptions::Validate() const {
  if (max_queue_messages < 1) throw std::invalid_argument("bridge: max_queue_messages must be >= 1");
  if (max_queue_bytes < 1) throw std::invalid_argument("bridge: max_queue_bytes must be >= 1");
  for (const auto& t : client_publish_topics)
    if (t.empty() || t[0] != '/')
      throw std::invalid_argument("bridge: client publish topic '" + t + "' must start with '/'");
}

class Session;

struct FoxgloveServer::Impl {
  FoxgloveServerOptions options;
  ClientPublish on_publish;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::thread thread;
  std::string session_id;

  std::mutex mutex;  // channels and sessions
  std::vector<ServerChannel> channels;
  std::vector<std::shared_ptr<Session>> sessions;

  std::atomic<std::uint64_t> sent{0}, dropped{0}, closed_malformed{0}, client_messages{0};

  void Accept();
  void Register(const std::shared_ptr<Session>& s);
  void Unregister(const Session* s);
  bool MayPublish(const std::string& topic) const {
    const auto& t = options.client_publish_topics;
    return std::find(t.begin(), t.end(), topic) != t.end();
  }
};

// One client. Everything but Push() and Offer() runs on the network thread.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, FoxgloveServer::Impl* server) : ws_(std::move(socket)), server_(server) {}

  void Start() {
    http::async_read(ws_.next_layer(), buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->OnRequest(ec); });
  }

  // Queues a frame (any thread). A data frame beyond the bounds drops the oldest data.
  void Push(Frame f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_) return;
      if (f.data) {
        while (!queue_.empty() && (data_frames_ + 1 > server_->options.max_queue_messages ||
                                   queued_bytes_ + f.bytes.size() > server_->options.max_queue_bytes)) {
          auto oldest = std::find_if(queue_.begin(), queue_.end(), [](const Frame& q) { return q.data; });
          if (oldest == queue_.end()) break;
          queued_bytes_ -= oldest->bytes.size();
          --data_frames_;
          queue_.erase(oldest);
          server_->dropped.fetch_add(1);
        }
        ++data_frames_;
      }
      queued_bytes_ += f.bytes.size();
      queue_.push_back(std::move(f));
    }
    if (!kick_pending_.exchange(true))
      asio::post(server_->io, [self = shared_from_this()] {
        self->kick_pending_ = false;
        self->Write();
      });
  }

  // A published message on `channel`: queued when this client subscribed to it (any thread).
  void Offer(std::uint32_t channel, std::uint64_t timestamp_ns, const std::uint8_t* data, std::size_t size) {
    std::uint32_t subscription = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = by_channel_.find(channel);
      if (it == by_channel_.end()) return;
      subscription = it->second;
    }
    Frame f;
    f.data = true;
    f.bytes = MessageDataFrame(subscription, timestamp_ns, data, size);
    Push(std::move(f));
  }

 private:
  void OnRequest(beast::error_code ec) {
    if (ec) return;  // not even an HTTP request: nothing to answer
    if (!websocket::is_upgrade(request_)) return Refuse(http::status::bad_request, "a WebSocket upgrade is expected\n");
    const auto offered = std::string(request_[http::field::sec_websocket_protocol]);
    bool ok = false;
    for (std::size_t at = 0; at <= offered.size();) {
      const std::size_t comma = std::min(offered.find(',', at), offered.size());
      std::string p = offered.substr(at, comma - at);
      p.erase(0, p.find_first_not_of(' '));
      p.erase(p.find_last_not_of(' ') + 1);
      ok = ok || p == kSubprotocol;
      at = comma + 1;
    }
    if (!ok) return Refuse(http::status::bad_request, std::string("the subprotocol must be ") + kSubprotocol + "\n");
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(http::field::sec_websocket_protocol, kSubprotocol); }));
    ws_.read_message_max(16u << 20);  // a client message larger than this is refused by Beast
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code e) {
      if (e) return;
      self->server_->Register(self);
      self->Read();
    });
  }

  void Refuse(http::status status, const std::string& why) {
    auto res = std::make_shared<http::response<http::string_body>>(status, request_.version());
    res->set(http::field::content_type, "text/plain");
    res->body() = why;
    res->prepare_payload();
    http::async_write(ws_.next_layer(), *res, [self = shared_from_this(), res](beast::error_code, std::size_t) {
      beast::error_code ignored;
      self->ws_.next_layer().shutdown(tcp::socket::shutdown_both, ignored);
    });
  }

  void Read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->End();
      try {
        self->Handle();
      } catch (const ProtocolError& e) {
        self->server_->closed_malformed.fetch_add(1);
        return self->Close(e.what());
      }
      self->buffer_.consume(self->buffer_.size());
      self->Read();
    });
  }

  void Handle() {
    const auto* bytes = static_cast<const std::uint8_t*>(buffer_.cdata().data());
    const std::size_t size = buffer_.size();
    if (!ws_.got_text()) {
      const ClientMessageData m = ParseClientBinary(bytes, size);
      auto it = client_channels_.find(m.channel_id);
      if (it == client_channels_.end())
        throw ProtocolError(fmt::format("message data on client channel {}, which is not advertised (or was refused)", m.channel_id));
      server_->client_messages.fetch_add(1);
      if (server_->on_publish) server_->on_publish(it->second, m.payload, m.size);
      return;
    }
    const ClientText op = ParseClientText(std::string(reinterpret_cast<const char*>(bytes), size));
    if (const auto* s = std::get_if<Subscribe>(&op)) return OnSubscribe(*s);
    if (const auto* u = std::get_if<Unsubscribe>(&op)) {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto id : u->subscription_ids) {
        auto it = by_subscription_.find(id);
        if (it == by_subscription_.end()) continue;  // the spec lets this pass silently
        by_channel_.erase(it->second);
        by_subscription_.erase(it);
      }
      return;
    }
    if (const auto* a = std::get_if<ClientAdvertise>(&op)) return OnAdvertise(*a);
    if (const auto* u = std::get_if<ClientUnadvertise>(&op)) {
      for (auto id : u->channel_ids) client_channels_.erase(id);
      return;
    }
    const auto& unsupported = std::get<UnsupportedOp>(op);
    Push(TextFrame(StatusJson(2, "'" + unsupported.op + "' is not offered by this server (see its capabilities)")));
  }

  void OnSubscribe(const Subscribe& s) {
    std::set<std::uint32_t> known;
    {
      std::lock_guard<std::mutex> lock(server_->mutex);
      for (const auto& c : server_->channels) known.insert(c.id);
    }
    std::vector<std::string> problems;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [sub, channel] : s.subscriptions) {
        if (!known.count(channel)) {
          problems.push_back(fmt::format("subscription {}: no channel {}", sub, channel));
        } else if (by_subscription_.count(sub)) {
          problems.push_back(fmt::format("subscription {}: the id is in use", sub));
        } else if (by_channel_.count(channel)) {
          problems.push_back(fmt::format("subscription {}: channel {} is subscribed already", sub, channel));
        } else {
          by_subscription_[sub] = channel;
          by_channel_[channel] = sub;
        }
      }
    }
    for (const auto& p : problems) Push(TextFrame(StatusJson(1, p)));
  }

  void OnAdvertise(const ClientAdvertise& a) {
    for (const auto& c : a.channels) {
      if (!server_->MayPublish(c.topic)) {
        Push(TextFrame(StatusJson(2, fmt::format("client publishing refused on {}: the bridge allows it only on the topics "
                                                 "given to --allow-client-publish",
                                                 c.topic))));
      } else if (c.encoding != "cdr") {
        Push(TextFrame(StatusJson(2, fmt::format("client channel {} on {}: encoding '{}' refused (only cdr)", c.id, c.topic,
                                                 c.encoding))));
      } else {
        client_channels_[c.id] = c;
      }
    }
  }

  void Write() {
    if (writing_ || ending_) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (queue_.empty()) return;
      current_ = std::move(queue_.front());
      queue_.pop_front();
      queued_bytes_ -= current_.bytes.size();
      if (current_.data) --data_frames_;
    }
    writing_ = true;
    ws_.text(current_.text);
    ws_.async_write(asio::buffer(current_.bytes), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) return self->End();
      if (self->current_.data) self->server_->sent.fetch_add(1);
      self->Write();
    });
  }

  void Close(const std::string& why) {
    if (ending_) return;
    ending_ = true;
    Stop();
    ws_.async_close(websocket::close_reason(websocket::close_code::policy_error, CloseReason(why)),
                    [self = shared_from_this()](beast::error_code) { self->End(); });
  }

  void Stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    queue_.clear();
  }

  void End() {
    Stop();
    server_->Unregister(this);
  }

  websocket::stream<tcp::socket> ws_;
  FoxgloveServer::Impl* server_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  std::atomic<bool> kick_pending_{false};
  bool writing_ = false, ending_ = false;  // network thread
  Frame current_;                          // being written
  std::map<std::uint32_t, ClientChannel> client_channels_;  // network thread

  std::mutex mutex_;  // what Push/Offer touch from other threads
  bool closed_ = false;
  std::deque<Frame> queue_;
  std::size_t queued_bytes_ = 0, data_frames_ = 0;
  std::map<std::uint32_t, std::uint32_t> by_subscription_, by_channel_;  // sub -> channel, channel -> sub
};

void FoxgloveServer::Impl::Accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) return;  // the acceptor closed: shutting down
    // Messages are small and should leave now: Nagle's algorithm held 16 KiB ones ~4 ms.
    beast::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);
    std::make_shared<Session>(std::move(socket), this)->Start();
    Accept();
  });
}

void FoxgloveServer::Impl::Register(const std::shared_ptr<Session>& s) {
  std::lock_guard<std::mutex> lock(mutex);
  sessions.push_back(s);
  // Under the lock, so a channel added meanwhile is advertised exactly once.
  s->Push(TextFrame(ServerInfoJson(options.name, !options.client_publish_topics.empty(), session_id)));
  s->Push(TextFrame(AdvertiseJson(channels)));
}

void FoxgloveServer::Impl::Unregister(const Session* s) {
  std::lock_guard<std::mutex> lock(mutex);
  sessions.erase(std::remove_if(sessions.begin(), sessions.end(), [s](const auto& p) { return p.get() == s; }), sessions.end());
}

FoxgloveServer::FoxgloveServer(const FoxgloveServerOptions& options, ClientPublish on_publish)
    : impl_(std::make_shared<Impl>()) {
  options.Validate();
  impl_->options = options;
  impl_->on_publish = std::move(on_publish);
  impl_->session_id = std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
  try {
    const tcp::endpoint at(asio::ip::make_address(options.address), options.port);
    impl_->acceptor.open(at.protocol());
    impl_->acceptor.set_option(asio::socket_base::reuse_address(true));
    impl_->acceptor.bind(at);
    impl_->acceptor.listen();
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("bridge: cannot listen on {}:{}: {}", options.address, options.port, e.what()));
  }
  impl_->Accept();
  impl_->thread = std::thread([impl = impl_.get()] { impl->io.run(); });
}

FoxgloveServer::~FoxgloveServer() {
  asio::post(impl_->io, [impl = impl_.get()] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
  });
  impl_->io.stop();
  impl_->thread.join();
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->sessions.clear();
}

std::uint16_t FoxgloveServer::port() const { return impl_->acceptor.local_endpoint().port(); }

std::uint32_t FoxgloveServer::AddChannel(ServerChannel channel) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  channel.id = static_cast<std::uint32_t>(impl_->channels.size() + 1);
  impl_->channels.push_back(channel);
  for (const auto& s : impl_->sessions) s->Push(TextFrame(AdvertiseJson({channel})));
  return channel.id;
}

void FoxgloveServer::Publish(std::uint32_t channel, std::uint64_t timestamp_ns, const std::uint8_t* data, std::size_t size) {
  std::vector<std::shared_ptr<Session>> sessions;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    sessions = impl_->sessions;
  }
  for (const auto& s : sessions) s->Offer(channel, timestamp_ns, data, size);
}

FoxgloveServerStats FoxgloveServer::stats() const {
  FoxgloveServerStats st;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    st.clients = static_cast<int>(impl_->sessions.size());
  }
  st.sent = impl_->sent.load();
  st.dropped = impl_->dropped.load();
  st.closed_malformed = impl_->closed_malformed.load();
  st.client_messages = impl_->client_messages.load();
  return st;
}

}  // namespace footfall::bridge
