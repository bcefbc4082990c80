// SPDX-License-Identifier: MIT
#pragma once
// Turns a recording cut short (crash, power loss, full disk: no summary, a chunk cut in half)
// into a complete, indexed MCAP file holding every message of its complete chunks.
#include <filesystem>

#include "mcap/mcap_writer.hpp"

namespace flightsim::mcap {

struct RecoverReport {
  std::uint64_t messages = 0;        // messages written to the output
  std::uint64_t input_size = 0;      // bytes of the input file
  std::uint64_t readable_bytes = 0;  // input bytes up to the end of its last intact record
  bool input_complete = false;       // the input already had Footer and magic
  std::string damage;                // why reading stopped early; empty if it did not
};

// Reads `in` tolerantly and rewrites its schemas, channels, metadata and messages (file order,
// same times and sequence numbers) to `out`. The Header's profile is kept; `options` chooses the
// output's chunking and compression. Throws McapError if `in` is not MCAP at all.
RecoverReport recover(const std::filesystem::path& in, const std::filesystem::path& out,
                      WriterOptions options = {});

}  // namespace flightsim::mcap
