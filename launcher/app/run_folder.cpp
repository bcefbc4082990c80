// SPDX-License-Identifier: MIT
#include "run_folder.hpp"

#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>

#include "json_writer.hpp"

namespace flightsim::launcher {
namespace fs = std::filesystem;

void check_run_folder_free(const fs::path& dir) {
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw std::runtime_error("run folder " + dir.string() + " exists and is not a folder");
    if (!fs::is_empty(dir)) {
      throw std::runtime_error("run folder " + dir.string() +
                               " already holds an earlier run; choose another --out or --run-id");
    }
  }
}

void create_run_folder(const fs::path& dir) {
  check_run_folder_free(dir);
  fs::create_directories(dir / "logs");
}

std::map<std::string, std::vector<std::string>> list_outputs(const fs::path& dir) {
  std::map<std::string, std::vector<std::string>> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), dir);
    const std::string ext = rel.extension().string();
    std::string kind = "other";
    if (rel.begin()->string() == "logs") kind = "logs";
    else if (rel.begin()->string() == "checkpoints") kind = "checkpoints";
    else if (ext == ".mcap") kind = "recording";
    else if (ext == ".mp4" || ext == ".mkv" || ext == ".avi") kind = "video";
    else if (ext == ".vtu" || ext == ".pvtu" || ext == ".pvd") kind = "flow";
    else if (ext == ".csv") kind = "time_series";
    else if (ext == ".yaml") kind = "scenario";
    else if (rel == "summary.json") continue;
    files[kind].push_back(rel.string());
  }
  return files;
}

fs::path keep_earlier_logs(const fs::path& dir) {
  const fs::path logs = dir / "logs";
  std::vector<fs::path> files;
  if (fs::is_directory(logs))
    for (const auto& entry : fs::directory_iterator(logs))
      if (entry.is_regular_file() && entry.path().extension() != ".mcap") files.push_back(entry.path());
  if (files.empty()) return {};
  int n = 1;
  while (fs::exists(logs / ("attempt_" + std::to_string(n)))) ++n;
  const fs::path kept = logs / ("attempt_" + std::to_string(n));
  fs::create_directory(kept);
  for (const fs::path& file : files) fs::rename(file, kept / file.filename());
  return kept;
}

void write_summary(const fs::path& dir, const RunSummary& s) {
  JsonObject files;
  for (const auto& [kind, list] : s.files) files.add(kind, list);
  // CPU time of each process and its share of one core over the run's wall time.
  JsonObject cpu, share;
  for (const auto& [name, seconds] : s.cpu_s) {
    cpu.add(name, seconds);
    share.add(name, s.wall_s > 0.0 ? seconds / s.wall_s : 0.0);
  }
  std::vector<JsonObject> restarts;
  for (const auto& r : s.restarts) {
    JsonObject o;
    o.add("failed_at_step", r.failed_at_step).add("cause", r.cause).add("resumed_from", r.resumed_from).add("restarted", r.restarted);
    restarts.push_back(o);
  }
  JsonObject json;
  json.add("scenario", s.scenario)
      .add("run_id", s.run_id)
      .add("outcome", s.outcome)
      .add("steps", s.steps)
      .add("sim_s", s.sim_s)
      .add("wall_s", s.wall_s)
      .add("ranks", s.ranks)
      .add("cpu_s", cpu)
      .add("cpu_share_of_one_core", share)
      .add("resumed_from", s.resumed_from)
      .add("restarts", restarts)
      .add("files", files);
  const fs::path tmp = dir / "summary.json.tmp";
  {
    std::ofstream out(tmp);
    out << json.str() << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, dir / "summary.json");
}

std::string summary_run_id(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::smatch m;
  static const std::regex run_id("\"run_id\": \"([A-Za-z0-9._-]+)\"");
  return std::regex_search(text, m, run_id) ? m[1].str() : std::string{};
}

}  // namespace flightsim::launcher
