// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>

namespace flightsim::mcap {

// CRC-32/IEEE 802.3 (reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF), the
// checksum MCAP uses; crc32(data) equals zlib's crc32(0, data, n).
class Crc32 {
 public:
  void update(std::span<const std::uint8_t> data) noexcept;
  [[nodiscard]] std::uint32_t value() const noexcept { return ~state_; }
  void reset() noexcept { state_ = 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

[[nodiscard]] std::uint32_t crc32(std::span<const std::uint8_t> data) noexcept;

}  // namespace flightsim::mcap
