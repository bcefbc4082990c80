// SPDX-License-Identifier: MIT
#include "prepare_mesh.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <thread>

#ifdef FLIGHTSIM_HAVE_MESHGEN
#include <meshgen/geometry_error.hpp>
#include <meshgen/inspect_mesh.hpp>
#include <meshgen/mesh_cache.hpp>
#endif

namespace flightsim::launcher {

namespace {

// "123 456" (thin groups, as the meshgen README writes cell counts).
std::string grouped(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}

struct ChildOutcome {
  std::string failure;  // "" or why: the child's exception text, its exit, or the limit it ran past
  int code = 0;         // the child's exit status (work's return value) when it did not fail
  pid_t pid = -1;
};

// Runs `work` in a forked child (the launcher has no threads yet) with a time limit; work's
// return value (0..99) is the child's exit status.
ChildOutcome run_in_child(const std::function<int()>& work, double limit_s, const std::function<bool()>& interrupted) {
  int fds[2];
  if (::pipe(fds) != 0) return {std::string("pipe: ") + std::strerror(errno)};
  const pid_t pid = ::fork();
  if (pid < 0) return {std::string("fork: ") + std::strerror(errno)};
  if (pid == 0) {
    ::close(fds[0]);
    int code = 100;
    try {
      code = work();
    } catch (const std::exception& e) {
      const std::string what = e.what();
      (void)!::write(fds[1], what.data(), what.size());
    }
    ::_exit(code);  // no atexit handlers, no parent state flushed twice
  }
  ::close(fds[1]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  int status = 0;
  std::string failure;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (interrupted && interrupted()) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      failure = "interrupted";
      break;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      char text[96];
      std::snprintf(text, sizeof text, "Gmsh did not finish within %.3g s (killed)", limit_s);
      failure = text;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::string message;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) message.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  if (!failure.empty()) return {failure, 0, pid};
  if (WIFEXITED(status) && WEXITSTATUS(status) < 100) return {{}, WEXITSTATUS(status), pid};
  if (!message.empty()) return {message, 0, pid};
  if (WIFSIGNALED(status)) return {"the meshing process died of signal " + std::to_string(WTERMSIG(status)), 0, pid};
  return {"the meshing process exited with status " + std::to_string(WEXITSTATUS(status)), 0, pid};
}

// A user's mesh_file, checked before anything starts: a Gmsh .msh (its first line, so that
// Gmsh never runs another kind of file as a script) that follows the naming contract.
void check_mesh_file(const std::filesystem::path& file, const PrepareMeshOptions& options) {
  const std::string key = "solver.euler.mesh_file " + file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MeshPreparationError(key + ": expected a readable Gmsh mesh, found " + std::strerror(errno));
  std::string first;
  std::getline(in, first);
  if (!first.starts_with("$MeshFormat"))
    throw MeshPreparationError(key + ": expected a Gmsh .msh file (first line $MeshFormat), found '" +
                               first.substr(0, 40) + "'");
#ifdef FLIGHTSIM_HAVE_MESHGEN
  const ChildOutcome child = run_in_child(
      [&] {
        const auto inventory = flightsim::meshgen::inspect_mesh(file);
        std::string issues;
        for (const auto& issue : inventory.issues) issues += "\n  " + issue;
        if (!issues.empty()) throw std::runtime_error("the mesh breaks the naming contract (meshgen/naming.hpp):" + issues);
        return 0;
      },
      options.time_limit_s, options.interrupted);
  if (!child.failure.empty()) throw MeshPreparationError(key + ": " + child.failure);
#else
  (void)options;
#endif
}

}  // namespace

std::optional<PreparedMesh> prepare_mesh(scenario::Scenario& s, const PrepareMeshOptions& options) {
  if (s.solver.model != scenario::SolverModel::euler) return std::nullopt;
  scenario::EulerConfig& euler = s.solver.euler;
  if (!euler.mesh_file.empty()) {
    check_mesh_file(euler.mesh_file, options);
    return std::nullopt;
  }
  if (euler.mesh_preset.empty())
    throw MeshPreparationError("solver.euler: model euler needs a mesh: set mesh_file (a Gmsh .msh) or mesh_preset "
                               "(coarse, medium or fine; the launcher meshes the aircraft)");
  const std::string aircraft_file =
      s.aircraft.source_file.empty() ? std::string("(scenario's inline aircraft)") : s.aircraft.source_file.string();
#ifdef FLIGHTSIM_HAVE_MESHGEN
  namespace mg = flightsim::meshgen;
  const bool disks = s.solver.rotor_model == scenario::RotorModel::actuator_disk;
  try {
    const mg::RotorZoneOptions rotors{.resolved = !disks, .pitch_zones = !disks && s.solver.resolved.blade_pitch};
    mg::MeshRequest req = mg::aircraft_mesh_request(s.aircraft, mg::parse_preset(euler.mesh_preset), rotors);
    if (disks) req = mg::conformal(req);
    if (options.say)
      options.say("meshing " + s.aircraft.name + ", " + euler.mesh_preset + (disks ? " (actuator disks)" : " (resolved blades)") +
                  " ...");
    // Meshed (and stored in the cache) by a child; then read back here as a cache hit.
    const mg::CacheOptions cache{.dir = options.cache_dir};
    const ChildOutcome child = run_in_child([&] { return mg::cached_mesh(req, cache).from_cache ? 1 : 0; },
                                            options.time_limit_s, options.interrupted);
    if (!child.failure.empty()) {
      // A killed child leaves its half-written .tmp-<hash>-<pid>.msh in the cache.
      const std::filesystem::path dir = options.cache_dir.empty() ? mg::default_cache_dir() : options.cache_dir;
      const std::string tail = "-" + std::to_string(child.pid) + ".msh";
      std::error_code ec;
      for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(".tmp-", 0) == 0 && name.size() > tail.size() && name.ends_with(tail))
          std::filesystem::remove(entry.path(), ec);
      }
      throw std::runtime_error(child.failure);
    }
    mg::MeshResult res = mg::cached_mesh(req, cache);
    if (!res.from_cache) throw std::runtime_error("the mesh made by the meshing process is not in the cache " +
                                                  (options.cache_dir.empty() ? mg::default_cache_dir() : options.cache_dir).string());
    res.from_cache = child.code == 1;
    PreparedMesh out{res.file, res.stats.cells, res.stats.seconds, res.from_cache};
    if (options.say) {
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.0f s", res.stats.seconds);
      options.say(res.from_cache ? "mesh from cache: " + grouped(res.stats.cells) + " cells, " + res.file.string()
                                 : grouped(res.stats.cells) + " cells in " + secs + ", " + res.file.string());
    }
    euler.mesh_file = res.file;
    euler.mesh_preset.clear();
    return out;
  } catch (const std::exception& e) {
    throw MeshPreparationError("meshing aircraft " + aircraft_file + " (solver.euler.mesh_preset " + euler.mesh_preset +
                               ") failed: " + e.what());
  }
#else
  (void)options;
  throw MeshPreparationError("solver.euler.mesh_preset: this build has no mesh generator (common/meshgen); "
                             "set mesh_file to mesh aircraft " + aircraft_file + " yourself");
#endif
}

}  // namespace flightsim::launcher
