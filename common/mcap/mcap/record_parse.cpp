// SPDX-License-Identifier: MIT
#include "mcap/record_parse.hpp"

namespace flightsim::mcap::wire {

void ByteCursor::fail(const std::string& message) const {
  if (origin_.in_chunk) {
    throw McapError(origin_.origin, std::string(what_) + " at uncompressed offset " +
                                        std::to_string(pos_) + " of the chunk: " + message);
  }
  throw McapError(origin_.origin + pos_, std::string(what_) + ": " + message);
}

void ByteCursor::need(std::uint64_t n, std::string_view field) const {
  if (n > remaining()) {
    fail("expected " + std::to_string(n) + " bytes for field '" + std::string(field) + "', only " +
         std::to_string(remaining()) + " remain in the record");
  }
}

template <typename U>
U ByteCursor::le(std::string_view field) {
  need(sizeof(U), field);
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) v |= static_cast<U>(U{data_[pos_ + i]} << (8 * i));
  pos_ += sizeof(U);
  return v;
}

std::uint8_t ByteCursor::u8(std::string_view field) { return le<std::uint8_t>(field); }
std::uint16_t ByteCursor::u16(std::string_view field) { return le<std::uint16_t>(field); }
std::uint32_t ByteCursor::u32(std::string_view field) { return le<std::uint32_t>(field); }
std::uint64_t ByteCursor::u64(std::string_view field) { return le<std::uint64_t>(field); }

std::span<const std::uint8_t> ByteCursor::bytes(std::uint64_t n, std::string_view field) {
  need(n, field);
  const auto out = data_.subspan(pos_, static_cast<std::size_t>(n));
  pos_ += static_cast<std::size_t>(n);
  return out;
}

std::string ByteCursor::string(std::string_view field) {
  const std::uint32_t n = u32(field);
  const auto b = bytes(n, field);
  return {b.begin(), b.end()};
}

ByteCursor ByteCursor::sub(std::uint64_t n, std::string_view field) {
  const std::size_t start = pos_;
  const auto b = bytes(n, field);
  Origin o = origin_;
  if (!o.in_chunk) o.origin += start;
  ByteCursor c(b, o, what_);
  return c;
}

std::span<const std::uint8_t> ByteCursor::rest() noexcept {
  const auto out = data_.subspan(pos_);
  pos_ = data_.size();
  return out;
}

namespace {

StringMap parse_string_map(ByteCursor& c, std::string_view field) {
  ByteCursor m = c.sub(c.u32(field), field);
  StringMap out;
  while (!m.empty()) {
    std::string k = m.string("map key");
    out[std::move(k)] = m.string("map value");
  }
  return out;
}

std::map<std::uint16_t, std::uint64_t> parse_u16_u64_map(ByteCursor& c, std::string_view field) {
  ByteCursor m = c.sub(c.u32(field), field);
  std::map<std::uint16_t, std::uint64_t> out;
  while (!m.empty()) {
    const std::uint16_t k = m.u16("map key");
    out[k] = m.u64("map value");
  }
  return out;
}

}  // namespace

Header parse_header(ByteCursor& c) {
  Header h;
  h.profile = c.string("profile");
  h.library = c.string("library");
  return h;
}

Footer parse_footer(ByteCursor& c) {
  Footer f;
  f.summary_start = c.u64("summary_start");
  f.summary_offset_start = c.u64("summary_offset_start");
  f.summary_crc = c.u32("summary_crc");
  return f;
}

Schema parse_schema(ByteCursor& c) {
  Schema s;
  s.id = c.u16("id");
  s.name = c.string("name");
  s.encoding = c.string("encoding");
  const auto d = c.bytes(c.u32("data"), "data");
  s.data.assign(d.begin(), d.end());
  return s;
}

Channel parse_channel(ByteCursor& c) {
  Channel ch;
  ch.id = c.u16("id");
  ch.schema_id = c.u16("schema_id");
  ch.topic = c.string("topic");
  ch.message_encoding = c.string("message_encoding");
  ch.metadata = parse_string_map(c, "metadata");
  return ch;
}

MessageView parse_message(ByteCursor& c) {
  MessageView m;
  m.channel_id = c.u16("channel_id");
  m.sequence = c.u32("sequence");
  m.log_time_ns = c.u64("log_time");
  m.publish_time_ns = c.u64("publish_time");
  m.data = c.rest();
  return m;
}

MessageIndex parse_message_index(ByteCursor& c) {
  MessageIndex mi;
  mi.channel_id = c.u16("channel_id");
  const std::uint32_t n = c.u32("records");
  if (n % 16 != 0) c.fail("message index array length " + std::to_string(n) + " is not a multiple of 16");
  ByteCursor a = c.sub(n, "records");
  mi.entries.reserve(n / 16);
  while (!a.empty()) {
    MessageIndexEntry e;
    e.log_time = a.u64("log_time");
    e.offset = a.u64("offset");
    mi.entries.push_back(e);
  }
  return mi;
}

ChunkIndex parse_chunk_index(ByteCursor& c) {
  ChunkIndex ci;
  ci.message_start_time = c.u64("message_start_time");
  ci.message_end_time = c.u64("message_end_time");
  ci.chunk_start_offset = c.u64("chunk_start_offset");
  ci.chunk_length = c.u64("chunk_length");
  ci.message_index_offsets = parse_u16_u64_map(c, "message_index_offsets");
  ci.message_index_length = c.u64("message_index_length");
  ci.compression = c.string("compression");
  ci.compressed_size = c.u64("compressed_size");
  ci.uncompressed_size = c.u64("uncompressed_size");
  return ci;
}

Statistics parse_statistics(ByteCursor& c) {
  Statistics s;
  s.message_count = c.u64("message_count");
  s.schema_count = c.u16("schema_count");
  s.channel_count = c.u32("channel_count");
  s.attachment_count = c.u32("attachment_count");
  s.metadata_count = c.u32("metadata_count");
  s.chunk_count = c.u32("chunk_count");
  s.message_start_time = c.u64("message_start_time");
  s.message_end_time = c.u64("message_end_time");
  s.channel_message_counts = parse_u16_u64_map(c, "channel_message_counts");
  return s;
}

Metadata parse_metadata(ByteCursor& c) {
  Metadata m;
  m.name = c.string("name");
  m.entries = parse_string_map(c, "metadata");
  return m;
}

MetadataIndex parse_metadata_index(ByteCursor& c) {
  MetadataIndex m;
  m.offset = c.u64("offset");
  m.length = c.u64("length");
  m.name = c.string("name");
  return m;
}

SummaryOffset parse_summary_offset(ByteCursor& c) {
  SummaryOffset s;
  s.group_opcode = c.u8("group_opcode");
  s.group_start = c.u64("group_start");
  s.group_length = c.u64("group_length");
  return s;
}

std::uint32_t parse_data_end(ByteCursor& c) { return c.u32("data_section_crc"); }

ChunkFields parse_chunk(ByteCursor& c) {
  ChunkFields f;
  f.message_start_time = c.u64("message_start_time");
  f.message_end_time = c.u64("message_end_time");
  f.uncompressed_size = c.u64("uncompressed_size");
  f.uncompressed_crc = c.u32("uncompressed_crc");
  f.compression = c.string("compression");
  f.records = c.bytes(c.u64("records"), "records");
  return f;
}

}  // namespace flightsim::mcap::wire
