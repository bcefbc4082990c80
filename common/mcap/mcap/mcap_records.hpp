// SPDX-License-Identifier: MIT
#pragma once
// MCAP records as value types, field for field as in the specification (https://mcap.dev/spec).
// Times are uint64 nanoseconds; all integers are little-endian on disk.
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace flightsim::mcap {

// 0x89 "MCAP" '0' "\r\n": begins and ends every file; '0' is the major version.
inline constexpr std::array<std::uint8_t, 8> magic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Opcode : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// Every record starts with a 1-byte opcode and a uint64 content length.
inline constexpr std::uint64_t record_prefix_size = 9;
// Footer content: summary_start (8) + summary_offset_start (8) + summary_crc (4).
inline constexpr std::uint64_t footer_content_size = 20;
// Message content before its data: channel_id (2) + sequence (4) + log_time (8) + publish_time (8).
inline constexpr std::uint64_t message_fixed_size = 22;

using StringMap = std::map<std::string, std::string>;
using Bytes = std::vector<std::uint8_t>;

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  Bytes data;
  friend bool operator==(const Schema&, const Schema&) = default;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  StringMap metadata;
  friend bool operator==(const Channel&, const Channel&) = default;
};

// A message as the reader hands it out: `data` points into the reader's buffer and is valid
// only during the callback that receives it.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::span<const std::uint8_t> data;
  std::uint64_t chunk_offset = 0;  // file offset of the enclosing Chunk record (0: not chunked)
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;  // whole record, opcode and length prefix included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
  friend bool operator==(const ChunkIndex&, const ChunkIndex&) = default;
};

struct MessageIndexEntry {
  std::uint64_t log_time = 0;
  std::uint64_t offset = 0;  // from the start of the uncompressed chunk records
};

struct MessageIndex {
  std::uint16_t channel_id = 0;
  std::vector<MessageIndexEntry> entries;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  friend bool operator==(const Statistics&, const Statistics&) = default;
};

struct Metadata {
  std::string name;
  StringMap entries;
  friend bool operator==(const Metadata&, const Metadata&) = default;
};

struct MetadataIndex {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

}  // namespace flightsim::mcap
