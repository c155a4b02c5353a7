// The Foxglove WebSocket protocol over websocketpp and standalone Asio. Compiled as C++17 (see CMakeLists.txt).
// Everything runs on the server's one thread: the handlers and the timer that polls the source, so the
// client table needs no lock; only the statistics are shared, as atomics.
// ASIO_STANDALONE and _WEBSOCKETPP_CPP11_STL_ come from CMakeLists.txt.
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

#include "server/daemon/live_stream.hpp"

namespace autocolor::daemon {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Json = nlohmann::json;
constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::uint8_t kMessageDataOpcode = 0x01;

struct Client {
  std::map<std::uint32_t, std::uint32_t> channel_of_subscription;
  std::map<std::uint32_t, std::uint32_t> subscription_of_channel;
};

std::string query_parameter(const std::string& resource, const std::string& name) {
  const auto query = resource.find('?');
  if (query == std::string::npos) return {};
  std::size_t at = query + 1;
  while (at < resource.size()) {
    const auto end = std::min(resource.find('&', at), resource.size());
    const std::string pair = resource.substr(at, end - at);
    const auto equals = pair.find('=');
    if (equals != std::string::npos && pair.substr(0, equals) == name) return pair.substr(equals + 1);
    at = end + 1;
  }
  return {};
}

// Comparison whose time does not depend on where the strings first differ.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char difference = 0;
  for (std::size_t i = 0; i < a.size(); ++i) difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  return difference == 0;
}

void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

class WebsocketppLiveStream final : public LiveStreamServer {
 public:
  WebsocketppLiveStream(const LiveStreamOptions& options, std::unique_ptr<StreamSource> source)
      : options_(options), source_(std::move(source)), channels_(source_->channels()), timer_(io_) {
    for (const auto& channel : channels_) channel_count_ = std::max<std::size_t>(channel_count_, channel.id + 1);
    server_.clear_access_channels(websocketpp::log::alevel::all);
    server_.clear_error_channels(websocketpp::log::elevel::all);
    server_.init_asio(&io_);
    server_.set_reuse_addr(true);
    server_.set_max_message_size(64 * 1024);
    server_.set_close_handshake_timeout(500);
    server_.set_open_handshake_timeout(2000);
    server_.set_validate_handler([this](websocketpp::connection_hdl hdl) { return validate(hdl); });
    server_.set_open_handler([this](websocketpp::connection_hdl hdl) { on_open(hdl); });
    server_.set_close_handler([this](websocketpp::connection_hdl hdl) { forget(hdl); });
    server_.set_fail_handler([this](websocketpp::connection_hdl hdl) { forget(hdl); });
    server_.set_message_handler(
        [this](websocketpp::connection_hdl hdl, WsServer::message_ptr message) { on_message(hdl, message); });

    asio::error_code error;
    const auto address = asio::ip::make_address(options_.address, error);
    if (error) throw std::runtime_error("stream: invalid listen address '" + options_.address + "'");
    server_.listen(asio::ip::tcp::endpoint(address, options_.port), error);
    if (error) {
      throw std::runtime_error("stream: cannot listen on " + options_.address + ":" + std::to_string(options_.port) +
                               ": " + error.message());
    }
    port_ = server_.get_local_endpoint(error).port();
    server_.start_accept();
    schedule_poll();
    thread_ = std::thread([this] { io_.run(); });
  }

  ~WebsocketppLiveStream() override { stop(); }

  std::uint16_t port() const override { return port_; }

  StreamStats stats() const override {
    return {clients_count_.load(), sent_.load(), dropped_.load(), bytes_.load()};
  }

  void stop() override {
    if (!thread_.joinable()) return;
    asio::post(io_, [this] {
      stopping_ = true;
      timer_.cancel();
      asio::error_code ignored;
      server_.stop_listening(ignored);
      for (auto& [hdl, client] : clients_) server_.close(hdl, websocketpp::close::status::going_away, "shutdown", ignored);
    });
    // Give the close handshakes a moment, then end whatever is left.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (clients_count_.load() > 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    io_.stop();
    thread_.join();
  }

