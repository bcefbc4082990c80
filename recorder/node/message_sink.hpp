// SPDX-License-Identifier: MIT
// Where the bus recorder's channels and messages go: an MCAP file (McapFileSink, `recorder
// record`) or anything else that takes them in the same form (the Foxglove bridge). Schemas
// and channels are added from the recorder's discovery thread, messages written from its
// writing thread: a sink guards what the two share.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "mcap/mcap_writer.hpp"

namespace flightsim::recorder {

class MessageSink {
 public:
  virtual ~MessageSink() = default;
  // Ids as McapWriter's: an identical schema or channel returns the earlier id.
  virtual std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::span<const std::uint8_t> data) = 0;
  virtual std::uint16_t add_channel(std::string_view topic, std::string_view message_encoding, std::uint16_t schema_id,
                                    const mcap::StringMap& metadata) = 0;
  virtual void write(std::uint16_t channel, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                     std::span<const std::uint8_t> data) = 0;
  virtual void end_chunk() {}                                                  // a checkpoint: to disk now
  virtual void write_metadata(std::string_view /*name*/, const mcap::StringMap& /*entries*/) {}
  virtual void close() {}
};

class McapFileSink final : public MessageSink {
 public:
  McapFileSink(const std::filesystem::path& path, mcap::WriterOptions options) : writer_(path, std::move(options)) {}
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::span<const std::uint8_t> data) override {
    return writer_.add_schema(name, encoding, data);
  }
  std::uint16_t add_channel(std::string_view topic, std::string_view message_encoding, std::uint16_t schema_id,
                            const mcap::StringMap& metadata) override {
    return writer_.add_channel(topic, message_encoding, schema_id, metadata);
  }
  void write(std::uint16_t channel, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> data) override {
    writer_.write(channel, sequence, log_time_ns, publish_time_ns, data);
  }
  void end_chunk() override { writer_.end_chunk(); }
  void write_metadata(std::string_view name, const mcap::StringMap& entries) override { writer_.write_metadata(name, entries); }
  void close() override { writer_.close(); }
  [[nodiscard]] mcap::McapWriter& writer() noexcept { return writer_; }

 private:
  mcap::McapWriter writer_;
};

}  // namespace flightsim::recorder
