// SPDX-License-Identifier: MIT
// flightsim_check_scenario FILE [--tier NAME] [--set key.path=value ...]: validates a
// scenario; prints the resolved YAML (exit 0) or every issue found (exit 2).
#include <iostream>
#include <string_view>

#include "scenario/load_scenario.hpp"

int main(int argc, char** argv) {
  const char* usage =
      "usage: flightsim_check_scenario FILE [--tier NAME] [--set key.path=value ...]\n"
      "  validates the scenario FILE and the aircraft file it names, with the tier and\n"
      "  overrides applied as `flightsim run` applies them; prints the resolved scenario\n"
      "  (exit 0) or every issue found (exit 2)\n";
  const char* file = nullptr;
  flightsim::scenario::LoadOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cerr << usage;
      return 0;
    }
    if ((arg == "--tier" || arg == "--set") && i + 1 < argc) {
      (arg == "--tier" ? options.tier : options.sets.emplace_back()) = argv[++i];
    } else if (!file && !arg.starts_with("--")) {
      file = argv[i];
    } else {
      std::cerr << "flightsim_check_scenario: unexpected argument '" << arg << "'\n" << usage;
      return 2;
    }
  }
  if (!file) {
    std::cerr << usage;
    return 2;
  }
  const auto scenario = flightsim::scenario::load_scenario_or_exit(file, options);
  std::cout << flightsim::scenario::to_resolved_yaml(scenario);
  return 0;
}
