// SPDX-License-Identifier: MIT
#include "ws_server.hpp"

#include <atomic>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <utility>  // std::exchange, which Boost 1.74's Asio uses without including it

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <spdlog/spdlog.h>

namespace flightsim::foxglove {
namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using Clock = std::chrono::steady_clock;

namespace {

struct Outgoing {
  std::shared_ptr<const std::string> text;
  std::shared_ptr<const std::vector<std::uint8_t>> binary;
  Clock::time_point queued_at;
  [[nodiscard]] std::size_t size() const { return text ? text->size() : binary->size(); }
};

// Whether the comma-separated Sec-WebSocket-Protocol list offers `wanted`.
bool offers(std::string_view list, std::string_view wanted) {
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    std::string_view token = list.substr(0, comma);
    while (!token.empty() && token.front() == ' ') token.remove_prefix(1);
    while (!token.empty() && token.back() == ' ') token.remove_suffix(1);
    if (token == wanted) return true;
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace

struct WsServer::Impl : std::enable_shared_from_this<WsServer::Impl> {
  struct Session;

  WsServerOptions opt;
  WsHandler& handler;
  net::io_context io{1};
  tcp::acceptor acceptor{io};
  std::thread thread;
  std::map<ClientId, std::shared_ptr<Session>> sessions;  // I/O thread only
  ClientId next_id = 1;
  int bound_port = 0;
  bool started = false;
  std::atomic<std::uint64_t> accepted{0}, refused{0}, dropped_slow{0}, oversized{0}, sent{0}, sent_bytes{0};
  std::atomic<int> clients_now{0};

  Impl(WsServerOptions o, WsHandler& h) : opt(std::move(o)), handler(h) {
    beast::error_code ec;
    const auto address = net::ip::make_address(opt.bind_address, ec);
    if (ec) throw std::runtime_error("foxglove bridge: '" + opt.bind_address + "' is not an IP address");
    const tcp::endpoint at(address, static_cast<unsigned short>(opt.port));
    acceptor.open(at.protocol(), ec);
    if (!ec) acceptor.set_option(net::socket_base::reuse_address(true), ec);
    if (!ec) acceptor.bind(at, ec);
    if (ec == net::error::address_in_use || ec == net::error::access_denied) {
      throw PortInUse("foxglove bridge: port " + std::to_string(opt.port) + " on " + opt.bind_address +
                      " cannot be used: " + ec.message());
    }
    if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
    if (ec) throw std::runtime_error("foxglove bridge: cannot listen on " + opt.bind_address + ":" +
                                     std::to_string(opt.port) + ": " + ec.message());
    bound_port = acceptor.local_endpoint().port();
  }

  void accept() {
    acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
      if (ec) return;  // closed by stop()
      auto s = std::make_shared<Session>(*self, self->next_id++, std::move(socket));
      s->start();
      self->accept();
    });
  }

  struct Session : std::enable_shared_from_this<Session> {
    Impl& server;
    ClientId id;
    websocket::stream<beast::tcp_stream> ws;
    beast::flat_buffer buffer;
    http::request<http::string_body> request;
    std::deque<Outgoing> queue;
    std::size_t queued_bytes = 0;
    bool writing = false, open = false, closed = false, closing = false;

    Session(Impl& s, ClientId i, tcp::socket socket) : server(s), id(i), ws(std::move(socket)) {}

    void start() {
      beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(10));  // the handshake
      http::async_read(ws.next_layer(), buffer, request,
                       [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_request(ec); });
    }

    void refuse(http::status status, std::string why) {
      ++server.refused;
      spdlog::warn("foxglove bridge: refused a connection: {}", why);
      auto res = std::make_shared<http::response<http::string_body>>(status, request.version());
      res->set(http::field::content_type, "text/plain");
      res->body() = why + "\n";
      res->prepare_payload();
      res->keep_alive(false);
      http::async_write(ws.next_layer(), *res, [self = shared_from_this(), res](beast::error_code, std::size_t) {
        beast::error_code ignored;
        self->ws.next_layer().socket().shutdown(tcp::socket::shutdown_both, ignored);
      });
    }

    void on_request(beast::error_code ec) {
      if (ec) return;  // not HTTP, or gone: nothing was opened
      if (!websocket::is_upgrade(request)) {
        return refuse(http::status::bad_request, "this is a Foxglove WebSocket server (" + server.opt.subprotocol + ")");
      }
      const auto offered = request[http::field::sec_websocket_protocol];
      if (!offers(std::string_view(offered.data(), offered.size()), server.opt.subprotocol)) {
        return refuse(http::status::bad_request, "the client did not offer the subprotocol " + server.opt.subprotocol);
      }
      beast::get_lowest_layer(ws).expires_never();
      ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
      ws.set_option(websocket::stream_base::decorator([proto = server.opt.subprotocol](websocket::response_type& res) {
        res.set(http::field::sec_websocket_protocol, proto);
        res.set(http::field::server, "flightsim foxglove bridge");
      }));
      ws.read_message_max(server.opt.max_message_bytes);
      ws.async_accept(request, [self = shared_from_this()](beast::error_code e) { self->on_accept(e); });
    }

    void on_accept(beast::error_code ec) {
      if (ec) {
        ++server.refused;
        return;
      }
      open = true;
      ++server.accepted;
      ++server.clients_now;
      server.sessions[id] = shared_from_this();
      server.handler.on_open(id);
      read();
    }

