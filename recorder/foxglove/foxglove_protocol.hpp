// SPDX-License-Identifier: MIT
// The Foxglove WebSocket protocol, v1 (subprotocol foxglove.websocket.v1,
// https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md), as plain data: the server's
// JSON messages and binary frames, and the client's requests parsed. No sockets here.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace flightsim::foxglove {

inline constexpr std::string_view subprotocol = "foxglove.websocket.v1";

struct ChannelSpec {
  std::string topic;
  std::string encoding;         // cdr, json
  std::string schema_name;      // flightsim::msg::State, foxglove.SceneUpdate
  std::string schema;           // the schema text (OMG IDL, JSON Schema)
  std::string schema_encoding;  // omgidl, jsonschema
};

struct ServerInfo {
  std::string name;
  std::vector<std::string> capabilities;  // time, parameters, parametersSubscribe
  std::map<std::string, std::string> metadata;
};

enum class StatusLevel : int { info = 0, warning = 1, error = 2 };

// Server -> client, text.
[[nodiscard]] std::string server_info_json(const ServerInfo& info);
[[nodiscard]] std::string advertise_json(const std::vector<std::pair<std::uint32_t, ChannelSpec>>& channels);
[[nodiscard]] std::string status_json(StatusLevel level, std::string_view message);
// parameterValues: `parameters` is name -> value; `id` echoes the request's (empty: none).
[[nodiscard]] std::string parameter_values_json(const std::map<std::string, nlohmann::json>& parameters,
                                                std::string_view id = {});

// Server -> client, binary (little-endian): op 1 message data (subscription id, timestamp ns,
// payload) and op 2 time.
[[nodiscard]] std::vector<std::uint8_t> message_data_frame(std::uint32_t subscription_id, std::uint64_t timestamp_ns,
                                                           std::span<const std::uint8_t> payload);
[[nodiscard]] std::vector<std::uint8_t> time_frame(std::uint64_t timestamp_ns);

// Client -> server, text.
struct Subscribe {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  // (subscription id, channel id)
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct GetParameters {
  std::vector<std::string> names;  // empty: all
  std::string id;
};
struct SetParameters {
  std::map<std::string, nlohmann::json> values;
  std::string id;
};
struct SubscribeParameterUpdates {
  std::vector<std::string> names;
  bool subscribe = true;  // false: unsubscribeParameterUpdates
};
// An operation this server does not offer (advertise, services ...): answered with a status.
struct Unsupported {
  std::string op;
};
using ClientRequest = std::variant<Subscribe, Unsubscribe, GetParameters, SetParameters, SubscribeParameterUpdates, Unsupported>;

// Throws std::invalid_argument naming what is wrong (not JSON, no "op", a field of the wrong
// kind); the server then closes that client.
[[nodiscard]] ClientRequest parse_client_request(std::string_view text);

}  // namespace flightsim::foxglove
