// SPDX-License-Identifier: MIT
#include "run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <optional>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <thread>

#include "bus/reader.hpp"
#include "prepare_mesh.hpp"
#include "process_group.hpp"
#include "program_lookup.hpp"
#include "progress.hpp"
#include "run_folder.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/to_resolved_yaml.hpp"
#include "stop_signals.hpp"
#include "util/process_options.hpp"

namespace flightsim::launcher {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::vector<std::string> common_args(const fs::path& scenario, const std::string& run_id, int domain,
                                     const fs::path& out) {
  return {"--scenario", scenario.string(), "--run-id", run_id, "--domain", std::to_string(domain),
          "--out", out.string()};
}

fs::path mpirun_path() {
  const fs::path configured = MPIEXEC_EXECUTABLE;
  if (!configured.empty() && fs::exists(configured)) return configured;
  if (auto found = find_on_path("mpirun")) return *found;
  throw std::runtime_error("mpirun not found (looked for " + configured.string() + " and on PATH); run scripts/setup.sh");
}

std::vector<ProcessSpec> process_specs(const scenario::Scenario& s, const fs::path& scenario_file,
                                       const std::string& run_id, const fs::path& out) {
  const auto args = common_args(scenario_file, run_id, s.bus.domain_id, out);
  auto service = [&](const std::string& name) {
    ProcessSpec spec{name, {sibling_executable(name).string()}, out / "logs" / (name + ".out"), {}};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    return spec;
  };
  const std::string solver_program = s.solver.model == scenario::SolverModel::fixture ? "solver_fixture" : "solver_ranks";
  ProcessSpec solver{"solver_ranks",
                     {mpirun_path().string(), "-np", std::to_string(s.solver.ranks), "--oversubscribe",
                      "--bind-to", "none", sibling_executable(solver_program).string()},
                     out / "logs" / "solver_ranks.out",
                     // mpirun refuses root without both; the single-copy mechanism needs ptrace,
                     // which containers forbid.
                     {{"OMPI_ALLOW_RUN_AS_ROOT", "1"},
                      {"OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1"},
                      {"OMPI_MCA_btl_vader_single_copy_mechanism", "none"}}};
  solver.argv.insert(solver.argv.end(), args.begin(), args.end());
  std::vector<ProcessSpec> specs = {service("dynamics_svc"), service("control_svc"), solver};
  // The viewer renders the flight into flight.mp4 while it runs (it drops frames rather
  // than slow the flight) and ends by itself after the last state. It only reads the bus, so
  // the flight does not need it: if it dies, the flight goes on (rerender_video).
  if (s.output.video) {
    specs.push_back(service("viewer_svc"));
    specs.back().essential = false;
  }
  return specs;
}

// The recorder of the run: every topic of run/<run-id> into recording.mcap (issue 7).
ProcessSpec recorder_spec(const scenario::Scenario& s, const std::string& run_id, const fs::path& out) {
  return {"recorder",
          {sibling_executable("recorder").string(), "--log-file", (out / "logs" / "recorder.log").string(), "record",
           "--out", (out / "recording.mcap").string(), "--domain", std::to_string(s.bus.domain_id), "--partition",
           "run/" + run_id, "--scenario", (out / "scenario.yaml").string()},
          out / "logs" / "recorder.out",
          {}};
}

// A viewer that died leaves flight.mp4 without its index (a killed MP4 does not play): the
// recording has every sample it drew from, so the video is drawn again, whole, from it.
// Returns an empty string or why it could not.
std::string rerender_video(const scenario::Scenario& s, const std::string& run_id, const fs::path& out,
                           const StopSignals& stop) {
  const fs::path recording = out / "recording.mcap";
  if (!fs::exists(recording)) return "no recording.mcap to draw it from";
  ProcessGroup group(std::chrono::seconds(3));
  // In a folder of its own (the live viewer's log stays); the new video replaces the broken
  // one only once it is whole.
  const fs::path folder = out / "logs" / "viewer_rerender";
  group.start({"viewer_svc (re-render)",
               {sibling_executable("viewer_svc").string(), "--from", recording.string(), "--scenario",
                (out / "scenario.yaml").string(), "--run-id", run_id, "--out", folder.string()},
               folder / "viewer_svc.out",
               {}});
  // A recording draws at a few frames per second of wall time at most: a generous bound.
  const auto deadline = Clock::now() + std::chrono::seconds(60) + std::chrono::duration<double>(s.time.steps * 0.5);
  while (Clock::now() < deadline && !stop.requested()) {
    if (auto exited = group.wait_any(std::chrono::milliseconds(200), stop.fd())) {
      if (exited->exit_code != 0) return describe(*exited);
      std::error_code ec;
      fs::rename(folder / "flight.mp4", out / "flight.mp4", ec);
      return ec ? "cannot move " + (folder / "flight.mp4").string() + ": " + ec.message() : std::string{};
    }
  }
  return stop.requested() ? "interrupted" : "it took too long and was stopped";
}

// Starts the recorder and waits for its status "ready": from then on every writer the run
// creates is discovered by it, and the lock-step topics (reliable, transient-local) hand it
// whatever they wrote before it matched. Returns an empty string or why it failed.
std::string start_recorder(ProcessGroup& group, const ProcessSpec& spec, bus::Reader<msg::Status>& status,
                           double timeout_s, const StopSignals& stop) {
  try {
    group.start(spec);
  } catch (const std::exception& e) {
    return e.what();
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline) {
    if (auto exited = group.wait_any(std::chrono::milliseconds(0))) return describe(*exited);
    if (stop.requested()) return "interrupted by signal " + std::to_string(stop.signal());
    if (auto st = status.pop(std::chrono::milliseconds(50))) {
      if (st->who() == "recorder" && (st->state() == "ready" || st->state() == "recording")) return {};
    }
  }
  return "the recorder did not report ready within " + std::to_string(static_cast<int>(timeout_s)) + " s";
}

class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void show(const Progress& p) {
    if (quiet_) return;
    const auto now = Clock::now();
    if (!tty_ && now - last_ < std::chrono::seconds(5)) return;
    last_ = now;
    const std::string line = progress_line(p);
    if (tty_) {
      std::fprintf(stderr, "\r%s\033[K", line.c_str());
      shown_ = true;
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  }
  void end_line() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  bool quiet_, tty_, shown_ = false;
  Clock::time_point last_{};
};

void say(const std::string& text) { std::fprintf(stderr, "flightsim: %s\n", text.c_str()); }

}  // namespace

