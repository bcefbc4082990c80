// SPDX-License-Identifier: MIT
#pragma once
// The step of a lock-step sample read straight from its CDR bytes (recordings: the recorder's
// carry-over of a resumed run, the launcher's check of how far a recording reaches). The
// lock-step types (state, forces, rotor_cmd, field_slice, events) have the step as their
// first field: an int64 right after the 4-byte CDR encapsulation header.
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <string>

namespace flightsim::bus {

// The DDS type name of the state topic's samples (a recording's channels name it).
inline constexpr const char* state_type_name = "flightsim::msg::dds_::State_";

[[nodiscard]] inline bool has_step_field(const std::string& dds_type_name) {
  for (const char* name : {"State_", "Forces_", "RotorCmd_", "FieldSlice_", "Event_"})
    if (dds_type_name == std::string("flightsim::msg::dds_::") + name) return true;
  return false;
}

// A sample too short to hold one is after every step.
[[nodiscard]] inline std::int64_t step_of(std::span<const std::uint8_t> cdr) {
  if (cdr.size() < 12) return std::numeric_limits<std::int64_t>::max();
  std::uint64_t raw = 0;
  std::memcpy(&raw, cdr.data() + 4, 8);
  if (cdr[1] == 0x00) raw = __builtin_bswap64(raw);  // big-endian CDR
  return static_cast<std::int64_t>(raw);
}

}  // namespace flightsim::bus
