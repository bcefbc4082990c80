// SPDX-License-Identifier: MIT
#pragma once
// A resumed run's recording (issue 22): the new file starts with what the run had recorded
// before the step it resumes at, so that it reads as one flight, no step twice and none
// missing. Messages of the lock-step topics (state, forces, rotor_cmd, field_slice, events:
// their first field is the step) are kept below that step; the others (status, run_info,
// surface_mesh) up to the first message of that step. The old file may be cut short (the crash
// that made the resume necessary): it is read up to its last whole chunk. Channels are added
// with the metadata the live recorder gives them, so the resumed run's messages join them. A
// lock-step sample recorded twice (the same bytes) is carried once.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <set>
#include <string>

#include "mcap/mcap_writer.hpp"

namespace flightsim::recorder {

struct CarryOver {
  std::filesystem::path from;
  std::int64_t before_step = 0;
};

struct CarryReport {
  std::uint64_t kept = 0, dropped = 0;
  std::string damage;  // why the old file was read only in part; empty when whole
  // FNV-1a of the payloads of the once-only samples carried (run_info, surface_mesh): the
  // resumed run publishes them again, and the recorder leaves those copies out.
  std::set<std::uint64_t> once_only;
  std::set<std::uint16_t> once_only_channels;  // their channels: only those samples need a hash
};

// schema_for(dds type name) -> the schema id in `out`. Throws mcap::McapError when `from` is
// not MCAP at all.
CarryReport carry_over(const CarryOver& c, mcap::McapWriter& out,
                       const std::function<std::uint16_t(const std::string&)>& schema_for);

}  // namespace flightsim::recorder