 private:
  bool validate(websocketpp::connection_hdl hdl) {
    auto connection = server_.get_con_from_hdl(hdl);
    if (!options_.token.empty() && !same_secret(query_parameter(connection->get_resource(), "token"), options_.token)) {
      connection->set_status(websocketpp::http::status_code::unauthorized);
      return false;
    }
    for (const auto& protocol : connection->get_requested_subprotocols()) {
      if (protocol == kSubprotocol) {
        connection->select_subprotocol(kSubprotocol);
        return true;
      }
    }
    connection->set_status(websocketpp::http::status_code::bad_request);
    return false;
  }

  void on_open(websocketpp::connection_hdl hdl) {
    clients_.emplace(hdl, Client{});
    clients_count_.store(clients_.size());
    const auto session = std::chrono::duration_cast<std::chrono::milliseconds>(
                             std::chrono::system_clock::now().time_since_epoch()).count();
    send_text(hdl, Json{{"op", "serverInfo"},
                        {"name", options_.server_name},
                        {"capabilities", Json::array()},
                        {"supportedEncodings", Json::array()},
                        {"metadata", Json::object()},
                        {"sessionId", std::to_string(session)}});
    Json advertised = Json::array();
    for (const auto& channel : channels_) {
      advertised.push_back({{"id", channel.id},
                            {"topic", channel.topic},
                            {"encoding", channel.encoding},
                            {"schemaName", channel.schema_name},
                            {"schema", channel.schema},
                            {"schemaEncoding", channel.schema_encoding}});
    }
    send_text(hdl, Json{{"op", "advertise"}, {"channels", advertised}});
  }

  void forget(websocketpp::connection_hdl hdl) {
    clients_.erase(hdl);
    clients_count_.store(clients_.size());
  }

  void send_status(websocketpp::connection_hdl hdl, int level, const std::string& message) {
    send_text(hdl, Json{{"op", "status"}, {"level", level}, {"message", message}});
  }

  void send_text(websocketpp::connection_hdl hdl, const Json& message) {
    asio::error_code ignored;
    server_.send(hdl, message.dump(), websocketpp::frame::opcode::text, ignored);
  }

  bool known_channel(std::uint32_t id) const {
    for (const auto& channel : channels_) {
      if (channel.id == id) return true;
    }
    return false;
  }

  void on_message(websocketpp::connection_hdl hdl, WsServer::message_ptr message) {
    auto found = clients_.find(hdl);
    if (found == clients_.end()) return;
    Client& client = found->second;
    if (message->get_opcode() != websocketpp::frame::opcode::text) {
      send_status(hdl, 2, "binary client messages are not supported (no clientPublish capability)");
      return;
    }
    const Json request = Json::parse(message->get_payload(), nullptr, false);
    if (request.is_discarded() || !request.is_object() || !request.contains("op") || !request["op"].is_string()) {
      send_status(hdl, 2, "expected a JSON object with a string field 'op'");
      return;
    }
    const std::string op = request["op"];
    if (op == "subscribe") {
      if (!request.contains("subscriptions") || !request["subscriptions"].is_array()) {
        send_status(hdl, 2, "subscribe: 'subscriptions' must be an array");
        return;
      }
      for (const auto& subscription : request["subscriptions"]) {
        if (!subscription.is_object() || !subscription.contains("id") || !subscription.contains("channelId") ||
            !subscription["id"].is_number_unsigned() || !subscription["channelId"].is_number_unsigned()) {
          send_status(hdl, 2, "subscribe: each subscription needs unsigned 'id' and 'channelId'");
          continue;
        }
        const auto id = subscription["id"].get<std::uint32_t>();
        const auto channel = subscription["channelId"].get<std::uint32_t>();
        if (!known_channel(channel)) {
          send_status(hdl, 1, "subscribe: unknown channel " + std::to_string(channel));
        } else if (client.channel_of_subscription.count(id) || client.subscription_of_channel.count(channel)) {
          send_status(hdl, 1, "subscribe: subscription id " + std::to_string(id) + " or channel " +
                                  std::to_string(channel) + " already in use");
        } else {
          client.channel_of_subscription[id] = channel;
          client.subscription_of_channel[channel] = id;
        }
      }
    } else if (op == "unsubscribe") {
      if (!request.contains("subscriptionIds") || !request["subscriptionIds"].is_array()) {
        send_status(hdl, 2, "unsubscribe: 'subscriptionIds' must be an array");
        return;
      }
      for (const auto& id_json : request["subscriptionIds"]) {
        if (!id_json.is_number_unsigned()) continue;
        const auto id = id_json.get<std::uint32_t>();
        auto subscription = client.channel_of_subscription.find(id);
        if (subscription == client.channel_of_subscription.end()) continue;
        client.subscription_of_channel.erase(subscription->second);
        client.channel_of_subscription.erase(subscription);
      }
    } else {
      send_status(hdl, 1, "unsupported op '" + op + "'");
    }
  }

