// SPDX-License-Identifier: MIT
#pragma once
// The files of a whole-run checkpoint (issue 22): <run>/checkpoints/step_<n>/ holds one part per
// process (rank_<r>.ckpt, dynamics.ckpt, control.ckpt), each ending in a 64-bit FNV-1a checksum
// of everything before it, so a truncated file or a flipped bit is refused. Written to a
// temporary name and renamed, so a part is either whole or absent.
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace flightsim::util {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[nodiscard]] std::uint64_t fnv1a64(std::span<const char> bytes) noexcept;

// <run>/checkpoints
[[nodiscard]] std::filesystem::path checkpoint_root(const std::filesystem::path& run_dir);
// <root>/step_<n> (n zero-padded to 10 digits, so names sort by step).
[[nodiscard]] std::filesystem::path checkpoint_step_dir(const std::filesystem::path& root, std::int64_t step);
// The steps of the folders under root, newest first (none: empty).
[[nodiscard]] std::vector<std::int64_t> checkpoint_steps(const std::filesystem::path& root);
// Removes all but the newest `keep` step folders under root.
void prune_checkpoints(const std::filesystem::path& root, int keep);

// Appends the checksum of `bytes` and writes them to `file` (a temporary renamed over it).
// Throws CheckpointError naming the file when it cannot be written.
void write_checksummed(const std::filesystem::path& file, std::vector<char> bytes);
// The bytes of a file written by write_checksummed, without the checksum. Throws
// CheckpointError naming the file when it is missing, too short or its checksum differs.
[[nodiscard]] std::vector<char> read_checksummed(const std::filesystem::path& file);

// A service's part (dynamics, control, the solver fixture): the scenario it ran (the FNV-1a of
// its resolved scenario file), the step and time it was taken at, and its state as doubles.
struct ServiceCheckpoint {
  std::uint64_t scenario_hash = 0;
  std::int64_t step = 0;
  double time_s = 0.0;
  std::vector<double> values;
};
void write_service_checkpoint(const std::filesystem::path& file, const ServiceCheckpoint& c);
// Throws CheckpointError naming the file when it is damaged, of another format, of another
// scenario (hash) or of another step than `step`.
[[nodiscard]] ServiceCheckpoint read_service_checkpoint(const std::filesystem::path& file, std::uint64_t scenario_hash,
                                                        std::int64_t step);

// A whole file (one read). Throws CheckpointError naming it (`what`: "checkpoint", ...) when
// it is missing or unreadable.
[[nodiscard]] std::vector<char> read_file_bytes(const std::filesystem::path& file, const char* what);

// FNV-1a of a file's bytes (the resolved scenario every process of a run reads). Throws
// CheckpointError when it cannot be read.
[[nodiscard]] std::uint64_t file_hash(const std::filesystem::path& file);

}  // namespace flightsim::util
