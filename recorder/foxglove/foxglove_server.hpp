// SPDX-License-Identifier: MIT
// A Foxglove WebSocket (v1) server: channels advertised to every client as they are added,
// subscriptions per client, messages out as binary frames with the publisher's timestamps,
// time, status and parameters. A latched channel hands its last message to each new
// subscriber (a run's once-only messages: run_info, surface_mesh, the scene). Malformed
// client requests close that client and are counted; the sender never waits for a client.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "foxglove_protocol.hpp"
#include "ws_server.hpp"

namespace flightsim::foxglove {

struct FoxgloveStats {
  WsStats ws;
  std::uint64_t malformed_requests = 0;
  std::uint64_t messages_published = 0;  // publish() calls
  std::uint64_t frames_queued = 0;       // to subscribers
};

class FoxgloveServer final : private WsHandler {
 public:
  using ParameterSetter = std::function<nlohmann::json(const std::string& name, const nlohmann::json& value)>;

  // Binds (throws PortInUse); serves after start(). options.subprotocol is set here.
  FoxgloveServer(WsServerOptions options, ServerInfo info);
  ~FoxgloveServer() override;

  void start() { ws_.start(); }
  void stop() { ws_.stop(); }
  [[nodiscard]] int port() const noexcept { return ws_.port(); }

  std::uint32_t add_channel(ChannelSpec spec, bool latched = false);
  void publish(std::uint32_t channel, std::uint64_t timestamp_ns, std::span<const std::uint8_t> payload);
  void broadcast_time(std::uint64_t timestamp_ns);
  void broadcast_status(StatusLevel level, const std::string& message);

  // Parameters (capabilities parameters, parametersSubscribe): `setter` is called for a
  // client's setParameters and returns the value now in force.
  void declare_parameters(std::map<std::string, nlohmann::json> initial, ParameterSetter setter);
  void update_parameter(const std::string& name, const nlohmann::json& value);  // tells subscribers

  [[nodiscard]] bool has_subscribers(std::uint32_t channel) const;
  [[nodiscard]] bool has_any_subscription() const;
  [[nodiscard]] FoxgloveStats stats() const;

 private:
  struct Client {
    std::map<std::uint32_t, std::uint32_t> channel_of;       // subscription id -> channel
    std::map<std::uint32_t, std::uint32_t> subscription_of;  // channel -> subscription id
    std::set<std::string> parameter_updates;
  };
  struct Channel {
    ChannelSpec spec;
    bool latched = false;
    std::shared_ptr<const std::vector<std::uint8_t>> last;  // payload of the last message, latched ones
    std::uint64_t last_time_ns = 0;
  };

  void on_open(ClientId client) override;
  void on_text(ClientId client, std::string_view text) override;
  void on_binary(ClientId client, std::span<const std::uint8_t> data) override;
  void on_close(ClientId client) override;
  void handle(ClientId client, const ClientRequest& request);  // mutex_ held
  void send_text(ClientId client, std::string text);
  void send_frame(ClientId client, std::vector<std::uint8_t> frame);

  ServerInfo info_;
  WsServer ws_;
  mutable std::mutex mutex_;
  std::map<ClientId, Client> clients_;
  std::map<std::uint32_t, Channel> channels_;
  std::uint32_t next_channel_ = 1;
  std::map<std::string, nlohmann::json> parameters_;
  ParameterSetter setter_;
  std::atomic<std::uint64_t> malformed_{0}, published_{0}, frames_{0};
};

}  // namespace flightsim::foxglove
