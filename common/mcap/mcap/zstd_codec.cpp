// SPDX-License-Identifier: MIT
#include "mcap/zstd_codec.hpp"

#include <zstd.h>

#include "mcap/mcap_error.hpp"

namespace flightsim::mcap {

struct ZstdCompressor::Impl {
  ZSTD_CCtx* ctx = nullptr;
  int level = 1;
};

ZstdCompressor::ZstdCompressor(int level) : impl_(std::make_unique<Impl>()) {
  impl_->ctx = ZSTD_createCCtx();
  if (impl_->ctx == nullptr) throw McapError("ZSTD_createCCtx failed");
  impl_->level = level;
}

ZstdCompressor::~ZstdCompressor() { ZSTD_freeCCtx(impl_->ctx); }

void ZstdCompressor::compress(std::span<const std::uint8_t> in, Bytes& out) {
  out.resize(ZSTD_compressBound(in.size()));
  const std::size_t n = ZSTD_compressCCtx(impl_->ctx, out.data(), out.size(), in.data(), in.size(),
                                          impl_->level);
  if (ZSTD_isError(n)) throw McapError(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
  out.resize(n);
}

Bytes zstd_decompress(std::span<const std::uint8_t> in, std::uint64_t expected_size,
                      std::uint64_t error_offset) {
  const unsigned long long frame_size = ZSTD_getFrameContentSize(in.data(), in.size());
  if (frame_size == ZSTD_CONTENTSIZE_ERROR) {
    throw McapError(error_offset, "chunk records are not a valid zstd frame");
  }
  if (frame_size != ZSTD_CONTENTSIZE_UNKNOWN && frame_size != expected_size) {
    throw McapError(error_offset, "chunk uncompressed_size is " + std::to_string(expected_size) +
                                      " but its zstd frame holds " + std::to_string(frame_size) + " bytes");
  }
  // A zstd block of at most 128 KiB can be stored in as little as 4 bytes (RLE), so no valid
  // input expands by more than ~32768; a larger claimed size is a corrupted length field.
  constexpr std::uint64_t max_expansion = 32768;
  constexpr std::uint64_t slack = 1u << 17;
  if (expected_size > in.size() * max_expansion + slack) {
    throw McapError(error_offset, "chunk uncompressed_size " + std::to_string(expected_size) +
                                      " is impossible for " + std::to_string(in.size()) +
                                      " compressed bytes");
  }
  Bytes out(static_cast<std::size_t>(expected_size));
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(n)) {
    throw McapError(error_offset, std::string("zstd decompression failed: ") + ZSTD_getErrorName(n));
  }
  if (n != expected_size) {
    throw McapError(error_offset, "chunk decompressed to " + std::to_string(n) +
                                      " bytes, expected uncompressed_size " + std::to_string(expected_size));
  }
  return out;
}

}  // namespace flightsim::mcap
