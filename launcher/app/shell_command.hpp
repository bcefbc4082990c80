// SPDX-License-Identifier: MIT
#pragma once
// Short commands the launcher runs through a shell and reads back (an agent's `nproc`, rsync
// to another host): quoting for /bin/sh and the output with the exit status.
#include <string>
#include <utility>

namespace flightsim::launcher {

// `s` as one single-quoted /bin/sh word.
[[nodiscard]] std::string shell_quoted(const std::string& s);

// The command's stdout and exit status (127: it could not run, 128: it did not exit).
[[nodiscard]] std::pair<std::string, int> shell_output(const std::string& command);

}  // namespace flightsim::launcher
