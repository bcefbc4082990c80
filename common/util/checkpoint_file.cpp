// SPDX-License-Identifier: MIT
#include "util/checkpoint_file.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace flightsim::util {

namespace {

constexpr std::array<char, 8> part_magic{'F', 'S', 'P', 'A', 'R', 'T', '0', '1'};

struct PartHeader {
  std::array<char, 8> magic;
  std::uint64_t scenario_hash;
  std::int64_t step;
  double time_s;
  std::uint64_t n_values;
};

}  // namespace

std::vector<char> read_file_bytes(const std::filesystem::path& file, const char* what) {
  std::ifstream f(file, std::ios::binary | std::ios::ate);
  if (!f) throw CheckpointError(std::string(what) + " " + file.string() + " is missing or unreadable");
  std::vector<char> bytes(static_cast<std::size_t>(f.tellg()));
  f.seekg(0);
  if (!f.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw CheckpointError(std::string(what) + " " + file.string() + " could not be read whole");
  return bytes;
}

std::uint64_t fnv1a64(std::span<const char> bytes) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h;
}

std::filesystem::path checkpoint_root(const std::filesystem::path& run_dir) { return run_dir / "checkpoints"; }

std::filesystem::path checkpoint_step_dir(const std::filesystem::path& root, std::int64_t step) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%010lld", static_cast<long long>(step));
  return root / name;
}

std::vector<std::int64_t> checkpoint_steps(const std::filesystem::path& root) {
  std::vector<std::int64_t> steps;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(root, ec)) {
    const std::string name = e.path().filename().string();
    long long n = 0;
    char tail = 0;
    if (e.is_directory() && name.size() == 15 && std::sscanf(name.c_str(), "step_%lld%c", &n, &tail) == 1 && n >= 0)
      steps.push_back(n);
  }
  std::sort(steps.rbegin(), steps.rend());
  return steps;
}

void prune_checkpoints(const std::filesystem::path& root, int keep) {
  const std::vector<std::int64_t> steps = checkpoint_steps(root);
  std::error_code ec;
  for (std::size_t i = static_cast<std::size_t>(keep); i < steps.size(); ++i)
    std::filesystem::remove_all(checkpoint_step_dir(root, steps[i]), ec);
}

std::filesystem::path rejoin_point_file(const std::filesystem::path& root, const std::string& who) {
  return root / "rejoin" / (who + ".ckpt");
}

namespace {
void append_checksum(std::vector<char>& bytes) {
  const std::uint64_t sum = fnv1a64(bytes);
  const char* s = reinterpret_cast<const char*>(&sum);
  bytes.insert(bytes.end(), s, s + sizeof sum);
}

std::vector<char> part_bytes(const ServiceCheckpoint& c) {
  const PartHeader h{part_magic, c.scenario_hash, c.step, c.time_s, c.values.size()};
  std::vector<char> bytes(sizeof h + 8 * c.values.size());
  std::memcpy(bytes.data(), &h, sizeof h);
  if (!c.values.empty()) std::memcpy(bytes.data() + sizeof h, c.values.data(), 8 * c.values.size());
  return bytes;
}
}  // namespace

void write_checksummed(const std::filesystem::path& file, std::vector<char> bytes) {
  append_checksum(bytes);
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw CheckpointError("cannot write checkpoint " + tmp.string());
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.flush();
    if (!f) throw CheckpointError("failed writing checkpoint " + tmp.string());
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw CheckpointError("cannot rename " + tmp.string() + " to " + file.filename().string() + ": " + ec.message());
}

std::vector<char> read_checksummed(const std::filesystem::path& file) {
  std::vector<char> buf = read_file_bytes(file, "checkpoint");
  if (buf.size() < 8) throw CheckpointError("checkpoint " + file.string() + " is truncated (" + std::to_string(buf.size()) + " bytes)");
  std::uint64_t sum = 0;
  std::memcpy(&sum, buf.data() + buf.size() - 8, 8);
  buf.resize(buf.size() - 8);
  if (sum != fnv1a64(buf))
    throw CheckpointError("checkpoint " + file.string() + " is truncated or damaged (its checksum does not match)");
  return buf;
}

void write_service_checkpoint(const std::filesystem::path& file, const ServiceCheckpoint& c) {
  write_checksummed(file, part_bytes(c));
}

RejoinPointWriter::RejoinPointWriter(std::filesystem::path file) : file_(std::move(file)) {
  std::error_code ec;
  std::filesystem::create_directories(file_.parent_path(), ec);
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw CheckpointError("cannot write rejoin point " + file_.string() + ": " + std::strerror(errno));
}

RejoinPointWriter::~RejoinPointWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void RejoinPointWriter::write(const ServiceCheckpoint& c) {
  std::vector<char> bytes = part_bytes(c);
  append_checksum(bytes);
  if (::pwrite(fd_, bytes.data(), bytes.size(), 0) != static_cast<ssize_t>(bytes.size()) ||
      (bytes.size() != size_ && ::ftruncate(fd_, static_cast<off_t>(bytes.size())) != 0))
    throw CheckpointError("failed writing rejoin point " + file_.string() + ": " + std::strerror(errno));
  size_ = bytes.size();
}

ServiceCheckpoint read_service_checkpoint(const std::filesystem::path& file, std::uint64_t scenario_hash,
                                          std::int64_t step) {
  const std::vector<char> bytes = read_checksummed(file);
  PartHeader h{};
  if (bytes.size() < sizeof h) throw CheckpointError("checkpoint " + file.string() + " is truncated (no header)");
  std::memcpy(&h, bytes.data(), sizeof h);
  if (h.magic != part_magic) throw CheckpointError(file.string() + " is not a flightsim service checkpoint (version 01)");
  if (bytes.size() != sizeof h + 8 * h.n_values)
    throw CheckpointError("checkpoint " + file.string() + " holds " + std::to_string(bytes.size()) +
                          " bytes; its header says " + std::to_string(sizeof h + 8 * h.n_values));
  if (h.scenario_hash != scenario_hash)
    throw CheckpointError("checkpoint " + file.string() + " is from another scenario (its scenario.yaml differs from this run's)");
  if (step != any_step && h.step != step)
    throw CheckpointError("checkpoint " + file.string() + " is of step " + std::to_string(h.step) + ", expected step " +
                          std::to_string(step));
  ServiceCheckpoint c{h.scenario_hash, h.step, h.time_s, std::vector<double>(h.n_values)};
  if (h.n_values) std::memcpy(c.values.data(), bytes.data() + sizeof h, 8 * h.n_values);
  return c;
}

std::uint64_t file_hash(const std::filesystem::path& file) { return fnv1a64(read_file_bytes(file, "scenario")); }

}  // namespace flightsim::util
