// SPDX-License-Identifier: MIT
#include "process_spec.hpp"

#include <string.h>

namespace flightsim::launcher {

std::string describe(const ProcessExit& exit) {
  std::string text = exit.name + (exit.host.empty() ? "" : " on host " + exit.host) + " (pid " + std::to_string(exit.pid) + ")";
  if (exit.signal != 0) {
    const char* what = ::sigdescr_np(exit.signal);  // thread-safe, unlike strsignal
    text += " was killed by signal " + std::to_string(exit.signal) + " (" +
            (what != nullptr ? what : "unknown") + ")";
    if (exit.stopped_by_us) text += " sent by the launcher";
  } else {
    text += " exited with code " + std::to_string(exit.exit_code);
    if (exit.stopped_by_us) text += " after the launcher asked it to stop";
  }
  if (exit.last_log_lines.empty()) {
    if (!exit.log_file.empty()) text += "\n  log " + exit.log_file.string() + " is empty";
    return text;
  }
  text += "\n  last log lines";
  if (!exit.log_file.empty()) text += " (" + exit.log_file.string() + ")";
  text += ":";
  for (const auto& line : exit.last_log_lines) text += "\n    " + line;
  return text;
}

}  // namespace flightsim::launcher
