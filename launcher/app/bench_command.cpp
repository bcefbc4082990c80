// SPDX-License-Identifier: MIT
#include "bench_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "json_writer.hpp"
#include "program_lookup.hpp"
#include "run_command.hpp"
#include "util/checkpoint_file.hpp"
#include "util/process_options.hpp"

namespace flightsim::launcher {
namespace fs = std::filesystem;
namespace {

struct Bench {
  const char* name;
  const char* what;
  int (*run)(bool quick);    // measured here, or
  const char* program;       // a sibling program that prints the JSON itself; both null: not built yet
  const char* subcommand;    // its first argument, if any
};

// Runs a benchmark program from build/bin, passing --quick and `extra`; its stdout (ending in
// the JSON line) goes straight to ours.
int run_program(const char* program, const char* subcommand, bool quick, const std::vector<std::string>& extra) {
  fs::path path;
  try {
    path = sibling_executable(program);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flightsim bench: %s\n", e.what());
    return 2;
  }
  std::vector<std::string> args = {path.string()};
  if (subcommand != nullptr) args.emplace_back(subcommand);
  if (quick) args.emplace_back("--quick");
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 1;
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::perror(argv[0]);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

// A number after "key": in a flat JSON object (summary.json, solver_timing.json).
double json_number(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string json = text.str();
  const auto at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? 0.0 : std::stod(json.substr(at + key.size() + 4));
}

// The lock-step loop alone: the solver fixture on 2 ranks, dynamics and control, through
// DDS on loopback. Its step time is the floor under every flight's bus_wait_share. Flown again
// under --restarts 1: dynamics_svc and control_svc then write a rejoin point after every step
// (issue 22), whose cost shows most here, on the shortest step there is.
int bench_loop(bool quick) {
  (void)quick;  // the loop bench is already short
  const fs::path scenario = fs::path(FLIGHTSIM_SOURCE_DIR) / "configs" / "bench" / "loop.yaml";
  struct Flown {
    double steps = 0, wall_s = 0, sim_s = 0;
  };
  const auto fly = [&](std::optional<int> restarts, Flown& f) {
    const fs::path out = fs::temp_directory_path() / ("flightsim-bench-loop-" + util::make_run_id());
    RunOptions run{scenario, 2, out, "bench-loop-" + std::to_string(getpid()) + (restarts ? "-r" : ""), std::nullopt, true};
    run.restarts = restarts;
    const int code = run_command(run);
    if (code == 0) {  // the run's own summary carries steps and wall time
      f = {json_number(out / "summary.json", "steps"), json_number(out / "summary.json", "wall_s"),
           json_number(out / "summary.json", "sim_s")};
    }
    fs::remove_all(out);
    return code;
  };
  Flown plain, rejoinable;
  if (const int code = fly(std::nullopt, plain); code != 0) return code;
  if (const int code = fly(1, rejoinable); code != 0) return code;
  const auto step_ms = [](const Flown& f) { return 1e3 * f.wall_s / std::max(1.0, f.steps); };
  JsonObject figures;
  figures.add("benchmark", "loop")
      .add("scenario", scenario.string())
      .add("ranks", 2)
      .add("steps", static_cast<long long>(plain.steps))
      .add("sim_s", plain.sim_s)
      .add("wall_s", plain.wall_s)
      .add("step_ms_including_startup", step_ms(plain))
      .add("step_ms_with_rejoin_points", step_ms(rejoinable));
  std::printf("%s\n", figures.str().c_str());
  return 0;
}

// The octorotor hovering on actuator disks in computed air, the whole loop through DDS: wall
// time per simulated second and where a step's time goes (solver rank 0's split).
int bench_flight(bool quick) {
  const fs::path scenario = fs::path(FLIGHTSIM_SOURCE_DIR) / "configs" / "bench" / "flight.yaml";
  const fs::path out = fs::temp_directory_path() / ("flightsim-bench-flight-" + util::make_run_id());
  RunOptions run{scenario, 2, out, "bench-flight-" + std::to_string(getpid()), std::nullopt, true};
  (void)quick;
  const auto t0 = std::chrono::steady_clock::now();
  const int code = run_command(run);
  if (code != 0) return code;
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const fs::path summary = out / "summary.json", timing = out / "solver_timing.json";
  const double steps = json_number(summary, "steps"), wall_s = json_number(summary, "wall_s"),
               sim_s = json_number(summary, "sim_s");
  const double solver = json_number(timing, "solver_s_per_step"), sources = json_number(timing, "sources_s_per_step"),
               bus = json_number(timing, "bus_wait_s_per_step"), ranks_wait = json_number(timing, "rank_wait_s_per_step");
  const double step = solver + sources + bus + ranks_wait;
  // The run's default checkpoints (run.checkpoint_every_s not given: ten per flight): their
  // size per cell (every rank's file of the newest) and their share of the flight's step time.
  const double cells = json_number(timing, "cells");
  double checkpoint_bytes = 0.0;
  if (const auto steps_kept = util::checkpoint_steps(util::checkpoint_root(out)); !steps_kept.empty()) {
    for (const auto& e : fs::directory_iterator(util::checkpoint_step_dir(util::checkpoint_root(out), steps_kept.front())))
      if (e.path().filename().string().starts_with("rank_")) checkpoint_bytes += static_cast<double>(fs::file_size(e.path()));
  }
  const double checkpoint_per_step = json_number(timing, "checkpoint_s_per_step");
  JsonObject figures;
  figures.add("benchmark", "flight")
      .add("scenario", scenario.string())
      .add("cells", static_cast<long long>(json_number(timing, "cells")))
      .add("ranks", 2)
      .add("steps", static_cast<long long>(steps))
      .add("sim_s", sim_s)
      .add("wall_s", wall_s)
      .add("wall_s_including_mesh_and_startup", total_s)
      .add("wall_s_per_sim_s", sim_s > 0 ? wall_s / sim_s : 0.0)
      .add("minutes_for_10_s_of_flight", sim_s > 0 ? wall_s / sim_s * 10.0 / 60.0 : 0.0)
      .add("inner_iterations_per_step", json_number(timing, "inner_iterations_per_step"))
      .add("step_s", step)
      .add("solver_share", step > 0 ? solver / step : 0.0)
      .add("sources_share", step > 0 ? sources / step : 0.0)
      .add("bus_wait_share", step > 0 ? bus / step : 0.0)
      .add("rank_wait_share", step > 0 ? ranks_wait / step : 0.0)
      .add("checkpoints", static_cast<long long>(json_number(timing, "checkpoints")))
      .add("checkpoint_bytes_per_cell", cells > 0 ? checkpoint_bytes / cells : 0.0)
      .add("checkpoint_write_s", json_number(timing, "checkpoint_write_s"))
      .add("checkpoint_overhead_share", step > 0 ? checkpoint_per_step / (step + checkpoint_per_step) : 0.0);
  std::printf("%s\n", figures.str().c_str());
  fs::remove_all(out);
  return 0;
}

// A benchmark that is a script in scripts/, given build/bin: it flies and compares whole runs.
int run_script(const char* script, bool quick) {
  const std::string command = (fs::path(FLIGHTSIM_SOURCE_DIR) / "scripts" / script).string() + " " +
                              sibling_executable("flightsim").parent_path().string() + (quick ? " --quick" : "");
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

// The Foxglove bridge's: its clients are Foxglove's own (npm).
int bench_foxglove(bool quick) { return run_script("bench_foxglove.sh", quick); }

// The inner solvers' in a flight: the demo per setting against converged inner iterations.
int bench_inner(bool quick) { return run_script("bench_inner.sh", quick); }

constexpr std::array<Bench, 9> benches{{
    {"loop", "lock-step loop through DDS with the solver fixture (2 ranks)", bench_loop, nullptr, nullptr},
    {"solver", "flow solver cell-stage updates per second per core, 1 and 2 ranks (issue 3)", nullptr, "solver_bench", nullptr},
    {"interface", "sliding-interface share of a step, octorotor coarse, 8 turning zones (issue 4)", nullptr, "interface_bench", nullptr},
    {"mesh", "aircraft meshing time and cell counts per preset (issue 4)", nullptr, "mesh_bench", nullptr},
    {"flight", "wall time per simulated second, octorotor hover on actuator disks (issue 5)", bench_flight, nullptr, nullptr},
    {"inner", "the demo's wall time and accuracy per inner solver, against converged iterations (issue 25)", bench_inner, nullptr, nullptr},
    {"recorder", "recorder write rate without loss on loopback (issue 7)", nullptr, "recorder", "bench"},
    {"viewer", "ms per frame at 1280x720, 128x96x128 lattice (issue 8)", nullptr, "bench_viewer", nullptr},
    {"foxglove", "Foxglove bridge: messages and MB/s to 1 and 4 clients, a flight's slowdown (issue 24)", bench_foxglove, nullptr, nullptr},
}};
}  // namespace

std::string bench_listing() {
  std::string text;
  for (const auto& b : benches) {
    text += std::string("  ") + b.name + std::string(12 - std::string(b.name).size(), ' ') + b.what +
            (b.run || b.program ? "" : "  [not built yet]") + "\n";
  }
  return text;
}

// --security: a test PKI (scripts/make_test_pki.sh) with an identity for every participant the
// benchmarks start, named to every process through FLIGHTSIM_DDS_SECURITY (bus/dds_security.hpp).
bool use_test_pki() {
  const fs::path dir = fs::temp_directory_path() / ("flightsim-bench-pki-" + util::make_run_id());
  std::string command = (fs::path(FLIGHTSIM_SOURCE_DIR) / "scripts" / "make_test_pki.sh").string() + " " + dir.string() +
                        " flightsim recorder dynamics_svc control_svc viewer_svc load_generator";
  for (int r = 0; r < 16; ++r) command += " solver_rank_" + std::to_string(r);
  if (std::system((command + " >&2").c_str()) != 0) {
    std::fprintf(stderr, "flightsim bench --security: could not make a test PKI in %s (openssl missing?)\n", dir.c_str());
    return false;
  }
  ::setenv("FLIGHTSIM_DDS_SECURITY", dir.c_str(), 1);
  return true;
}

int bench_command(const BenchOptions& options) {
  for (const auto& b : benches) {
    if (options.name != b.name) continue;
    std::vector<std::string> extra;
    if (!options.mesh.empty()) {
      if (options.name != "solver") {
        std::fprintf(stderr, "flightsim bench %s: --mesh is the solver benchmark's only\n", b.name);
        return 2;
      }
      if (!fs::is_regular_file(options.mesh)) {
        std::fprintf(stderr, "flightsim bench solver: --mesh %s: no such file (expected a Gmsh .msh)\n", options.mesh.c_str());
        return 2;
      }
      extra = {"--mesh", fs::absolute(options.mesh).string()};
    }
    if (options.security && !use_test_pki()) return 1;
    if (b.program != nullptr) return run_program(b.program, b.subcommand, options.quick, extra);
    if (b.run == nullptr) {
      std::fprintf(stderr, "flightsim bench: '%s' is not built yet. Benchmarks:\n%s", b.name, bench_listing().c_str());
      return 2;
    }
    return b.run(options.quick);
  }
  std::fprintf(stderr, "flightsim bench: unknown benchmark '%s'. Benchmarks:\n%s", options.name.c_str(),
               bench_listing().c_str());
  return 2;
}

}  // namespace flightsim::launcher
