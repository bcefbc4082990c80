// SPDX-License-Identifier: MIT
#pragma once
// Random-access bytes for the reader: a file (pread, so const reads are thread-safe) or a
// buffer in memory (tests, fuzzing).
#include <filesystem>
#include <memory>

#include "mcap/mcap_records.hpp"

namespace flightsim::mcap {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  [[nodiscard]] virtual std::uint64_t size() const noexcept = 0;
  // Fills `out` from `offset`; throws McapError if the range is not inside the source.
  virtual void read(std::uint64_t offset, std::span<std::uint8_t> out) const = 0;

  [[nodiscard]] Bytes read(std::uint64_t offset, std::uint64_t n) const;
};

[[nodiscard]] std::unique_ptr<ByteSource> open_file_source(const std::filesystem::path& path);
[[nodiscard]] std::unique_ptr<ByteSource> make_memory_source(Bytes bytes);

}  // namespace flightsim::mcap
