// SPDX-License-Identifier: MIT
#pragma once
// zstd compression of chunk records (one frame per chunk, content size stored in the frame).
#include <memory>

#include "mcap/mcap_records.hpp"

namespace flightsim::mcap {

class ZstdCompressor {
 public:
  explicit ZstdCompressor(int level);
  ~ZstdCompressor();
  ZstdCompressor(const ZstdCompressor&) = delete;
  ZstdCompressor& operator=(const ZstdCompressor&) = delete;

  // Replaces `out` with the compressed frame of `in` (out's capacity is reused).
  void compress(std::span<const std::uint8_t> in, Bytes& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Decompresses one chunk's records, which must be exactly `expected_size` bytes. `error_offset`
// (the chunk's file offset) goes into any McapError. The size is checked against the frame
// header and against zstd's largest possible expansion before anything is allocated.
[[nodiscard]] Bytes zstd_decompress(std::span<const std::uint8_t> in, std::uint64_t expected_size,
                                    std::uint64_t error_offset);

}  // namespace flightsim::mcap