  void schedule_poll() {
    timer_.expires_after(std::chrono::microseconds(static_cast<long>(options_.poll_interval_s * 1e6)));
    timer_.async_wait([this](const asio::error_code& error) {
      if (error || stopping_) return;
      publish();
      schedule_poll();
    });
  }

  void publish() {
    std::vector<bool> subscribed(channel_count_, false);
    bool anyone = false;
    for (const auto& [hdl, client] : clients_) {
      for (const auto& [channel, id] : client.subscription_of_channel) subscribed[channel] = anyone = true;
    }
    if (!anyone) {
      source_->poll(subscribed);  // keeps the source's cursor current, encodes nothing
      return;
    }
    for (const auto& message : source_->poll(subscribed)) {
      for (auto& [hdl, client] : clients_) {
        auto subscription = client.subscription_of_channel.find(message.channel_id);
        if (subscription == client.subscription_of_channel.end()) continue;
        auto connection = server_.get_con_from_hdl(hdl);
        if (connection->get_buffered_amount() > options_.max_unsent_bytes) {
          dropped_.fetch_add(1);
          continue;
        }
        std::string frame;
        frame.reserve(13 + message.payload.size());
        frame.push_back(static_cast<char>(kMessageDataOpcode));
        put_le(frame, subscription->second, 4);
        put_le(frame, message.timestamp_ns, 8);
        frame.append(message.payload);
        asio::error_code error;
        server_.send(hdl, frame, websocketpp::frame::opcode::binary, error);
        if (error) {
          dropped_.fetch_add(1);
        } else {
          sent_.fetch_add(1);
          bytes_.fetch_add(frame.size());
        }
      }
    }
  }

  LiveStreamOptions options_;
  std::unique_ptr<StreamSource> source_;
  std::vector<ChannelInfo> channels_;
  std::size_t channel_count_ = 0;
  asio::io_context io_;
  WsServer server_;
  asio::steady_timer timer_;
  std::map<websocketpp::connection_hdl, Client, std::owner_less<websocketpp::connection_hdl>> clients_;
  bool stopping_ = false;
  std::uint16_t port_ = 0;
  std::atomic<std::uint64_t> clients_count_{0}, sent_{0}, dropped_{0}, bytes_{0};
  std::thread thread_;
};

}  // namespace

std::unique_ptr<LiveStreamServer> LiveStreamServer::start(const LiveStreamOptions& options,
                                                          std::unique_ptr<StreamSource> source) {
  return std::make_unique<WebsocketppLiveStream>(options, std::move(source));
}

}  // namespace autocolor::daemon
