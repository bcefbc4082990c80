// SPDX-License-Identifier: MIT
#pragma once
// Bounds-checked parsing of MCAP record contents. Every length read from the file is checked
// against the bytes that remain in the enclosing record before it is used, so a corrupted
// length can neither read out of bounds nor make the reader allocate more than the file holds.
#include <string>

#include "mcap/mcap_error.hpp"
#include "mcap/mcap_records.hpp"

namespace flightsim::mcap::wire {

// Where a cursor's bytes come from, for error messages: either a span of the file starting at
// file offset `origin`, or the uncompressed records of the Chunk record at file offset `origin`.
struct Origin {
  std::uint64_t origin = 0;
  bool in_chunk = false;
};

class ByteCursor {
 public:
  ByteCursor(std::span<const std::uint8_t> data, Origin origin, std::string_view what)
      : data_(data), origin_(origin), what_(what) {}

  [[nodiscard]] std::uint8_t u8(std::string_view field);
  [[nodiscard]] std::uint16_t u16(std::string_view field);
  [[nodiscard]] std::uint32_t u32(std::string_view field);
  [[nodiscard]] std::uint64_t u64(std::string_view field);
  [[nodiscard]] std::string string(std::string_view field);
  [[nodiscard]] std::span<const std::uint8_t> bytes(std::uint64_t n, std::string_view field);
  // A cursor over the next `n` bytes (a Map or Array body), advancing past them.
  [[nodiscard]] ByteCursor sub(std::uint64_t n, std::string_view field);
  [[nodiscard]] std::span<const std::uint8_t> rest() noexcept;

  [[nodiscard]] std::uint64_t remaining() const noexcept { return data_.size() - pos_; }
  [[nodiscard]] std::uint64_t pos() const noexcept { return pos_; }
  [[nodiscard]] bool empty() const noexcept { return pos_ == data_.size(); }
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void need(std::uint64_t n, std::string_view field) const;
  template <typename U>
  U le(std::string_view field);

  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  Origin origin_;
  std::string_view what_;
};

[[nodiscard]] Header parse_header(ByteCursor& c);
[[nodiscard]] Footer parse_footer(ByteCursor& c);
[[nodiscard]] Schema parse_schema(ByteCursor& c);
[[nodiscard]] Channel parse_channel(ByteCursor& c);
[[nodiscard]] MessageView parse_message(ByteCursor& c);
[[nodiscard]] MessageIndex parse_message_index(ByteCursor& c);
[[nodiscard]] ChunkIndex parse_chunk_index(ByteCursor& c);
[[nodiscard]] Statistics parse_statistics(ByteCursor& c);
[[nodiscard]] Metadata parse_metadata(ByteCursor& c);
[[nodiscard]] MetadataIndex parse_metadata_index(ByteCursor& c);
[[nodiscard]] SummaryOffset parse_summary_offset(ByteCursor& c);
[[nodiscard]] std::uint32_t parse_data_end(ByteCursor& c);

// The fixed fields of a Chunk record; `records` still compressed.
struct ChunkFields {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::span<const std::uint8_t> records;
};
[[nodiscard]] ChunkFields parse_chunk(ByteCursor& c);

// Little-endian loads for callers that hold a fixed-size buffer already bounds-checked.
[[nodiscard]] inline std::uint64_t load_u64(const std::uint8_t* p) noexcept {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

}  // namespace flightsim::mcap::wire
