// SPDX-License-Identifier: MIT
#include "io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace flightsim::solver {

namespace {

constexpr std::array<char, 8> magic{'F', 'S', 'C', 'K', 'P', 'T', '0', '2'};

struct Header {
  std::array<char, 8> magic;
  std::uint64_t mesh_fingerprint, partition_hash;
  std::int32_t ranks, rank;
  std::uint64_t n_owned, n_faces;
  std::int64_t steps;
  double time;
  std::uint64_t n_zone_poses;  // then 7 doubles each: translation, quaternion w x y z
  std::uint64_t n_extra;
};

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << v;
  return s.str();
}

void append(std::vector<char>& out, const void* data, std::size_t bytes) {
  const char* c = static_cast<const char*>(data);
  out.insert(out.end(), c, c + bytes);
}

// Reads what was appended, in order; false once the buffer runs short.
struct Cursor {
  std::span<const char> bytes;
  std::size_t at = 0;
  bool get(void* data, std::size_t n) {
    if (at + n > bytes.size()) return false;
    std::memcpy(data, bytes.data() + at, n);
    at += n;
    return true;
  }
};

}  // namespace

std::filesystem::path checkpoint_file(const std::filesystem::path& dir, int rank) {
  return dir / ("rank_" + std::to_string(rank) + ".ckpt");
}

void write_checkpoint(const std::filesystem::path& dir, const CheckpointIdentity& id, const FlowSolver& solver,
                      double time, std::span<const double> extra) {
  std::filesystem::create_directories(dir);
  const Mesh& m = solver.mesh();
  const std::span<const RigidPose> zones = solver.zone_poses();
  const Header h{magic, id.mesh_fingerprint, id.partition_hash, id.ranks, id.rank, m.n_owned, m.n_faces(), solver.steps(), time,
                 zones.size(), extra.size()};
  std::vector<char> buf;
  buf.reserve(sizeof h + 8 * (7 * zones.size() + 10 * m.n_owned + m.n_faces() + extra.size() + 1));
  append(buf, &h, sizeof h);
  for (const RigidPose& p : zones) {
    const double v[7] = {p.translation.x, p.translation.y, p.translation.z, p.attitude.w, p.attitude.x, p.attitude.y, p.attitude.z};
    append(buf, v, sizeof v);
  }
  for (int k = 0; k < 5; ++k) append(buf, solver.conserved().c[k].data(), 8 * m.n_owned);
  for (int k = 0; k < 5; ++k) append(buf, solver.previous().c[k].data(), 8 * m.n_owned);
  append(buf, solver.swept_volumes().data(), 8 * m.n_faces());
  append(buf, extra.data(), 8 * extra.size());
  util::write_checksummed(checkpoint_file(dir, id.rank), std::move(buf));  // the checksum appended, renamed into place
}

CheckpointData load_checkpoint(const std::filesystem::path& dir, const CheckpointIdentity& id, const Mesh& m) {
  const std::filesystem::path file = checkpoint_file(dir, id.rank);
  if (!std::filesystem::exists(file)) {
    throw CheckpointError("no checkpoint for rank " + std::to_string(id.rank) + " in " + dir.string() + " (" +
                          file.filename().string() + " missing: was it written by fewer than " +
                          std::to_string(id.ranks) + " ranks?)");
  }
  const std::vector<char> buf = util::read_checksummed(file);  // without the checksum, which matched
  Header h{};
  Cursor in{buf};
  if (!in.get(&h, sizeof h) || h.magic != magic) throw CheckpointError(file.string() + " is not a flightsim checkpoint (version 02)");
  const std::size_t expected = sizeof h + 8 * (7 * h.n_zone_poses + 10 * h.n_owned + h.n_faces + h.n_extra);
  if (buf.size() != expected)
    throw CheckpointError("checkpoint " + file.string() + " holds " + std::to_string(buf.size() + 8) +
                          " bytes, its header says " + std::to_string(expected + 8));
  if (h.mesh_fingerprint != id.mesh_fingerprint)
    throw CheckpointError("checkpoint " + file.string() + " is from another mesh (fingerprint " + hex(h.mesh_fingerprint) +
                          ", this mesh " + hex(id.mesh_fingerprint) + ")");
  if (h.ranks != id.ranks)
    throw CheckpointError("checkpoint " + file.string() + " was written by " + std::to_string(h.ranks) +
                          " ranks; this run has " + std::to_string(id.ranks) + " (restart with the same rank count)");
  if (h.rank != id.rank || h.partition_hash != id.partition_hash || h.n_owned != m.n_owned || h.n_faces != m.n_faces())
    throw CheckpointError("checkpoint " + file.string() + " is from another decomposition of this mesh");
  CheckpointData d{.zone_poses = std::vector<RigidPose>(h.n_zone_poses), .steps = h.steps, .time = h.time,
                   .q = Field5(m.n_cells()), .q_prev = Field5(m.n_cells()), .swept = std::vector<double>(m.n_faces()),
                   .extra = std::vector<double>(h.n_extra)};
  for (RigidPose& p : d.zone_poses) {
    double v[7]{};
    (void)in.get(v, sizeof v);
    p = {{v[0], v[1], v[2]}, {v[3], v[4], v[5], v[6]}};
  }
  for (int k = 0; k < 5; ++k) (void)in.get(d.q.c[k].data(), 8 * m.n_owned);
  for (int k = 0; k < 5; ++k) (void)in.get(d.q_prev.c[k].data(), 8 * m.n_owned);
  (void)in.get(d.swept.data(), 8 * m.n_faces());
  (void)in.get(d.extra.data(), 8 * h.n_extra);
  return d;
}

}  // namespace flightsim::solver
