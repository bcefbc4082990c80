// SPDX-License-Identifier: MIT
// The live bridge's end of the bus recorder: the recorder's schemas and channels become the
// bridge's topics (the DDS type name from the channel's metadata), its messages the bridge's.
#pragma once

#include <map>
#include <mutex>
#include <string>

#include "flight_bridge.hpp"
#include "message_sink.hpp"

namespace flightsim::foxglove {

class FoxgloveSink final : public recorder::MessageSink {
 public:
  FoxgloveSink(FoxgloveServer& server, double dt_s) : bridge_(server, dt_s) {}

  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::span<const std::uint8_t> data) override;
  std::uint16_t add_channel(std::string_view topic, std::string_view message_encoding, std::uint16_t schema_id,
                            const mcap::StringMap& metadata) override;
  void write(std::uint16_t channel, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> data) override;

  [[nodiscard]] BridgeStats stats() const;

 private:
  struct Schema {
    std::string name, encoding, text;
  };
  mutable std::mutex mutex_;
  FlightBridge bridge_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::tuple<std::string, std::uint16_t, std::string>, std::uint16_t> channel_ids_;  // (topic, schema, type)
  std::map<std::uint16_t, std::uint32_t> topic_of_;  // channel id -> the bridge's topic
};

}  // namespace flightsim::foxglove
