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

// <root>/rejoin/<who>.ckpt: the step a service (dynamics_svc, control_svc) last finished, written
// after every step when asked (--rejoin-points), so that the launcher can restart that service
// alone while the rest of the run waits (--rejoin). Overwritten each step; never pruned.
[[nodiscard]] std::filesystem::path rejoin_point_file(const std::filesystem::path& root, const std::string& who);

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

// A rejoin point, rewritten after every step: the file stays open and each point is one pwrite
// over the last, no temporary and rename (1.9 µs against 113 µs here; it is written hundreds of
// times a second on the fixture). A small write is not torn by a killed process; a file damaged
// otherwise is refused by its checksum, and the launcher restarts the whole run instead.
class RejoinPointWriter {
 public:
  explicit RejoinPointWriter(std::filesystem::path file);  // throws CheckpointError naming it
  ~RejoinPointWriter();
  RejoinPointWriter(const RejoinPointWriter&) = delete;
  RejoinPointWriter& operator=(const RejoinPointWriter&) = delete;
  void write(const ServiceCheckpoint& c);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
  std::size_t size_ = 0;
};
// Throws CheckpointError naming the file when it is damaged, of another format, of another
// scenario (hash) or of another step than `step` (any_step: whichever it holds, a rejoin point).
inline constexpr std::int64_t any_step = -1;
[[nodiscard]] ServiceCheckpoint read_service_checkpoint(const std::filesystem::path& file, std::uint64_t scenario_hash,
                                                        std::int64_t step);

// A whole file (one read). Throws CheckpointError naming it (`what`: "checkpoint", ...) when
// it is missing or unreadable.
[[nodiscard]] std::vector<char> read_file_bytes(const std::filesystem::path& file, const char* what);

// FNV-1a of a file's bytes (the resolved scenario every process of a run reads). Throws
// CheckpointError when it cannot be read.
[[nodiscard]] std::uint64_t file_hash(const std::filesystem::path& file);

}  // namespace flightsim::util
