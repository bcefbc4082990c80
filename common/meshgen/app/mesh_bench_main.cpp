// SPDX-License-Identifier: MIT
// mesh_bench [--quick] [--presets coarse,medium] [--blades]: meshes the octorotor and the
// tiltrotor (no cache) and prints one JSON line: <aircraft>_<preset>_cells and _s, with
// "_blades" in the key for resolved rotors. Progress on stderr.
#include <meshgen/aircraft_file.hpp>
#include <meshgen/generate.hpp>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>

namespace mg = flightsim::meshgen;

int main(int argc, char** argv) {
  CLI::App app{"Mesh generation benchmark (one JSON line on stdout)"};
  std::string configs = FLIGHTSIM_CONFIGS_DIR;
  std::vector<std::string> presets{"coarse"};
  bool quick = false, blades = false;
  int threads = 1;
  app.add_option("--configs", configs, "the configs/ folder holding aircraft/");
  app.add_option("--presets", presets, "presets to time")->delimiter(',');
  app.add_flag("--quick", quick, "octorotor coarse only, sizes doubled (CI smoke check)");
  app.add_flag("--blades", blades, "resolved blades instead of bladeless zones");
  app.add_option("--threads", threads, "Gmsh threads");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / ("flightsim_mesh_bench_" + std::to_string(::getpid()) + ".msh");
  std::ostringstream json;
  json << "{\"threads\":" << threads << ",\"blades\":" << (blades ? "true" : "false");
  try {
    for (const auto& [name, file] : {std::pair{"octorotor", "sd03_octorotor.yaml"}, {"tiltrotor", "v22_tiltrotor.yaml"}}) {
      if (quick && std::string(name) == "tiltrotor") continue;
      const auto aircraft = mg::load_aircraft_file(std::filesystem::path(configs) / "aircraft" / file);
      for (const std::string& p : presets) {
        mg::MeshRequest req = mg::aircraft_mesh_request(aircraft, mg::parse_preset(p), {.resolved = blades});
        req.threads = threads;
        if (quick) {
          req.sizes.body_m *= 2.0, req.sizes.interface_m *= 2.0, req.sizes.blade_m *= 2.0;
          req.sizes.disk_layers = 2;
        }
        std::cerr << "meshing " << name << ' ' << p << (blades ? " with blades" : "") << " ...\n";
        const mg::MeshStats st = mg::generate_mesh(req, tmp);
        std::cerr << "  " << st.cells << " cells in " << st.seconds << " s\n";
        const std::string key = std::string(name) + "_" + p + (blades ? "_blades" : "");
        json << ",\"" << key << "_cells\":" << st.cells << ",\"" << key << "_s\":" << st.seconds;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "mesh_bench: " << e.what() << '\n';
    std::filesystem::remove(tmp);
    return 1;
  }
  std::filesystem::remove(tmp);
  std::cout << json.str() << "}\n";
  return 0;
}
