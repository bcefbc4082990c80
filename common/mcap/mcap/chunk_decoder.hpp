// SPDX-License-Identifier: MIT
#pragma once
// Decodes one Chunk record: decompresses, checks the CRC and the declared sizes and times,
// and splits the records into schemas, channels and message views (into `storage`).
#include "mcap/mcap_records.hpp"

namespace flightsim::mcap {

struct DecodedChunk {
  enum class Kind : std::uint8_t { schema, channel, message };
  struct Item {
    Kind kind;
    std::uint32_t index;  // into schemas, channels or messages
  };

  std::uint64_t offset = 0;  // file offset of the Chunk record
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
  Bytes storage;  // the uncompressed records that the message views point into
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<MessageView> messages;
  std::vector<Item> order;  // records in the order they appear in the chunk
};

// `content`: the Chunk record after its opcode and length; `offset`: the record's file offset.
[[nodiscard]] DecodedChunk decode_chunk(Bytes content, std::uint64_t offset, bool verify_crc);

}  // namespace flightsim::mcap
