// SPDX-License-Identifier: MIT
#include "mcap/chunk_decoder.hpp"

#include "mcap/crc32.hpp"
#include "mcap/record_parse.hpp"
#include "mcap/zstd_codec.hpp"

namespace flightsim::mcap {

using namespace wire;

DecodedChunk decode_chunk(Bytes content, std::uint64_t offset, bool verify_crc) {
  DecodedChunk d;
  d.offset = offset;
  ByteCursor c(content, Origin{offset + record_prefix_size, false}, "Chunk");
  const ChunkFields f = parse_chunk(c);
  d.message_start_time = f.message_start_time;
  d.message_end_time = f.message_end_time;
  d.compression = f.compression;
  d.compressed_size = f.records.size();
  d.uncompressed_size = f.uncompressed_size;

  if (f.compression.empty()) {
    if (f.uncompressed_size != f.records.size()) {
      throw McapError(offset, "uncompressed chunk has uncompressed_size " + std::to_string(f.uncompressed_size) +
                                  " but " + std::to_string(f.records.size()) + " record bytes");
    }
    const auto begin = static_cast<std::size_t>(f.records.data() - content.data());
    content.erase(content.begin(), content.begin() + static_cast<std::ptrdiff_t>(begin));
    content.resize(f.records.size());
    d.storage = std::move(content);
  } else if (f.compression == "zstd") {
    d.storage = zstd_decompress(f.records, f.uncompressed_size, offset);
  } else {
    throw McapError(offset, "unsupported chunk compression '" + f.compression + "' (expected \"\" or \"zstd\")");
  }

  if (verify_crc && f.uncompressed_crc != 0) {
    const std::uint32_t actual = crc32(d.storage);
    if (actual != f.uncompressed_crc) {
      throw McapError(offset, "chunk CRC mismatch: expected uncompressed_crc " + std::to_string(f.uncompressed_crc) +
                                  ", records hash to " + std::to_string(actual));
    }
  }

  ByteCursor r(d.storage, Origin{offset, true}, "chunk record");
  while (!r.empty()) {
    const std::uint64_t at = r.pos();
    const auto op = static_cast<Opcode>(r.u8("opcode"));
    ByteCursor body = r.sub(r.u64("record length"), "record content");
    switch (op) {
      case Opcode::schema: {
        Schema s = parse_schema(body);
        if (s.id == 0) break;  // invalid by the spec; readers ignore it
        d.order.push_back({DecodedChunk::Kind::schema, static_cast<std::uint32_t>(d.schemas.size())});
        d.schemas.push_back(std::move(s));
        break;
      }
      case Opcode::channel:
        d.order.push_back({DecodedChunk::Kind::channel, static_cast<std::uint32_t>(d.channels.size())});
        d.channels.push_back(parse_channel(body));
        break;
      case Opcode::message: {
        MessageView m = parse_message(body);
        m.chunk_offset = offset;
        if (m.log_time_ns < f.message_start_time || m.log_time_ns > f.message_end_time) {
          throw McapError(offset, "message at uncompressed offset " + std::to_string(at) + " has log_time " +
                                      std::to_string(m.log_time_ns) + " outside the chunk's [" +
                                      std::to_string(f.message_start_time) + ", " +
                                      std::to_string(f.message_end_time) + "]");
        }
        d.order.push_back({DecodedChunk::Kind::message, static_cast<std::uint32_t>(d.messages.size())});
        d.messages.push_back(m);
        break;
      }
      default:
        break;  // other records are not allowed in chunks; unknown ones are skipped by the spec
    }
  }
  return d;
}

}  // namespace flightsim::mcap
