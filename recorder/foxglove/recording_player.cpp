// SPDX-License-Identifier: MIT
#include "recording_player.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <thread>

#include <spdlog/spdlog.h>

#include "bus/cdr_decode.hpp"
#include "bus/cdr_step.hpp"
#include "mcap/mcap_reader.hpp"

namespace flightsim::foxglove {
using nlohmann::json;
using Clock = std::chrono::steady_clock;

Recording load_recording(const std::filesystem::path& file) {
  const mcap::McapReader reader(file);
  Recording rec;
  std::map<std::uint16_t, std::uint32_t> topic_of;
  std::set<std::uint16_t> state_channels, run_info_channels;
  for (const auto& [id, ch] : reader.channels()) {
    Recording::Topic t{"", {ch.topic, ch.message_encoding, "", "", ""}};
    if (const auto s = reader.schemas().find(ch.schema_id); s != reader.schemas().end()) {
      t.channel.schema_name = s->second.name;
      t.channel.schema_encoding = s->second.encoding;
      t.channel.schema.assign(s->second.data.begin(), s->second.data.end());
    }
    if (const auto type = ch.metadata.find("dds.type_name"); type != ch.metadata.end()) t.dds_type_name = type->second;
    if (t.dds_type_name == bus::state_type_name) state_channels.insert(id);
    if (t.dds_type_name == "flightsim::msg::dds_::RunInfo_") run_info_channels.insert(id);
    topic_of[id] = static_cast<std::uint32_t>(rec.topics.size());
    rec.topics.push_back(std::move(t));
  }
  reader.for_each_message(
      [&](const mcap::MessageView& m) {
        Recording::Message msg;
        msg.topic = topic_of.at(m.channel_id);
        msg.bytes.assign(m.data.begin(), m.data.end());
        if (state_channels.contains(m.channel_id)) {
          msg::State s;
          if (bus::decode_cdr(m.data, s)) {
            msg.state_time_s = s.time_s();
            rec.states.emplace_back(s.time_s(), rec.messages.size());
          }
        } else if (run_info_channels.contains(m.channel_id) && rec.info.empty()) {
          msg::RunInfo info;
          if (bus::decode_cdr(m.data, info)) {
            char dt[32];
            std::snprintf(dt, sizeof dt, "%.17g", info.dt_s());
            rec.info = {{"run_id", info.run_id()}, {"dt_s", dt}, {"steps", std::to_string(info.steps())}};
          }
        }
        rec.messages.push_back(std::move(msg));
      },
      mcap::ReadOrder::log_time);
  spdlog::info("foxglove bridge: {} messages, {} states, {:.2f} s of flight from {}", rec.messages.size(), rec.states.size(),
               rec.duration_s(), file.string());
  return rec;
}

namespace {

// The recording's step from its run_info, known before the first message is played: a run_info
// that reached the recorder after the first steps' messages (discovery order) would otherwise
// leave those stamped with the last state's time instead of step x dt.
double recorded_dt_s(const Recording& r) {
  const auto it = r.info.find("dt_s");
  return it == r.info.end() ? 0.0 : std::strtod(it->second.c_str(), nullptr);
}

}  // namespace

RecordingPlayer::RecordingPlayer(Recording recording, FoxgloveServer& server, PlaybackOptions options)
    : rec_(std::move(recording)),
      server_(server),
      bridge_(server, recorded_dt_s(rec_)),
      speed_(options.speed),
      paused_(options.paused) {
  for (const Recording::Topic& t : rec_.topics) bridge_topic_.push_back(bridge_.add_topic(t.dds_type_name, t.channel));
  server_.declare_parameters({{"playback.paused", paused_}, {"playback.speed", speed_}, {"playback.seek_s", 0.0}},
                             [this](const std::string& name, const json& value) { return set_parameter(name, value); });
}

std::size_t RecordingPlayer::index_at(double time_s) const {
  const auto it = std::lower_bound(rec_.states.begin(), rec_.states.end(), time_s - 1e-9,
                                   [](const auto& s, double t) { return s.first < t; });
  return it == rec_.states.end() ? rec_.messages.size() : it->second;
}

json RecordingPlayer::set_parameter(const std::string& name, const json& value) {
  const std::lock_guard lock(mutex_);
  if (name == "playback.paused" && value.is_boolean()) paused_ = value.get<bool>();
  else if (name == "playback.speed" && value.is_number() && value.get<double>() > 0.0) speed_ = value.get<double>();
  else if (name == "playback.seek_s" && value.is_number()) seek_s_ = std::max(0.0, value.get<double>());
  else spdlog::warn("foxglove bridge: parameter {} = {} refused", name, value.dump());
  changed_.notify_all();
  if (name == "playback.paused") return paused_;
  if (name == "playback.speed") return speed_;
  return seek_s_.value_or(0.0);
}

void RecordingPlayer::run(const std::function<bool()>& stop) {
  std::size_t next = 0;
  // Pacing: a state of time t is sent at anchor_wall + (t - anchor_sim) / speed.
  std::optional<double> anchor_sim;
  Clock::time_point anchor_wall;
  double anchor_speed = speed_;
  bool ended = false;
  // From the first subscription, and a moment more: a client subscribes channel by channel.
  while (!stop() && !server_.has_any_subscription()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  while (!stop()) {
    std::unique_lock lock(mutex_);
    if (seek_s_) {
      next = index_at(*seek_s_);
      spdlog::info("foxglove bridge: seek to {:.3f} s (message {})", *seek_s_, next);
      seek_s_.reset();
      anchor_sim.reset();
      ended = false;
      bridge_.restart();
    }
    if (paused_ || next >= rec_.messages.size()) {
      if (next >= rec_.messages.size() && !ended) {
        ended = true;
        lock.unlock();
        server_.broadcast_status(StatusLevel::info, "end of recording");
        spdlog::info("foxglove bridge: end of the recording; a seek plays it again");
        continue;
      }
      anchor_sim.reset();  // resume from where it stands
      changed_.wait_for(lock, std::chrono::milliseconds(50));
      continue;
    }
    const Recording::Message& m = rec_.messages[next];
    if (m.state_time_s) {
      if (!anchor_sim || anchor_speed != speed_) {
        anchor_sim = *m.state_time_s;
        anchor_wall = Clock::now();
        anchor_speed = speed_;
      }
      const auto due = anchor_wall + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>((*m.state_time_s - *anchor_sim) / speed_));
      if (Clock::now() < due) {
        changed_.wait_until(lock, std::min(due, Clock::now() + std::chrono::milliseconds(50)));
        continue;  // a parameter may have changed
      }
    }
    lock.unlock();
    bridge_.on_message(bridge_topic_[m.topic], m.bytes);
    ++next;
  }
}

}  // namespace flightsim::foxglove
