// SPDX-License-Identifier: MIT
// A recording served to Foxglove (`recorder serve FILE`): its messages in log-time order
// through the FlightBridge, paced by simulated time (states at their time_s over `speed`),
// with play, pause, speed and seek as the server's parameters playback.paused,
// playback.speed and playback.seek_s (the v1 protocol's control of a server's playback).
// At the end it says so in a status message and waits: a seek plays again.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "flight_bridge.hpp"

namespace flightsim::foxglove {

// A recording in memory, in log-time order, with what the server says about it.
struct Recording {
  struct Topic {
    std::string dds_type_name;
    ChannelSpec channel;
  };
  struct Message {
    std::uint32_t topic = 0;             // index into topics
    std::optional<double> state_time_s;  // the states' simulated time
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Topic> topics;
  std::vector<Message> messages;
  std::vector<std::pair<double, std::size_t>> states;  // (time_s, message index), in order
  std::map<std::string, std::string> info;             // run_id, dt_s, steps (from its run_info)
  [[nodiscard]] double duration_s() const noexcept { return states.empty() ? 0.0 : states.back().first; }
};

// Throws mcap::McapError naming the place of any damage.
[[nodiscard]] Recording load_recording(const std::filesystem::path& file);

struct PlaybackOptions {
  double speed = 1.0;
  bool paused = false;
};

class RecordingPlayer {
 public:
  // Advertises the recording's channels and declares the playback parameters on `server`.
  RecordingPlayer(Recording recording, FoxgloveServer& server, PlaybackOptions options);

  // Plays until `stop()` is true (checked at least every 50 ms), from 0.3 s after the first
  // client subscribes to something (so that it sees the flight from its start).
  void run(const std::function<bool()>& stop);

  [[nodiscard]] const BridgeStats& stats() const noexcept { return bridge_.stats(); }

 private:
  nlohmann::json set_parameter(const std::string& name, const nlohmann::json& value);  // server's thread
  [[nodiscard]] std::size_t index_at(double time_s) const;

  Recording rec_;
  FoxgloveServer& server_;
  FlightBridge bridge_;
  std::vector<std::uint32_t> bridge_topic_;  // per recording topic

  std::mutex mutex_;  // the playback state below
  std::condition_variable changed_;
  double speed_;
  bool paused_;
  std::optional<double> seek_s_;
};

}  // namespace flightsim::foxglove
