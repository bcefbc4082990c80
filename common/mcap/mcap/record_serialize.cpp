// SPDX-License-Identifier: MIT
#include "mcap/record_serialize.hpp"

namespace flightsim::mcap::wire {

void put_header(Bytes& out, const Header& h) {
  const std::size_t b = begin_record(out, Opcode::header);
  put_string(out, h.profile);
  put_string(out, h.library);
  end_record(out, b);
}

void put_schema(Bytes& out, const Schema& s) {
  const std::size_t b = begin_record(out, Opcode::schema);
  put_u16(out, s.id);
  put_string(out, s.name);
  put_string(out, s.encoding);
  put_u32(out, static_cast<std::uint32_t>(s.data.size()));
  put_raw(out, s.data);
  end_record(out, b);
}

void put_channel(Bytes& out, const Channel& c) {
  const std::size_t b = begin_record(out, Opcode::channel);
  put_u16(out, c.id);
  put_u16(out, c.schema_id);
  put_string(out, c.topic);
  put_string(out, c.message_encoding);
  put_string_map(out, c.metadata);
  end_record(out, b);
}

void put_message_index(Bytes& out, std::uint16_t channel_id, std::span<const MessageIndexEntry> entries) {
  const std::size_t b = begin_record(out, Opcode::message_index);
  put_u16(out, channel_id);
  put_u32(out, static_cast<std::uint32_t>(entries.size() * 16));
  for (const MessageIndexEntry& e : entries) {
    put_u64(out, e.log_time);
    put_u64(out, e.offset);
  }
  end_record(out, b);
}

void put_chunk_index(Bytes& out, const ChunkIndex& c) {
  const std::size_t b = begin_record(out, Opcode::chunk_index);
  put_u64(out, c.message_start_time);
  put_u64(out, c.message_end_time);
  put_u64(out, c.chunk_start_offset);
  put_u64(out, c.chunk_length);
  put_u16_u64_map(out, c.message_index_offsets);
  put_u64(out, c.message_index_length);
  put_string(out, c.compression);
  put_u64(out, c.compressed_size);
  put_u64(out, c.uncompressed_size);
  end_record(out, b);
}

void put_statistics(Bytes& out, const Statistics& s) {
  const std::size_t b = begin_record(out, Opcode::statistics);
  put_u64(out, s.message_count);
  put_u16(out, s.schema_count);
  put_u32(out, s.channel_count);
  put_u32(out, s.attachment_count);
  put_u32(out, s.metadata_count);
  put_u32(out, s.chunk_count);
  put_u64(out, s.message_start_time);
  put_u64(out, s.message_end_time);
  put_u16_u64_map(out, s.channel_message_counts);
  end_record(out, b);
}

void put_metadata(Bytes& out, const Metadata& m) {
  const std::size_t b = begin_record(out, Opcode::metadata);
  put_string(out, m.name);
  put_string_map(out, m.entries);
  end_record(out, b);
}

void put_metadata_index(Bytes& out, const MetadataIndex& m) {
  const std::size_t b = begin_record(out, Opcode::metadata_index);
  put_u64(out, m.offset);
  put_u64(out, m.length);
  put_string(out, m.name);
  end_record(out, b);
}

void put_summary_offset(Bytes& out, const SummaryOffset& s) {
  const std::size_t b = begin_record(out, Opcode::summary_offset);
  put_u8(out, s.group_opcode);
  put_u64(out, s.group_start);
  put_u64(out, s.group_length);
  end_record(out, b);
}

void put_data_end(Bytes& out, std::uint32_t data_section_crc) {
  const std::size_t b = begin_record(out, Opcode::data_end);
  put_u32(out, data_section_crc);
  end_record(out, b);
}

}  // namespace flightsim::mcap::wire
