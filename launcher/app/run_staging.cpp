// SPDX-License-Identifier: MIT
#include "run_staging.hpp"

#include <fstream>
#include <random>

#include "shell_command.hpp"
#include "util/checkpoint_file.hpp"

namespace flightsim::launcher {
namespace fs = std::filesystem;
namespace {

// rsync through the hosts file's agent: -s keeps paths with spaces whole on the other side.
std::string rsync(const HostsPlan& plan, const std::string& options) {
  return "rsync -a -s -e " + shell_quoted(plan.agent) + " " + options;
}

// The command's own words, trimmed to the last lines (rsync's reason is at the end).
std::string run(const std::string& command, const std::string& what) {
  const auto [text, status] = shell_output("timeout 600 " + command + " 2>&1 < /dev/null");
  if (status == 0) return {};
  std::string said = text.substr(0, text.find_last_not_of('\n') + 1);
  if (said.size() > 600) said = "..." + said.substr(said.size() - 600);
  return what + ": " + (status == 124 ? std::string("no end within 600 s") : "exit " + std::to_string(status)) +
         (said.empty() ? std::string{} : ": " + said);
}

std::string on(const Host& h) { return "host " + h.name + " (" + h.address + ")"; }
std::string remote(const Host& h, const fs::path& path) { return shell_quoted(h.address + ":" + path.string()); }
std::string slash(const fs::path& dir) { return dir.string() + "/"; }

}  // namespace

void stage_inputs(const HostsPlan& plan, const fs::path& out, const std::vector<fs::path>& inputs) {
  for (const Host& h : plan.remote_hosts_in_use()) {
    const std::string logs = (out / "logs").string();
    // Each remote process's log of an earlier attempt came back already; what a new process
    // fails to write must not be mistaken for this attempt's.
    std::string why = run(plan.agent_command(h, "mkdir -p " + shell_quoted(logs) + " && rm -f " + shell_quoted(logs) + "/*.log"),
                          "cannot prepare the run folder on " + on(h));
    if (why.empty())
      why = run(rsync(plan, "--include=/logs/ --include=/logs/recording_before_step_*.mcap --exclude=/logs/* "
                            "--exclude=/checkpoints/ --exclude=/flow/ --exclude=/plots/ --exclude=/recording.mcap "
                            "--exclude=/*.mp4 " +
                                shell_quoted(slash(out)) + " " + remote(h, slash(out))),
                "cannot copy the run folder " + out.string() + " to " + on(h));
    // The checkpoints as kept here (the last two): older ones a host still has go, so that a
    // resume never meets a step the run folder no longer holds.
    if (why.empty() && fs::is_directory(util::checkpoint_root(out)))
      why = run(rsync(plan, "--delete " + shell_quoted(slash(util::checkpoint_root(out))) + " " +
                                remote(h, slash(util::checkpoint_root(out)))),
                "cannot copy the checkpoints to " + on(h));
    for (const fs::path& input : inputs) {
      if (!why.empty()) break;
      const bool folder = fs::is_directory(input);
      why = run(plan.agent_command(h, "mkdir -p " + shell_quoted((folder ? input : input.parent_path()).string())),
                "cannot make the folder of " + input.string() + " on " + on(h));
      if (why.empty())
        why = run(rsync(plan, shell_quoted(folder ? slash(input) : input.string()) + " " +
                                  remote(h, folder ? slash(input) : input.string())),
                  "cannot copy " + input.string() + " to " + on(h));
    }
    if (!why.empty()) throw StagingError(plan.file.string() + ": file_system: separate: " + why);
  }
}

std::string gather_outputs(const HostsPlan& plan, const fs::path& out, const std::string& only_host) {
  std::string failures;
  for (const Host& h : plan.remote_hosts_in_use()) {
    if (!only_host.empty() && h.name != only_host) continue;
    const std::string why =
        run(rsync(plan, "--update --exclude=/scenario.yaml --exclude=/dds_profile.xml --exclude=/hosts.yaml "
                        "--exclude=/logs/attempt_*/ --exclude=/logs/recording_before_step_* " +
                            remote(h, slash(out)) + " " + shell_quoted(slash(out))),
            "cannot bring the outputs of " + on(h) + " back into " + out.string());
    if (!why.empty()) failures += (failures.empty() ? "" : "; ") + why;
  }
  // Only rank 0 prunes, on its own disk: what the other hosts kept comes back with the rest.
  util::prune_checkpoints(util::checkpoint_root(out), 2);
  return failures;
}

std::string unshared_run_folder(const HostsPlan& plan, const fs::path& out) {
  const fs::path file = out / ".shared_file_system_check";
  const std::string token = std::to_string(std::random_device{}()) + std::to_string(std::random_device{}());
  std::ofstream(file) << token;
  std::string why;
  for (const Host& h : plan.remote_hosts_in_use()) {
    const auto [text, status] =
        shell_output("timeout 15 " + plan.agent_command(h, "cat " + shell_quoted(file.string())) + " 2>/dev/null < /dev/null");
    if (status != 0 || text != token) {
      why = plan.file.string() + ": " + on(h) + " does not see the run folder " + out.string() +
            " (expected the shared file system of file_system: shared, found " +
            (status == 0 ? "another file there" : "no such file") + "); say file_system: separate to have the launcher "
            "copy the inputs there and the outputs back";
      break;
    }
  }
  std::error_code ec;
  fs::remove(file, ec);
  return why;
}

std::string missing_rsync(const HostsPlan& plan) {
  const std::string advice = " (file_system: separate copies the run folder with it; Debian's rsync package)";
  if (shell_output("rsync --version > /dev/null 2>&1").second != 0) return "rsync not found on this host" + advice;
  for (const Host& h : plan.remote_hosts_in_use()) {
    const auto [text, status] = shell_output("timeout 15 " + plan.agent_command(h, "rsync --version") + " 2>&1 < /dev/null");
    if (status != 0 || text.find("rsync") == std::string::npos)
      return plan.file.string() + ": rsync does not run on " + on(h) + advice;
  }
  return {};
}

}  // namespace flightsim::launcher
