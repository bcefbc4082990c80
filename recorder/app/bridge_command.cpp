// SPDX-License-Identifier: MIT
#include "bridge_command.hpp"

#include <chrono>
#include <cstdlib>
#include <thread>

#include <spdlog/spdlog.h>

#include "bus/heartbeat.hpp"
#include "bus_recorder.hpp"
#include "foxglove_server.hpp"
#include "foxglove_sink.hpp"
#include "util/stop_flag.hpp"

namespace flightsim::recorder {
using Clock = std::chrono::steady_clock;

namespace {

void log_stats(const foxglove::FoxgloveServer& server, const foxglove::BridgeStats& b) {
  const foxglove::FoxgloveStats s = server.stats();
  spdlog::info("foxglove bridge: {} clients now ({} in all, {} refused), {} messages in ({} undecodable), {} scenes "
               "({:.1f} MB), {} frames ({:.1f} MB) sent; dropped slow {}, closed for oversized {} and malformed {} requests",
               s.ws.clients_now, s.ws.clients_accepted, s.ws.handshakes_refused, b.messages, b.undecodable, b.scenes,
               b.scene_bytes / 1e6, s.ws.messages_sent, s.ws.bytes_sent / 1e6, s.ws.dropped_slow, s.ws.closed_oversized,
               s.malformed_requests);
}

std::string url(const foxglove::FoxgloveServer& server, const foxglove::WsServerOptions& ws) {
  return "ws://" + (ws.bind_address == "0.0.0.0" ? std::string("localhost") : ws.bind_address) + ":" +
         std::to_string(server.port());
}

}  // namespace

int bridge_command(const BridgeCommandOptions& options) {
  const std::string run_id = options.partition.rfind("run/", 0) == 0 ? options.partition.substr(4) : options.partition;
  std::map<std::string, std::string> info = options.info;
  info["source"] = "live";
  info["run_id"] = run_id;
  std::unique_ptr<foxglove::FoxgloveServer> server;
  try {
    server = std::make_unique<foxglove::FoxgloveServer>(
        options.ws, foxglove::ServerInfo{"flightsim " + run_id, {"time"}, info});
  } catch (const foxglove::PortInUse& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  const auto dt = options.info.find("dt_s");
  auto sink = std::make_shared<foxglove::FoxgloveSink>(*server, dt == options.info.end() ? 0.0 : std::atof(dt->second.c_str()));
  RecordOptions rec;
  rec.domain_id = options.domain_id;
  rec.partition = options.partition;
  rec.topics = options.topics;
  rec.sink = sink;
  rec.process_name = "foxglove_bridge";
  server->start();
  BusRecorder bus(rec);
  bus::Heartbeat heartbeat(bus.status_participant());
  spdlog::info("foxglove bridge: partition '{}' of domain {} on {} (Foxglove: Open connection, Foxglove WebSocket)",
               options.partition, options.domain_id, url(*server, options.ws));
  auto last_log = Clock::now();
  while (!util::stop_requested()) {
    heartbeat.beat("ready", static_cast<std::int64_t>(bus.messages_written()));
    if (Clock::now() - last_log > std::chrono::seconds(10)) {
      log_stats(*server, sink->stats());
      last_log = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  bus.stop();
  server->stop();
  log_stats(*server, sink->stats());
  return 0;
}

int serve_command(const std::filesystem::path& file, const foxglove::WsServerOptions& ws, foxglove::PlaybackOptions playback) {
  foxglove::Recording recording;
  try {
    recording = foxglove::load_recording(file);
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", file.string(), e.what());
    return 1;
  }
  foxglove::ServerInfo info{"flightsim " + file.filename().string(), {"time", "parameters", "parametersSubscribe"},
                            recording.info};
  info.metadata["source"] = "recording";
  info.metadata["file"] = file.string();
  std::unique_ptr<foxglove::FoxgloveServer> server;
  try {
    server = std::make_unique<foxglove::FoxgloveServer>(ws, std::move(info));
  } catch (const foxglove::PortInUse& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
  foxglove::RecordingPlayer player(std::move(recording), *server, playback);
  server->start();
  spdlog::info("foxglove bridge: serving {} on {}; parameters playback.paused, playback.speed, playback.seek_s",
               file.string(), url(*server, ws));
  auto last_log = Clock::now();
  player.run([&] {
    if (Clock::now() - last_log > std::chrono::seconds(10)) {
      log_stats(*server, player.stats());
      last_log = Clock::now();
    }
    return util::stop_requested();
  });
  server->stop();
  log_stats(*server, player.stats());
  return 0;
}

}  // namespace flightsim::recorder