std::string rank_count_issue(int ranks, bool oversubscribe) {
  const unsigned cores = std::thread::hardware_concurrency();
  if (oversubscribe || cores == 0 || ranks <= static_cast<int>(cores)) return {};
  return "solver.ranks " + std::to_string(ranks) + ": expected at most the " + std::to_string(cores) +
         " cores of this machine, found " + std::to_string(ranks) +
         "; use --ranks N (or --set solver.ranks=N), or --oversubscribe to run more ranks than cores";
}

int run_command(const RunOptions& options) {
  StopSignals stop;  // before any thread exists, so all inherit the blocked mask
  scenario::Scenario s;
  try {
    s = scenario::load_scenario(options.scenario, options.load);
  } catch (const scenario::ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (options.ranks) {
    if (*options.ranks < 1) {
      say("--ranks: expected a rank count of at least 1, found " + std::to_string(*options.ranks));
      return 2;
    }
    s.solver.ranks = *options.ranks;
  }
  if (const std::string issue = rank_count_issue(s.solver.ranks, options.oversubscribe); !issue.empty()) {
    say(issue);
    return 2;
  }
  if (options.domain_id) s.bus.domain_id = *options.domain_id;
  const std::string run_id = options.run_id.empty() ? util::make_run_id() : options.run_id;
  if (!std::regex_match(run_id, std::regex("[A-Za-z0-9._-]+"))) {
    say("--run-id: expected letters, digits, '.', '_' or '-', found '" + run_id + "'");
    return 2;
  }
  const fs::path out = fs::absolute(options.out_dir.empty() ? fs::path("runs") / run_id : options.out_dir);
  try {
    check_run_folder_free(out);  // before meshing, which can take minutes
  } catch (const std::exception& e) {
    say(e.what());
    return 2;
  }
  // The flow solver's mesh, before the run folder or any process exists: a mesh_preset becomes
  // the cached mesh's path in mesh_file, which the resolved scenario hands every process.
  try {
    PrepareMeshOptions mesh_options;
    if (!options.quiet) mesh_options.say = [](const std::string& text) { say(text); };
    mesh_options.interrupted = [&stop] { return stop.requested(); };
    (void)prepare_mesh(s, mesh_options);
  } catch (const MeshPreparationError& e) {
    say(e.what());
    return stop.requested() ? 130 : 2;
  }
  std::vector<ProcessSpec> specs;
  const bool record = s.output.record && !options.no_record;
  std::optional<ProcessSpec> recording;
  try {
    create_run_folder(out);
    specs = process_specs(s, out / "scenario.yaml", run_id, out);
    if (record) recording = recorder_spec(s, run_id, out);
  } catch (const std::exception& e) {
    say(e.what());
    return 2;
  }
  s.output.record = record;  // the processes gate their first writes on the recorder (recording_gate.hpp)
  // The scenario as run, with every default and override, is what each process reads.
  {
    std::ofstream file(out / "scenario.yaml");
    file << scenario::to_resolved_yaml(s);
  }

  RunSummary summary;
  summary.scenario = s.name;
  summary.run_id = run_id;
  summary.ranks = s.solver.ranks;
  const auto started = Clock::now();
  ProgressPrinter printer(options.quiet);
  Progress progress{0, s.time.steps, s.time.dt_s, 0.0};
  std::string failure;
  int exit_code = 0;
  bool viewer_failed = false;
  {
    bus::Participant participant({s.bus.domain_id, run_id, "flightsim"});
    bus::Reader<msg::Status> status(participant);
    ProcessGroup group(std::chrono::seconds(3));
    // The recorder starts first and stops last, with time to write what it holds.
    ProcessGroup recorder_group(std::chrono::seconds(30));
    say("run " + run_id + ": " + std::to_string(s.solver.ranks) + " solver ranks, dynamics_svc, control_svc" +
        (s.output.video ? ", viewer_svc" : "") + (recording ? ", recorder" : "") + "; folder " + out.string());
    if (recording) failure = start_recorder(recorder_group, *recording, status, s.bus.startup_timeout_s, stop);
    if (!failure.empty()) failure = "recorder: " + failure;
    try {
      if (failure.empty()) {
        for (const auto& spec : specs) group.start(spec);
      }
    } catch (const std::exception& e) {
      failure = e.what();
    }
    // A peer that stays silent is reported by the processes themselves (by name); this
    // watchdog only catches a run in which nothing moves at all (no step, nobody computing).
    const double patience_s = s.bus.startup_timeout_s + 2.0 * s.bus.peer_timeout_s + 5.0;
    auto last_change = Clock::now();
    std::int64_t last_step = -1;
    while (failure.empty() && group.running() > 0) {
      if (auto exited = group.wait_any(std::chrono::milliseconds(200), stop.fd())) {
        summary.cpu_s[exited->name] += exited->cpu_s;
        const bool essential = std::none_of(specs.begin(), specs.end(),
                                            [&](const ProcessSpec& p) { return p.name == exited->name && !p.essential; });
        if (exited->exit_code != 0 && !essential) {
          printer.end_line();
          say(describe(*exited) + "\nthe flight goes on without it" +
              (recording ? "; the video will be drawn again from the recording at the end" : ""));
          viewer_failed = true;
        } else if (exited->exit_code != 0) {
          failure = describe(*exited);
          break;
        }
      }
      if (auto exited = recorder_group.wait_any(std::chrono::milliseconds(0))) {
        failure = "the recorder stopped during the run: " + describe(*exited);
        break;
      }
      if (stop.requested()) {
        failure = "interrupted by signal " + std::to_string(stop.signal());
        exit_code = 130;
        break;
      }
      while (auto st = status.pop(std::chrono::milliseconds(0))) {
        if (st->state() == "computing") last_change = Clock::now();  // a long step, moving (resolved substeps)
        if (st->state() == "computing" && st->who() == "solver_rank_0") progress.detail = "solver " + st->detail();
        if (st->who() == "dynamics_svc" && st->last_step() > progress.step) {
          progress.detail.clear();
          progress.step = st->last_step();
          progress.steps_per_s = st->steps_per_s();
        }
      }
      if (progress.step != last_step) {
        last_step = progress.step;
        last_change = Clock::now();
      } else if (std::chrono::duration<double>(Clock::now() - last_change).count() > patience_s) {
        failure = "no progress for " + std::to_string(static_cast<int>(patience_s)) + " s at step " +
                  std::to_string(progress.step);
        break;
      }
      printer.show(progress);
    }
    printer.end_line();
    if (!failure.empty()) {
      say("stopping every process: " + failure);
      for (const auto& e : group.stop_all()) {
        summary.cpu_s[e.name] += e.cpu_s;
        if (!e.stopped_by_us && e.exit_code != 0) say("also: " + describe(e));
      }
      if (exit_code == 0) exit_code = 1;
    } else {
      progress.step = s.time.steps;
    }
    // Everyone else has ended (their writers waited for acknowledgments): the recorder has
    // received everything; SIGTERM makes it write the rest and close the file.
    for (const auto& e : recorder_group.stop_all()) {
      summary.cpu_s[e.name] += e.cpu_s;
      if (e.signal == SIGKILL) {
        say("the recorder did not close recording.mcap within 30 s and was killed; `recorder recover` repairs it");
      } else if (e.exit_code != 0) {
        say("recorder: " + describe(e));
      }
    }
  }
  if (viewer_failed && recording && exit_code != 130) {
    say("drawing flight.mp4 again from recording.mcap");
    if (const std::string why = rerender_video(s, run_id, out, stop); !why.empty())
      say("could not draw the video again: " + why + " (viewer_svc --from recording.mcap does it by hand)");
  }
  summary.outcome = failure.empty() ? "completed" : "failed: " + failure.substr(0, failure.find('\n'));
  summary.steps = progress.step;
  summary.sim_s = static_cast<double>(progress.step) * s.time.dt_s;
  summary.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  summary.files = list_outputs(out);
  write_summary(out, summary);
  if (failure.empty()) {
    char text[256];
    std::snprintf(text, sizeof text, "completed %lld steps (%.4g s simulated) in %.3g s; results in ",
                  static_cast<long long>(summary.steps), summary.sim_s, summary.wall_s);
    say(text + out.string());
  }
  return exit_code;
}

}  // namespace flightsim::launcher
