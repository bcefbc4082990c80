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

// recorded: the run keeps a recording.mcap, whose part of checkpoint K is every message of the
// steps before K on disk: a newer checkpoint than the recording covers is passed over, so the
// resumed recording misses no step.
[[nodiscard]] CheckpointChoice newest_complete_checkpoint(const std::filesystem::path& run_dir,
                                                          const std::filesystem::path& scenario_file, int ranks,
                                                          bool recorded = false);

// The first step whose messages a recording may lack (-1: no readable recording). A closed file
// holds everything through its last state L: L + 1. One cut short by a crash holds every
// message of the steps before L - 1 (state(L) is published only after forces(L - 1), which
// follow rotor_cmd(L - 2)), so a checkpoint K is covered when K < L: L.
[[nodiscard]] std::int64_t recording_covers_below(const std::filesystem::path& recording);

// The mesh a run's flow checkpoints belong to (issue 22): the FNV-1a of the mesh file the run
// started on, kept as <run>/checkpoints/mesh.fnv1a, so that `resume` refuses a mesh file that
// changed since (re-meshed, replaced) before any process starts. Throws CheckpointError.
void record_run_mesh(const std::filesystem::path& run_dir, const std::filesystem::path& mesh_file);
// Empty when mesh_file is the one recorded (or the run has none recorded); else why not.
[[nodiscard]] std::string run_mesh_mismatch(const std::filesystem::path& run_dir, const std::filesystem::path& mesh_file);

}  // namespace flightsim::launcher
