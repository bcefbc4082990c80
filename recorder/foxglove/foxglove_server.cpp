// SPDX-License-Identifier: MIT
#include "foxglove_server.hpp"

#include <algorithm>

#include <spdlog/spdlog.h>

namespace flightsim::foxglove {
using nlohmann::json;

namespace {
WsServerOptions with_subprotocol(WsServerOptions o) {
  o.subprotocol = std::string(subprotocol);
  return o;
}
}  // namespace

FoxgloveServer::FoxgloveServer(WsServerOptions options, ServerInfo info)
    : info_(std::move(info)), ws_(with_subprotocol(std::move(options)), *this) {}

FoxgloveServer::~FoxgloveServer() { ws_.stop(); }

void FoxgloveServer::send_text(ClientId client, std::string text) {
  ws_.send_text(client, std::make_shared<const std::string>(std::move(text)));
}

void FoxgloveServer::send_frame(ClientId client, std::vector<std::uint8_t> frame) {
  ++frames_;
  ws_.send_binary(client, std::make_shared<const std::vector<std::uint8_t>>(std::move(frame)));
}

std::uint32_t FoxgloveServer::add_channel(ChannelSpec spec, bool latched) {
  const std::lock_guard lock(mutex_);
  const std::uint32_t id = next_channel_++;
  const std::string advert = advertise_json({{id, spec}});
  channels_[id] = Channel{std::move(spec), latched, nullptr, 0};
  for (const auto& [client, c] : clients_) send_text(client, advert);
  return id;
}

void FoxgloveServer::publish(std::uint32_t channel, std::uint64_t timestamp_ns, std::span<const std::uint8_t> payload) {
  const std::lock_guard lock(mutex_);
  ++published_;
  const auto ch = channels_.find(channel);
  if (ch == channels_.end()) return;
  if (ch->second.latched) {
    ch->second.last = std::make_shared<const std::vector<std::uint8_t>>(payload.begin(), payload.end());
    ch->second.last_time_ns = timestamp_ns;
  }
  for (const auto& [client, c] : clients_) {
    const auto sub = c.subscription_of.find(channel);
    if (sub != c.subscription_of.end()) send_frame(client, message_data_frame(sub->second, timestamp_ns, payload));
  }
}

void FoxgloveServer::broadcast_time(std::uint64_t timestamp_ns) {
  const std::lock_guard lock(mutex_);
  if (clients_.empty()) return;
  const auto frame = std::make_shared<const std::vector<std::uint8_t>>(time_frame(timestamp_ns));
  for (const auto& [client, c] : clients_) ws_.send_binary(client, frame);
}

void FoxgloveServer::broadcast_status(StatusLevel level, const std::string& message) {
  const std::lock_guard lock(mutex_);
  const auto text = std::make_shared<const std::string>(status_json(level, message));
  for (const auto& [client, c] : clients_) ws_.send_text(client, text);
}

void FoxgloveServer::declare_parameters(std::map<std::string, json> initial, ParameterSetter setter) {
  const std::lock_guard lock(mutex_);
  parameters_ = std::move(initial);
  setter_ = std::move(setter);
}

void FoxgloveServer::update_parameter(const std::string& name, const json& value) {
  const std::lock_guard lock(mutex_);
  parameters_[name] = value;
  const std::string text = parameter_values_json({{name, value}});
  for (const auto& [client, c] : clients_) {
    if (c.parameter_updates.contains(name)) send_text(client, text);
  }
}

bool FoxgloveServer::has_subscribers(std::uint32_t channel) const {
  const std::lock_guard lock(mutex_);
  for (const auto& [client, c] : clients_) {
    if (c.subscription_of.contains(channel)) return true;
  }
  return false;
}

bool FoxgloveServer::has_any_subscription() const {
  const std::lock_guard lock(mutex_);
  for (const auto& [client, c] : clients_) {
    if (!c.subscription_of.empty()) return true;
  }
  return false;
}

FoxgloveStats FoxgloveServer::stats() const {
  FoxgloveStats s;
  s.ws = ws_.stats();
  s.malformed_requests = malformed_;
  s.messages_published = published_;
  s.frames_queued = frames_;
  return s;
}

void FoxgloveServer::on_open(ClientId client) {
  const std::lock_guard lock(mutex_);
  clients_[client] = Client{};
  send_text(client, server_info_json(info_));
  if (!channels_.empty()) {
    std::vector<std::pair<std::uint32_t, ChannelSpec>> all;
    for (const auto& [id, ch] : channels_) all.emplace_back(id, ch.spec);
    send_text(client, advertise_json(all));
  }
  spdlog::info("foxglove bridge: client {} connected ({} now)", client, clients_.size());
}

void FoxgloveServer::on_close(ClientId client) {
  const std::lock_guard lock(mutex_);
  clients_.erase(client);
  spdlog::info("foxglove bridge: client {} left ({} now)", client, clients_.size());
}

void FoxgloveServer::on_binary(ClientId client, std::span<const std::uint8_t> data) {
  // Client publishing and service calls are not offered (no such capability is advertised).
  ++malformed_;
  ws_.close_client(client, "a binary message (" + std::to_string(data.size()) +
                               " bytes): this server offers no client publishing or services");
}

void FoxgloveServer::on_text(ClientId client, std::string_view text) {
  ClientRequest request;
  try {
    request = parse_client_request(text);
  } catch (const std::exception& e) {
    ++malformed_;
    const std::string head(text.substr(0, 80));
    ws_.close_client(client, std::string("malformed request (") + e.what() + "): " + head);
    return;
  }
  const std::lock_guard lock(mutex_);
  handle(client, request);
}

void FoxgloveServer::handle(ClientId client, const ClientRequest& request) {
  const auto cit = clients_.find(client);
  if (cit == clients_.end()) return;
  Client& c = cit->second;
  if (const auto* s = std::get_if<Subscribe>(&request)) {
    for (const auto& [sub, channel] : s->subscriptions) {
      const auto ch = channels_.find(channel);
      if (ch == channels_.end()) {
        send_text(client, status_json(StatusLevel::warning, "no channel " + std::to_string(channel)));
        continue;
      }
      if (c.channel_of.contains(sub) || c.subscription_of.contains(channel)) {
        send_text(client, status_json(StatusLevel::warning, "subscription " + std::to_string(sub) + " or channel " +
                                                                std::to_string(channel) + " already subscribed"));
        continue;
      }
      c.channel_of[sub] = channel;
      c.subscription_of[channel] = sub;
      if (ch->second.last) send_frame(client, message_data_frame(sub, ch->second.last_time_ns, *ch->second.last));
    }
  } else if (const auto* u = std::get_if<Unsubscribe>(&request)) {
    for (const std::uint32_t sub : u->subscription_ids) {
      const auto it = c.channel_of.find(sub);
      if (it == c.channel_of.end()) continue;
      c.subscription_of.erase(it->second);
      c.channel_of.erase(it);
    }
  } else if (const auto* g = std::get_if<GetParameters>(&request)) {
    std::map<std::string, json> values;
    for (const auto& [name, v] : parameters_) {
      if (g->names.empty() || std::find(g->names.begin(), g->names.end(), name) != g->names.end()) values[name] = v;
    }
    send_text(client, parameter_values_json(values, g->id));
  } else if (const auto* set = std::get_if<SetParameters>(&request)) {
    std::map<std::string, json> changed;
    for (const auto& [name, value] : set->values) {
      if (!parameters_.contains(name) || !setter_) {
        send_text(client, status_json(StatusLevel::warning, "no parameter " + name));
        continue;
      }
      parameters_[name] = changed[name] = setter_(name, value);
    }
    if (!set->id.empty()) send_text(client, parameter_values_json(changed, set->id));
    for (const auto& [other, oc] : clients_) {
      std::map<std::string, json> theirs;
      for (const auto& [name, v] : changed) {
        if (oc.parameter_updates.contains(name)) theirs[name] = v;
      }
      if (!theirs.empty()) send_text(other, parameter_values_json(theirs));
    }
  } else if (const auto* p = std::get_if<SubscribeParameterUpdates>(&request)) {
    for (const std::string& name : p->names) {
      if (p->subscribe) c.parameter_updates.insert(name);
      else c.parameter_updates.erase(name);
    }
    if (p->names.empty() && p->subscribe) {  // no names: all of them
      for (const auto& [name, v] : parameters_) c.parameter_updates.insert(name);
    }
  } else if (const auto* x = std::get_if<Unsupported>(&request)) {
    send_text(client, status_json(StatusLevel::warning, "operation '" + x->op + "' is not offered by this server"));
  }
}

}  // namespace flightsim::foxglove
