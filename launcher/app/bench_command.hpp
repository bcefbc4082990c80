// SPDX-License-Identifier: MIT
// `flightsim bench NAME`: the one entry to the benchmarks of DESIGN §6. Progress goes to
// stderr, one JSON object is the last line of stdout.
#pragma once

#include <string>

namespace flightsim::launcher {

struct BenchOptions {
  std::string name;
  bool quick = false;
  bool security = false;  // every participant under DDS Security (a test PKI made for the benchmark)
  std::string mesh;       // solver only: time this Gmsh mesh instead of the Kuhn box
};

// Exit status: 0 measured, 2 unknown or not yet built benchmark.
int bench_command(const BenchOptions& options);

// Names and whether they are built yet, for --help and errors.
[[nodiscard]] std::string bench_listing();

}  // namespace flightsim::launcher
