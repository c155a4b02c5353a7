#pragma once
// The live stream: a Foxglove WebSocket protocol server (subprotocol foxglove.websocket.v1).
// This header is all the rest of the daemon sees of it; websocketpp stays inside live_stream_server.cpp,
// which is compiled as C++17 (websocketpp 0.8.2 does not build as C++20), so this header must stay C++17.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace autocolor::daemon {

// One advertised channel (the protocol's Advertise entry).
struct ChannelInfo {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;     // "json"
  std::string schema_name;  // e.g. "foxglove.CompressedImage"
  std::string schema;       // JSON schema text
  std::string schema_encoding;  // "jsonschema"
};

struct StreamMessage {
  std::uint32_t channel_id = 0;
  std::uint64_t timestamp_ns = 0;
  std::string payload;
};

// Supplies the messages; called on the stream's own thread only.
class StreamSource {
 public:
  virtual ~StreamSource() = default;
  virtual std::vector<ChannelInfo> channels() const = 0;
  // The messages that are new since the previous call, for the channels somebody subscribes to
  // (encoding is skipped for the others). `subscribed` is indexed by channel id.
  virtual std::vector<StreamMessage> poll(const std::vector<bool>& subscribed) = 0;
};

struct StreamStats {
  std::uint64_t clients = 0;
  std::uint64_t messages_sent = 0;
  std::uint64_t messages_dropped = 0;  // not sent because the client had too much unsent data
  std::uint64_t bytes_sent = 0;
};

struct LiveStreamOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 8765;  // 0 picks a free one
  std::string token;          // when set, clients must connect with ?token=... in the URL
  std::string server_name = "autocolor";
  std::size_t max_unsent_bytes = 1 << 20;  // per client; beyond it frames are dropped for that client
  double poll_interval_s = 0.005;
};

class LiveStreamServer {
 public:
  virtual ~LiveStreamServer() = default;
  // Listens and starts its thread; throws std::runtime_error naming the address when it cannot listen.
  static std::unique_ptr<LiveStreamServer> start(const LiveStreamOptions& options, std::unique_ptr<StreamSource> source);
  virtual std::uint16_t port() const = 0;
  virtual StreamStats stats() const = 0;
  // Closes every connection and joins the thread; the destructor does it too.
  virtual void stop() = 0;
};

}  // namespace autocolor::daemon
