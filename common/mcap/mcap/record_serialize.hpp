// SPDX-License-Identifier: MIT
#pragma once
// Little-endian serialization of MCAP fields and whole records, appended to a byte buffer.
#include <cstring>
#include <string_view>

#include "mcap/mcap_records.hpp"

namespace flightsim::mcap::wire {

inline void put_u8(Bytes& out, std::uint8_t v) { out.push_back(v); }

template <typename U>
inline void put_le(Bytes& out, U v) {
  for (std::size_t i = 0; i < sizeof(U); ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
inline void put_u16(Bytes& out, std::uint16_t v) { put_le(out, v); }
inline void put_u32(Bytes& out, std::uint32_t v) { put_le(out, v); }
inline void put_u64(Bytes& out, std::uint64_t v) { put_le(out, v); }

inline void put_raw(Bytes& out, std::span<const std::uint8_t> bytes) {
  out.insert(out.end(), bytes.begin(), bytes.end());
}
inline void put_string(Bytes& out, std::string_view s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

// Overwrites 8 bytes at `at` (a length placeholder written earlier).
inline void patch_u64(Bytes& out, std::size_t at, std::uint64_t v) {
  for (std::size_t i = 0; i < 8; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void patch_u32(Bytes& out, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// Starts a record: opcode and a length placeholder; returns where the content begins.
inline std::size_t begin_record(Bytes& out, Opcode op) {
  put_u8(out, static_cast<std::uint8_t>(op));
  put_u64(out, 0);
  return out.size();
}
inline void end_record(Bytes& out, std::size_t content_begin) {
  patch_u64(out, content_begin - 8, out.size() - content_begin);
}

// Map and Array fields carry a uint32 *byte* length of their entries.
inline std::size_t begin_sized(Bytes& out) {
  put_u32(out, 0);
  return out.size();
}
inline void end_sized(Bytes& out, std::size_t begin) {
  patch_u32(out, begin - 4, static_cast<std::uint32_t>(out.size() - begin));
}

inline void put_string_map(Bytes& out, const StringMap& m) {
  const std::size_t b = begin_sized(out);
  for (const auto& [k, v] : m) {
    put_string(out, k);
    put_string(out, v);
  }
  end_sized(out, b);
}

inline void put_u16_u64_map(Bytes& out, const std::map<std::uint16_t, std::uint64_t>& m) {
  const std::size_t b = begin_sized(out);
  for (const auto& [k, v] : m) {
    put_u16(out, k);
    put_u64(out, v);
  }
  end_sized(out, b);
}

void put_header(Bytes& out, const Header& h);
void put_schema(Bytes& out, const Schema& s);
void put_channel(Bytes& out, const Channel& c);
void put_message_index(Bytes& out, std::uint16_t channel_id, std::span<const MessageIndexEntry> entries);
void put_chunk_index(Bytes& out, const ChunkIndex& c);
void put_statistics(Bytes& out, const Statistics& s);
void put_metadata(Bytes& out, const Metadata& m);
void put_metadata_index(Bytes& out, const MetadataIndex& m);
void put_summary_offset(Bytes& out, const SummaryOffset& s);
void put_data_end(Bytes& out, std::uint32_t data_section_crc);

}  // namespace flightsim::mcap::wire
