// SPDX-License-Identifier: MIT
// A WebSocket server on Boost.Beast: one I/O thread, any number of clients, text and binary
// messages out through a queue per client. A client must offer the server's subprotocol.
// No client can slow the sender: send() only queues, and a client whose queue holds more
// than max_queued_bytes, or a message older than max_lag, is dropped (counted and logged).
// A client message larger than max_message_bytes closes that client only.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::foxglove {

using ClientId = std::uint64_t;

struct WsServerOptions {
  std::string bind_address = "127.0.0.1";
  int port = 8765;  // 0: any free port (see WsServer::port())
  std::string subprotocol;
  std::size_t max_message_bytes = 1u << 20;
  std::size_t max_queued_bytes = 64u << 20;
  std::chrono::milliseconds max_lag{5000};
};

struct WsStats {
  std::uint64_t clients_accepted = 0;
  std::uint64_t handshakes_refused = 0;  // not a WebSocket upgrade, or without the subprotocol
  std::uint64_t dropped_slow = 0;
  std::uint64_t closed_oversized = 0;
  std::uint64_t messages_sent = 0;
  std::uint64_t bytes_sent = 0;
  int clients_now = 0;
};

// Called on the server's I/O thread; must not block.
class WsHandler {
 public:
  virtual ~WsHandler() = default;
  virtual void on_open(ClientId client) = 0;
  virtual void on_text(ClientId client, std::string_view text) = 0;
  virtual void on_binary(ClientId client, std::span<const std::uint8_t> data) = 0;
  virtual void on_close(ClientId client) = 0;
};

class PortInUse : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class WsServer {
 public:
  // Binds and listens at once (so a port in use is known before anything else starts);
  // throws PortInUse, or std::runtime_error for another failure. Serves after start().
  WsServer(WsServerOptions options, WsHandler& handler);
  ~WsServer();  // stop()
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  void start();
  void stop();
  [[nodiscard]] int port() const noexcept;

  // Thread-safe; queued for the client (nothing happens for a client that has gone).
  void send_text(ClientId client, std::shared_ptr<const std::string> text);
  void send_binary(ClientId client, std::shared_ptr<const std::vector<std::uint8_t>> data);
  void close_client(ClientId client, std::string why);

  [[nodiscard]] WsStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

}  // namespace flightsim::foxglove
