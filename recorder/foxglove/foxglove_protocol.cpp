// SPDX-License-Identifier: MIT
#include "foxglove_protocol.hpp"

#include <stdexcept>

namespace flightsim::foxglove {
using nlohmann::json;

namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

const json& field(const json& j, const char* name, json::value_t kind, const char* kind_name) {
  const auto it = j.find(name);
  if (it == j.end()) throw std::invalid_argument(std::string("no \"") + name + "\" field");
  const bool ok = kind == json::value_t::number_unsigned ? it->is_number_unsigned() : it->type() == kind;
  if (!ok) throw std::invalid_argument(std::string("\"") + name + "\" is " + it->type_name() + ", expected " + kind_name);
  return *it;
}

std::uint32_t id_of(const json& j, const char* name) {
  const json& v = field(j, name, json::value_t::number_unsigned, "an unsigned integer");
  if (v.get<std::uint64_t>() > 0xffffffffu) throw std::invalid_argument(std::string("\"") + name + "\" exceeds 32 bits");
  return v.get<std::uint32_t>();
}

std::vector<std::string> names_of(const json& j) {
  std::vector<std::string> names;
  if (!j.contains("parameterNames")) return names;
  for (const json& n : field(j, "parameterNames", json::value_t::array, "an array")) {
    if (!n.is_string()) throw std::invalid_argument("\"parameterNames\" holds a " + std::string(n.type_name()));
    names.push_back(n.get<std::string>());
  }
  return names;
}

std::string optional_id(const json& j) {
  const auto it = j.find("id");
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::string server_info_json(const ServerInfo& info) {
  json j{{"op", "serverInfo"}, {"name", info.name}, {"capabilities", info.capabilities},
         {"supportedEncodings", json::array()}, {"metadata", info.metadata}};
  return j.dump();
}

std::string advertise_json(const std::vector<std::pair<std::uint32_t, ChannelSpec>>& channels) {
  json list = json::array();
  for (const auto& [id, c] : channels) {
    list.push_back({{"id", id}, {"topic", c.topic}, {"encoding", c.encoding}, {"schemaName", c.schema_name},
                    {"schema", c.schema}, {"schemaEncoding", c.schema_encoding}});
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string status_json(StatusLevel level, std::string_view message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string parameter_values_json(const std::map<std::string, json>& parameters, std::string_view id) {
  json list = json::array();
  for (const auto& [name, value] : parameters) {
    json p{{"name", name}, {"value", value}};
    if (value.is_number_float()) p["type"] = "float64";
    list.push_back(std::move(p));
  }
  json j{{"op", "parameterValues"}, {"parameters", std::move(list)}};
  if (!id.empty()) j["id"] = id;
  return j.dump();
}

std::vector<std::uint8_t> message_data_frame(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                             std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out;
  out.reserve(13 + payload.size());
  out.push_back(1);
  put_u32(out, subscription_id);
  put_u64(out, timestamp_ns);
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

std::vector<std::uint8_t> time_frame(std::uint64_t timestamp_ns) {
  std::vector<std::uint8_t> out{2};
  put_u64(out, timestamp_ns);
  return out;
}

ClientRequest parse_client_request(std::string_view text) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument("not JSON");
  if (!j.is_object()) throw std::invalid_argument(std::string("a JSON ") + j.type_name() + ", expected an object");
  const std::string op = field(j, "op", json::value_t::string, "a string").get<std::string>();
  if (op == "subscribe") {
    Subscribe s;
    for (const json& e : field(j, "subscriptions", json::value_t::array, "an array")) {
      if (!e.is_object()) throw std::invalid_argument("a subscription is not an object");
      s.subscriptions.emplace_back(id_of(e, "id"), id_of(e, "channelId"));
    }
    return s;
  }
  if (op == "unsubscribe") {
    Unsubscribe u;
    for (const json& e : field(j, "subscriptionIds", json::value_t::array, "an array")) {
      if (!e.is_number_unsigned() || e.get<std::uint64_t>() > 0xffffffffu)
        throw std::invalid_argument("a subscription id is not a 32-bit unsigned integer");
      u.subscription_ids.push_back(e.get<std::uint32_t>());
    }
    return u;
  }
  if (op == "getParameters") return GetParameters{names_of(j), optional_id(j)};
  if (op == "setParameters") {
    SetParameters s;
    s.id = optional_id(j);
    for (const json& p : field(j, "parameters", json::value_t::array, "an array")) {
      if (!p.is_object()) throw std::invalid_argument("a parameter is not an object");
      const std::string name = field(p, "name", json::value_t::string, "a string").get<std::string>();
      s.values[name] = p.contains("value") ? p.at("value") : json();
    }
    return s;
  }
  if (op == "subscribeParameterUpdates" || op == "unsubscribeParameterUpdates")
    return SubscribeParameterUpdates{names_of(j), op == "subscribeParameterUpdates"};
  return Unsupported{op};
}

}  // namespace flightsim::foxglove
