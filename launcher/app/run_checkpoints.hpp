// SPDX-License-Identifier: MIT
// Which whole-run checkpoint a resume goes on from (issue 22): the newest step folder under
// <run>/checkpoints whose every part is there and whole — rank_<r>.ckpt for each solver rank,
// dynamics.ckpt, control.ckpt — and, for the services' parts, of this run's scenario.yaml. A
// damaged part (truncated, a flipped bit: its checksum) makes the previous one chosen, with a
// warning naming the file. Only reads.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace flightsim::launcher {

struct CheckpointChoice {
  std::int64_t step = -1;             // -1: none usable
  std::vector<std::string> warnings;  // parts found damaged or incomplete step folders, newest first
  std::string why_none;               // when step is -1: what was found instead
};

[[nodiscard]] CheckpointChoice newest_complete_checkpoint(const std::filesystem::path& run_dir,
                                                          const std::filesystem::path& scenario_file, int ranks);

}  // namespace flightsim::launcher
