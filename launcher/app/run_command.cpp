// SPDX-License-Identifier: MIT
#include "run_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <thread>

#include "bus/dds_security.hpp"
#include "bus/multi_host_profile.hpp"
#include "hosts_file.hpp"
#include "preflight.hpp"
#include "run_staging.hpp"
#include "prepare_mesh.hpp"
#include "run_checkpoints.hpp"
#include "run_folder.hpp"
#include "run_supervisor.hpp"
#include "scenario/load_scenario.hpp"
#include "scenario/to_resolved_yaml.hpp"
#include "stop_signals.hpp"
#include "util/process_options.hpp"

namespace flightsim::launcher {
namespace fs = std::filesystem;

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
  if (options.restarts) s.run.restarts = *options.restarts;
  std::optional<HostsPlan> hosts;
  if (!options.hosts.empty()) {
    try {
      hosts = read_hosts_file(options.hosts, s.solver.ranks);
    } catch (const HostsFileError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  }
  // `fastdds discovery` runs without DDS Security, and secured clients cannot trust it: Debian's
  // Fast DDS 2.9 has no secure discovery server (it came with 2.10, eProsima/Fast-DDS#3283).
  if (hosts && hosts->discovery_server && !s.bus.security.empty()) {
    if (hosts->discovery_given) {
      say(hosts->file.string() + ": discovery: server cannot serve a run with bus.security (Fast DDS 2.9's discovery "
          "server has no DDS Security); use discovery: unicast");
      return 2;
    }
    say("bus.security: the " + std::to_string(hosts->hosts.size()) + " hosts discover each other by unicast, not "
        "through a discovery server (Fast DDS 2.9's has no DDS Security)");
    hosts->discovery_server = false;
  }
  if (hosts) {
    if (const std::string why = unreachable_host(*hosts, options.oversubscribe); !why.empty()) {
      say(why);
      return 2;
    }
  }
  if (!s.bus.security.empty()) {  // every participant of the run, by the name it authenticates with
    std::vector<std::string> names{"flightsim", "dynamics_svc", "control_svc"};
    if ((s.output.record && !options.no_record) || s.output.foxglove_port > 0) names.push_back("recorder");
    if (s.output.video) names.push_back("viewer_svc");
    for (int r = 0; r < s.solver.ranks; ++r) names.push_back("solver_rank_" + std::to_string(r));
    if (const std::string why = missing_identity(s.bus.security, names); !why.empty()) {
      say(why);
      return 2;
    }
  }
  // Only this host's cores are known here: with --hosts, the ranks placed on it.
  const int ranks_here = hosts ? hosts->host(hosts->launcher_host).ranks : s.solver.ranks;
  if (const std::string issue = rank_count_issue(ranks_here, options.oversubscribe); !issue.empty()) {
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
  if (const std::string why = port_in_use(s.output.foxglove_port); !why.empty()) {
    say("--foxglove / output.foxglove_port: " + why);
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
  const bool record = s.output.record && !options.no_record;
  try {
    create_run_folder(out);
  } catch (const std::exception& e) {
    say(e.what());
    return 2;
  }
  if (hosts) {  // the run folder is where every host looks for it, or can be copied there
    if (const std::string why = hosts->shared_file_system ? unshared_run_folder(*hosts, out) : missing_rsync(*hosts);
        !why.empty()) {
      say(why);
      std::error_code ec;
      fs::remove_all(out, ec);  // made just now, empty but for its logs folder
      return 2;
    }
  }
  if (s.solver.model == scenario::SolverModel::euler && !s.solver.euler.mesh_file.empty()) {
    try {
      record_run_mesh(out, s.solver.euler.mesh_file);
    } catch (const std::exception& e) {
      say(e.what());
      return 1;
    }
  }
  bus::use_security(s.bus.security);  // this launcher's participant and every process it starts
  if (hosts) {  // one DDS profile for every host (bus/multi_host_profile.hpp), in the shared run folder
    const fs::path profile = out / "dds_profile.xml";
    std::ofstream(profile) << bus::multi_host_profile(
        hosts->addresses(), hosts->discovery_server ? hosts->host(hosts->launcher_host).address : std::string{});
    ::setenv("FLIGHTSIM_DDS_PROFILE", profile.c_str(), 1);  // this launcher's participant, and every child's
    std::error_code ec;  // `flightsim resume` places the processes as the run did
    fs::copy_file(options.hosts, out / "hosts.yaml", fs::copy_options::overwrite_existing, ec);
    hosts->file = out / "hosts.yaml";
  }
  s.output.record = record;  // the processes gate their first writes on the recorder (recording_gate.hpp)
  // The scenario as run, with every default and override, is what each process reads (and
  // what `flightsim resume` goes on with).
  {
    std::ofstream file(out / "scenario.yaml");
    file << scenario::to_resolved_yaml(s);
  }
  RunSummary summary;
  summary.scenario = s.name;
  summary.run_id = run_id;
  summary.ranks = s.solver.ranks;
  summary.outcome = "running";
  write_summary(out, summary);  // names the run id for a resume, even if this launcher is killed
  Flight flight{s, run_id, out, record, options.quiet, s.run.restarts, hosts};
  return supervise(flight, -1, summary, stop);
}

int resume_command(const ResumeOptions& options) {
  StopSignals stop;
  const fs::path out = fs::absolute(options.run_dir);
  const fs::path scenario_file = out / "scenario.yaml";
  if (!fs::is_directory(out) || !fs::exists(scenario_file)) {
    say(options.run_dir.string() + ": expected a run folder (with the scenario.yaml `flightsim run` wrote), found " +
        (fs::exists(out) ? "no scenario.yaml in it" : "nothing there"));
    return 2;
  }
  scenario::Scenario s;
  try {
    s = scenario::load_scenario(scenario_file);
  } catch (const scenario::ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (options.restarts) s.run.restarts = *options.restarts;
  if (const std::string issue = rank_count_issue(s.solver.ranks, options.oversubscribe); !issue.empty()) {
    say(issue);
    return 2;
  }
  if (const std::string why = port_in_use(s.output.foxglove_port); !why.empty()) {
    say("output.foxglove_port of " + scenario_file.string() + ": " + why);
    return 2;
  }
  if (s.solver.model == scenario::SolverModel::euler) {
    if (const std::string why = run_mesh_mismatch(out, s.solver.euler.mesh_file); !why.empty()) {
      say("cannot resume " + out.string() + ": " + why);
      return 2;
    }
  }
  bus::use_security(s.bus.security);
  std::optional<HostsPlan> hosts;  // a run over several hosts goes on where it ran
  if (fs::exists(out / "hosts.yaml")) {
    try {
      hosts = read_hosts_file(out / "hosts.yaml", s.solver.ranks);
    } catch (const HostsFileError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
    ::setenv("FLIGHTSIM_DDS_PROFILE", (out / "dds_profile.xml").c_str(), 1);
  }
  const CheckpointChoice choice = newest_complete_checkpoint(out, scenario_file, s.solver.ranks, s.output.record);
  for (const std::string& w : choice.warnings) say("warning: " + w);
  if (choice.step < 0) {
    say("cannot resume " + out.string() + ": " + choice.why_none);
    return 2;
  }
  std::string run_id = summary_run_id(out);
  if (run_id.empty()) {
    run_id = util::make_run_id();
    say("warning: " + (out / "summary.json").string() + " names no run id; the resumed run is " + run_id);
  }
  say("resuming " + out.string() + " from the checkpoint of step " + std::to_string(choice.step) + " of " +
      std::to_string(s.time.steps));
  RunSummary summary;
  summary.scenario = s.name;
  summary.run_id = run_id;
  summary.ranks = s.solver.ranks;
  summary.resumed_from = choice.step;
  Flight flight{s, run_id, out, s.output.record, options.quiet, s.run.restarts, hosts};
  return supervise(flight, choice.step, summary, stop);
}

}  // namespace flightsim::launcher
