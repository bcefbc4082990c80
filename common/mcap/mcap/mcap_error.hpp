// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace flightsim::mcap {

// Every failure to read or write an MCAP file. Reader errors name the byte offset in the file
// where the problem is and what was expected there, so a damaged recording can be diagnosed.
class McapError : public std::runtime_error {
 public:
  static constexpr std::uint64_t no_offset = std::numeric_limits<std::uint64_t>::max();

  explicit McapError(const std::string& message) : std::runtime_error("mcap: " + message) {}
  McapError(std::uint64_t offset, const std::string& message)
      : std::runtime_error("mcap: at byte offset " + std::to_string(offset) + ": " + message),
        offset_(offset) {}

  // File offset of the problem, or no_offset for errors not tied to a place in a file.
  [[nodiscard]] std::uint64_t offset() const noexcept { return offset_; }

 private:
  std::uint64_t offset_ = no_offset;
};

}  // namespace flightsim::mcap