    void read() {
      buffer.clear();
      ws.async_read(buffer, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
    }

    void on_read(beast::error_code ec) {
      if (ec == websocket::error::message_too_big) {
        ++server.oversized;
        spdlog::warn("foxglove bridge: client {} sent a message over {} bytes; closed", id, server.opt.max_message_bytes);
        return close_with(websocket::close_code::too_big, "message over " + std::to_string(server.opt.max_message_bytes) + " bytes");
      }
      if (ec) return finish();
      const auto data = buffer.cdata();
      if (ws.got_text()) {
        server.handler.on_text(id, std::string_view(static_cast<const char*>(data.data()), data.size()));
      } else {
        server.handler.on_binary(id, std::span(static_cast<const std::uint8_t*>(data.data()), data.size()));
      }
      if (!closed && !closing) read();
    }

    void enqueue(Outgoing m) {
      if (!open || closed || closing) return;
      const auto now = Clock::now();
      if (queued_bytes + m.size() > server.opt.max_queued_bytes ||
          (!queue.empty() && now - queue.front().queued_at > server.opt.max_lag)) {
        ++server.dropped_slow;
        spdlog::warn("foxglove bridge: client {} dropped: it stopped taking messages ({} waiting, {:.1f} MB, oldest {:.1f} s)",
                     id, queue.size(), static_cast<double>(queued_bytes) / 1e6,
                     queue.empty() ? 0.0 : std::chrono::duration<double>(now - queue.front().queued_at).count());
        return abort();
      }
      m.queued_at = now;
      queued_bytes += m.size();
      queue.push_back(std::move(m));
      if (!writing) write_next();
    }

    void write_next() {
      if (queue.empty() || closed) {
        writing = false;
        return;
      }
      writing = true;
      const Outgoing& m = queue.front();
      ws.text(m.text != nullptr);
      const net::const_buffer b = m.text ? net::buffer(*m.text) : net::buffer(*m.binary);
      ws.async_write(b, [self = shared_from_this()](beast::error_code ec, std::size_t n) { self->on_write(ec, n); });
    }

    void on_write(beast::error_code ec, std::size_t n) {
      if (ec) return finish();
      ++server.sent;
      server.sent_bytes += n;
      queued_bytes -= queue.front().size();
      queue.pop_front();
      write_next();
    }

    // The closing handshake with a reason (a client that breaks the protocol but reads);
    // the connection ends when it is done or fails, or within the stream's idle timeout.
    void close_with(websocket::close_code code, const std::string& why) {
      if (closed || closing) return;
      closing = true;
      ws.async_close(websocket::close_reason(code, why.substr(0, 120)),
                     [self = shared_from_this()](beast::error_code) { self->abort(); });
    }

    // Closes the connection without the closing handshake (the client is not reading).
    void abort() {
      if (closed) return;
      beast::error_code ignored;
      beast::get_lowest_layer(ws).socket().shutdown(tcp::socket::shutdown_both, ignored);
      beast::get_lowest_layer(ws).socket().close(ignored);
      finish();
    }

    void finish() {
      closed = true;
      if (!open) return;
      open = false;
      --server.clients_now;
      server.handler.on_close(id);
      server.sessions.erase(id);  // the pending operations hold the session until they end
    }
  };

  template <class Fn>
  void on_session(ClientId client, Fn fn) {
    net::post(io, [self = shared_from_this(), client, fn = std::move(fn)]() mutable {
      if (auto it = self->sessions.find(client); it != self->sessions.end()) fn(*it->second);
    });
  }
};

WsServer::WsServer(WsServerOptions options, WsHandler& handler)
    : impl_(std::make_shared<Impl>(std::move(options), handler)) {}

WsServer::~WsServer() { stop(); }

void WsServer::start() {
  if (impl_->started) return;
  impl_->started = true;
  impl_->accept();
  impl_->thread = std::thread([impl = impl_] { impl->io.run(); });
}

void WsServer::stop() {
  if (!impl_->thread.joinable()) return;
  net::post(impl_->io, [impl = impl_] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    auto sessions = impl->sessions;
    for (auto& [id, s] : sessions) s->abort();
  });
  // The I/O thread runs out of work once every session has ended.
  impl_->thread.join();
}

int WsServer::port() const noexcept { return impl_->bound_port; }

void WsServer::send_text(ClientId client, std::shared_ptr<const std::string> text) {
  impl_->on_session(client, [m = Outgoing{std::move(text), nullptr, {}}](Impl::Session& s) mutable { s.enqueue(std::move(m)); });
}

void WsServer::send_binary(ClientId client, std::shared_ptr<const std::vector<std::uint8_t>> data) {
  impl_->on_session(client, [m = Outgoing{nullptr, std::move(data), {}}](Impl::Session& s) mutable { s.enqueue(std::move(m)); });
}

void WsServer::close_client(ClientId client, std::string why) {
  impl_->on_session(client, [impl = impl_.get(), client, why = std::move(why)](Impl::Session& s) {
    spdlog::warn("foxglove bridge: client {} closed: {}", client, why);
    s.close_with(websocket::close_code::policy_error, why);
  });
}

WsStats WsServer::stats() const {
  WsStats s;
  s.clients_accepted = impl_->accepted;
  s.handshakes_refused = impl_->refused;
  s.dropped_slow = impl_->dropped_slow;
  s.closed_oversized = impl_->oversized;
  s.messages_sent = impl_->sent;
  s.bytes_sent = impl_->sent_bytes;
  s.clients_now = impl_->clients_now;
  return s;
}

}  // namespace flightsim::foxglove
