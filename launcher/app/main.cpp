// SPDX-License-Identifier: MIT
// flightsim: the one command a user runs (DESIGN §1): `flightsim run`, `flightsim resume`,
// `flightsim study`, `flightsim bench`.
#include <CLI/CLI.hpp>

#include "bench_command.hpp"
#include "run_command.hpp"
#include "study_command.hpp"
#include "util/process_options.hpp"

int main(int argc, char** argv) {
  using namespace flightsim::launcher;
  CLI::App app{"flightsim: rotorcraft flight simulation in computed air (solver ranks, dynamics, control, "
               "viewer and recorder on a Fast DDS bus)"};
  app.require_subcommand(1);

  RunOptions run;
  int ranks = -1, domain = -1;  // -1: not given
  CLI::App* run_cmd = app.add_subcommand("run", "run a scenario: start every process, watch them, gather the run folder");
  run_cmd->add_option("scenario", run.scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--ranks", ranks, "solver MPI ranks (default: the scenario's solver.ranks)");
  run_cmd->add_option("--out", run.out_dir, "run folder (default: runs/<run-id>); must be new or empty");
  run_cmd->add_option("--run-id", run.run_id, "run id, also the DDS partition run/<run-id> (default: time and pid)");
  run_cmd->add_option("--domain", domain, "DDS domain id (default: the scenario's bus.domain_id)")->check(CLI::Range(0, 232));
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  run_cmd->add_flag("--no-record", run.no_record, "do not record the run (default: output.record, on)");
  run_cmd->add_option("--tier", run.load.tier, "a tier of the scenario's tiers: section (e.g. laptop, resolved)");
  run_cmd->add_option("--set", run.load.sets, "override a scenario key, validated as the file is: key.path=value "
                                              "(repeatable; e.g. --set solver.ranks=2 --set time.duration_s=1)");
  run_cmd->add_flag("--oversubscribe", run.oversubscribe, "allow more solver ranks than this machine has cores");
  run_cmd->add_option("--hosts", run.hosts, "a hosts file: the run's hosts, their addresses, and where the ranks and "
                      "services go (launcher/app/hosts_file.hpp)")->check(CLI::ExistingFile);
  std::string foxglove_port;
  CLI::Option* foxglove = run_cmd->add_option("--foxglove", foxglove_port, "serve the run to Foxglove (WebSocket bridge) on "
                                              "this local port, 8765 if none is given (as output.foxglove_port)")
                              ->expected(0, 1);
  int run_restarts = -1;
  run_cmd->add_option("--restarts", run_restarts, "after a process dies, go on by itself from the newest checkpoint, "
                                                  "up to N times (default: the scenario's run.restarts)")
      ->check(CLI::NonNegativeNumber);

  ResumeOptions resume;
  int resume_restarts = -1;
  CLI::App* resume_cmd = app.add_subcommand("resume", "go on with a run from its newest complete checkpoint");
  resume_cmd->add_option("run_dir", resume.run_dir, "the run folder `flightsim run` made")->required();
  resume_cmd->add_option("--restarts", resume_restarts, "as for run")->check(CLI::NonNegativeNumber);
  resume_cmd->add_flag("--quiet", resume.quiet, "no progress line");
  resume_cmd->add_flag("--oversubscribe", resume.oversubscribe, "allow more solver ranks than this machine has cores");

  StudyOptions study;
  CLI::App* study_cmd = app.add_subcommand(
      "study", "fly a reference study's cases one after another and write its report (paper vs flightsim)");
  study_cmd->add_option("study", study.study, "000 (tiltrotor descent), 001 (octorotor rotor stop), "
                                              "003 (octorotor forward flight and turns in wind) or all")->required();
  study_cmd->add_option("--out", study.out_dir, "study folder (default: runs/studies/<study>); must be new or "
                                                "empty unless --resume");
  study_cmd->add_option("--cases", study.cases, "only the cases whose name matches this pattern (e.g. '*_30kmh')");
  study_cmd->add_option("--tier", study.load.tier, "the cases' tier (laptop: actuator disks; resolved: meshed blades)");
  study_cmd->add_option("--set", study.load.sets, "override a key of every case: key.path=value (repeatable)");
  study_cmd->add_flag("--resume", study.resume, "keep the cases completed in --out, fly the others, rebuild the report");
  study_cmd->add_flag("--oversubscribe", study.oversubscribe, "allow more solver ranks than this machine has cores");
  study_cmd->add_flag("--quiet", study.quiet, "no progress line");

  BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "run a benchmark; prints one JSON object as the last line\n" + bench_listing());
  bench_cmd->add_option("name", bench.name, "benchmark name")->required();
  bench_cmd->add_flag("--quick", bench.quick, "a smaller version, for CI smoke checks");
  bench_cmd->add_flag("--security", bench.security, "every participant under DDS Security (a test PKI made for it)");
  bench_cmd->add_option("--mesh", bench.mesh, "solver: time this Gmsh mesh (physical surfaces wall*/farfield*) instead of the Kuhn box");

  if (const int code = flightsim::util::parse_command_line(app, argc, argv); code >= 0) return code;
  if (run_cmd->parsed()) {
    if (ranks != -1) run.ranks = ranks;
    if (domain >= 0) run.domain_id = domain;
    if (run_restarts >= 0) run.restarts = run_restarts;
    // An override like any other, so the port is validated as the file's key is.
    if (foxglove->count() > 0) run.load.sets.push_back("output.foxglove_port=" + (foxglove_port.empty() ? "8765" : foxglove_port));
    return run_command(run);
  }
  if (resume_cmd->parsed()) {
    if (resume_restarts >= 0) resume.restarts = resume_restarts;
    return resume_command(resume);
  }
  if (study_cmd->parsed()) return study_command(study);
  return bench_command(bench);
}
