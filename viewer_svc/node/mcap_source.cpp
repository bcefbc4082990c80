// SPDX-License-Identifier: MIT
#include "viewer_svc/node/mcap_source.hpp"

#include <cstring>
#include <functional>
#include <map>
#include <span>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <spdlog/spdlog.h>

#include "bus/cdr_decode.hpp"
#include "bus/topics.hpp"
#include "mcap/mcap_reader.hpp"
#include "util/stop_flag.hpp"

namespace flightsim::viewer {
namespace {

template <class Msg>
std::function<bool(std::span<const std::uint8_t>)> handler(void (ViewerPipeline::*on)(const Msg&), ViewerPipeline& p) {
  return [on, &p](std::span<const std::uint8_t> data) {
    Msg m;
    if (!bus::decode_cdr(data, m)) return false;
    (p.*on)(m);
    return true;
  };
}

}  // namespace

ReplaySummary replay_recording(const std::filesystem::path& file, ViewerPipeline& pipeline) {
  mcap::ReaderOptions options;
  options.tolerate_truncation = true;
  const mcap::McapReader reader(file, options);
  if (!reader.damage().empty()) spdlog::warn("viewer: {} is damaged, reading up to it: {}", file.string(), reader.damage());
  const std::map<std::string, std::function<bool(std::span<const std::uint8_t>)>> by_topic{
      {bus::topic_name(bus::TopicKind::run_info), handler(&ViewerPipeline::on_run_info, pipeline)},
      {bus::topic_name(bus::TopicKind::surface_mesh), handler(&ViewerPipeline::on_surface_mesh, pipeline)},
      {bus::topic_name(bus::TopicKind::state), handler(&ViewerPipeline::on_state, pipeline)},
      {bus::topic_name(bus::TopicKind::rotor_cmd), handler(&ViewerPipeline::on_rotor_cmd, pipeline)},
      {bus::topic_name(bus::TopicKind::field_slice), handler(&ViewerPipeline::on_field_slice, pipeline)}};
  std::map<std::uint16_t, const std::function<bool(std::span<const std::uint8_t>)>*> by_channel;
  for (const auto& [id, channel] : reader.channels()) {
    if (const auto it = by_topic.find(channel.topic); it != by_topic.end()) by_channel[id] = &it->second;
  }
  ReplaySummary summary;
  reader.for_each_message(
      [&](const mcap::MessageView& m) {
        if (util::stop_requested()) return;
        const auto it = by_channel.find(m.channel_id);
        if (it == by_channel.end()) return;
        if ((*it->second)(m.data)) {
          ++summary.messages_used;
          pipeline.pump();
        } else {
          ++summary.messages_undecodable;
        }
      },
      mcap::ReadOrder::log_time);
  pipeline.finish();
  if (summary.messages_undecodable > 0) spdlog::warn("viewer: {} messages of {} did not decode", summary.messages_undecodable, file.string());
  return summary;
}

}  // namespace flightsim::viewer
