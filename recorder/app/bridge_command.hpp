// SPDX-License-Identifier: MIT
// `recorder bridge` (a live run to Foxglove) and `recorder serve FILE` (a recording).
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "recording_player.hpp"
#include "ws_server.hpp"

namespace flightsim::recorder {

struct BridgeCommandOptions {
  int domain_id = 0;
  std::string partition;  // run/<run-id>
  std::string topics = ".*";
  std::map<std::string, std::string> info;  // serverInfo metadata: dt_s, steps (the launcher's)
  foxglove::WsServerOptions ws;
};

// Both: exit 2 when the port cannot be had (named), 0 when stopped by a signal.
int bridge_command(const BridgeCommandOptions& options);
int serve_command(const std::filesystem::path& file, const foxglove::WsServerOptions& ws, foxglove::PlaybackOptions playback);

}  // namespace flightsim::recorder
