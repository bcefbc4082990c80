// SPDX-License-Identifier: MIT
#pragma once
// Writes an indexed, chunked MCAP file (https://mcap.dev/spec):
//   magic, Header, { Chunk(Schema|Channel|Message...), Message Index per channel } ..., Metadata ...,
//   Data End, summary (Schema, Channel, Statistics, Chunk Index, Metadata Index),
//   Summary Offset per group, Footer, magic.
// Records go straight to the file and the file is flushed after every chunk, so a process that
// dies leaves a file readable (and recoverable, see mcap_recover.hpp) up to its last chunk.
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string_view>

#include "mcap/crc32.hpp"
#include "mcap/mcap_error.hpp"
#include "mcap/mcap_records.hpp"

namespace flightsim::mcap {

enum class Compression { none, zstd };

struct WriterOptions {
  std::string profile;                     // "ros2" for CDR payloads with ROS 2 type names, or ""
  std::string library = "flightsim-mcap";  // free-form writer identification (Header.library)
  std::uint64_t chunk_size = 4u << 20;     // uncompressed bytes buffered before a chunk is written
  Compression compression = Compression::zstd;
  int zstd_level = 1;  // fast: the recorder must keep up with the bus
};

class ZstdCompressor;

class McapWriter {
 public:
  // Creates (truncates) `path` and writes magic and Header. Throws McapError if it cannot.
  McapWriter(const std::filesystem::path& path, WriterOptions options = {});
  // Closes the file if close() was not called; errors are swallowed here, call close() to see them.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the id of a schema; an identical (name, encoding, data) returns the earlier id.
  std::uint16_t add_schema(std::string_view name, std::string_view encoding,
                           std::span<const std::uint8_t> data);
  // Returns the id of a channel; schema_id 0 means no schema. Identical channels share an id.
  std::uint16_t add_channel(std::string_view topic, std::string_view message_encoding,
                            std::uint16_t schema_id, const StringMap& metadata = {});
  // O(data.size()); safe to call from several threads at once.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
  // Writes the messages buffered so far as a chunk and hands the file to the OS, so that a crash
  // of this process from now on keeps them (a recording's checkpoint).
  void end_chunk();
  // A Metadata record (provenance: scenario, resolved config, git revision ...), written at once.
  void write_metadata(std::string_view name, const StringMap& entries);
  // Writes the last chunk, Data End, summary, Summary Offsets, Footer and magic; idempotent.
  void close();

  [[nodiscard]] std::uint64_t message_count() const;
  [[nodiscard]] std::uint64_t bytes_written() const;

 private:
  void flush_chunk();                                  // mutex_ held
  void finish();                                       // mutex_ held: the tail of close()
  void emit(std::span<const std::uint8_t> bytes);      // to the file, CRC'd, position advanced
  void require_open() const;

  mutable std::mutex mutex_;
  std::filesystem::path path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t position_ = 0;
  Crc32 section_crc_;  // data section first, then summary through the footer's fixed fields
  std::unique_ptr<ZstdCompressor> zstd_;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics stats_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;

  // The open chunk: its uncompressed records and, per channel, each message's time and offset.
  Bytes chunk_;
  std::map<std::uint16_t, std::vector<MessageIndexEntry>> chunk_message_index_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  Bytes scratch_;  // compressed chunk, small records
};

}  // namespace flightsim::mcap
