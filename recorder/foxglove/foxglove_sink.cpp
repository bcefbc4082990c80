// SPDX-License-Identifier: MIT
#include "foxglove_sink.hpp"

namespace flightsim::foxglove {

std::uint16_t FoxgloveSink::add_schema(std::string_view name, std::string_view encoding, std::span<const std::uint8_t> data) {
  const std::lock_guard lock(mutex_);
  const Schema s{std::string(name), std::string(encoding), std::string(reinterpret_cast<const char*>(data.data()), data.size())};
  for (const auto& [id, known] : schemas_) {
    if (known.name == s.name && known.encoding == s.encoding && known.text == s.text) return id;
  }
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_[id] = s;
  return id;
}

std::uint16_t FoxgloveSink::add_channel(std::string_view topic, std::string_view message_encoding, std::uint16_t schema_id,
                                        const mcap::StringMap& metadata) {
  const std::lock_guard lock(mutex_);
  const auto type_it = metadata.find("dds.type_name");
  const std::string type = type_it == metadata.end() ? std::string() : type_it->second;
  // One Foxglove channel per topic and type: the recorder's channels per QoS class or
  // partition of the same topic are one stream to a viewer.
  const auto key = std::make_tuple(std::string(topic), schema_id, type);
  if (auto it = channel_ids_.find(key); it != channel_ids_.end()) return it->second;
  const Schema* s = schemas_.contains(schema_id) ? &schemas_.at(schema_id) : nullptr;
  ChannelSpec spec{std::string(topic), std::string(message_encoding), s != nullptr ? s->name : type,
                   s != nullptr ? s->text : std::string(), s != nullptr ? s->encoding : std::string()};
  const auto id = static_cast<std::uint16_t>(channel_ids_.size() + 1);
  channel_ids_[key] = id;
  topic_of_[id] = bridge_.add_topic(type, spec);
  return id;
}

void FoxgloveSink::write(std::uint16_t channel, std::uint32_t, std::uint64_t, std::uint64_t, std::span<const std::uint8_t> data) {
  const std::lock_guard lock(mutex_);
  if (auto it = topic_of_.find(channel); it != topic_of_.end()) bridge_.on_message(it->second, data);
}

BridgeStats FoxgloveSink::stats() const {
  const std::lock_guard lock(mutex_);
  return bridge_.stats();
}

}  // namespace flightsim::foxglove
