// SPDX-License-Identifier: MIT
#include "run_checkpoints.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <set>

#include "bus/cdr_step.hpp"
#include "mcap/mcap_reader.hpp"
#include "util/checkpoint_file.hpp"

namespace flightsim::launcher {
namespace fs = std::filesystem;

std::int64_t recording_covers_below(const fs::path& recording) {
  if (!fs::exists(recording)) return -1;
  std::int64_t last = -1;
  try {
    const mcap::McapReader in(recording, {.tolerate_truncation = true});
    std::set<std::uint16_t> states;
    for (const auto& [id, ch] : in.channels()) {
      const auto type = ch.metadata.find("dds.type_name");
      if (type != ch.metadata.end() && type->second == bus::state_type_name) states.insert(id);
    }
    in.for_each_message([&](const mcap::MessageView& m) {
      if (states.contains(m.channel_id)) last = std::max(last, bus::step_of(m.data));
    });
    if (in.is_complete() && last >= 0) ++last;
  } catch (const mcap::McapError&) {
    return -1;
  }
  return last;
}

CheckpointChoice newest_complete_checkpoint(const fs::path& run_dir, const fs::path& scenario_file, int ranks,
                                            bool recorded) {
  CheckpointChoice choice;
  const std::int64_t covered_below = recorded ? recording_covers_below(run_dir / "recording.mcap") : 0;
  const fs::path root = util::checkpoint_root(run_dir);
  const std::vector<std::int64_t> steps = util::checkpoint_steps(root);
  if (steps.empty()) {
    choice.why_none = "no checkpoint in " + root.string() +
                      " (a run keeps one every run.checkpoint_every_s, and on Ctrl-C or SIGTERM)";
    return choice;
  }
  const std::uint64_t hash = util::file_hash(scenario_file);
  std::string last_problem;
  for (const std::int64_t step : steps) {
    const fs::path dir = util::checkpoint_step_dir(root, step);
    std::string problem;
    if (recorded && step >= covered_below) {
      choice.warnings.push_back("recording.mcap holds every step below " + std::to_string(covered_below) +
                                " only; the checkpoint of step " + std::to_string(step) + " is passed over");
      last_problem = "newer than the recording";
      continue;
    }
    std::vector<fs::path> parts{dir / "dynamics.ckpt", dir / "control.ckpt"};
    for (int r = 0; r < ranks; ++r) parts.push_back(dir / ("rank_" + std::to_string(r) + ".ckpt"));
    try {
      for (std::size_t i = 0; i < parts.size(); ++i) {
        if (!fs::exists(parts[i])) throw util::CheckpointError("incomplete: " + parts[i].string() + " is missing");
        if (i < 2) (void)util::read_service_checkpoint(parts[i], hash, step);
        else (void)util::read_checksummed(parts[i]);
      }
      if (fs::exists(dir / ("rank_" + std::to_string(ranks) + ".ckpt")))
        throw util::CheckpointError(dir.string() + " was written by more than the scenario's " + std::to_string(ranks) +
                                    " solver ranks");
    } catch (const util::CheckpointError& e) {
      problem = e.what();
    }
    if (problem.empty()) {
      choice.step = step;
      return choice;
    }
    choice.warnings.push_back(problem + "; trying the one before");
    last_problem = problem;
  }
  choice.why_none = "no usable checkpoint in " + root.string() + " (the oldest: " + last_problem + ")";
  return choice;
}

namespace {
fs::path mesh_record(const fs::path& run_dir) { return util::checkpoint_root(run_dir) / "mesh.fnv1a"; }
std::string hex(std::uint64_t h) {
  char text[24];
  std::snprintf(text, sizeof text, "%016" PRIx64, h);
  return text;
}
}  // namespace

void record_run_mesh(const fs::path& run_dir, const fs::path& mesh_file) {
  const std::string line = hex(util::file_hash(mesh_file)) + " " + fs::absolute(mesh_file).string() + "\n";
  std::error_code ec;
  fs::create_directories(mesh_record(run_dir).parent_path(), ec);
  std::ofstream out(mesh_record(run_dir));
  out << line;
  if (!out.flush()) throw util::CheckpointError("cannot write " + mesh_record(run_dir).string());
}

std::string run_mesh_mismatch(const fs::path& run_dir, const fs::path& mesh_file) {
  std::ifstream in(mesh_record(run_dir));
  std::string recorded, path;
  if (!(in >> recorded)) return {};
  std::getline(in >> std::ws, path);
  if (!fs::exists(mesh_file))
    return "its mesh file " + mesh_file.string() + " is gone (the checkpoints were written on it)";
  const std::string now = hex(util::file_hash(mesh_file));
  if (now == recorded) return {};
  return "its mesh file " + mesh_file.string() + " is not the one the checkpoints were written on (FNV-1a " + now +
         ", then " + recorded + "; " + mesh_record(run_dir).string() + "): re-meshed or replaced since";
}

}  // namespace flightsim::launcher
