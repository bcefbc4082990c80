// SPDX-License-Identifier: MIT
// flightsim_mesh AIRCRAFT.yaml --preset coarse --out FILE.msh [--blades [--pitch-zones]|--no-blades] [--sliding-zones]
//                [--rotor NAME]
// Meshes an aircraft (or one of its rotors alone) through the cache and copies the mesh to --out;
// --check FILE.msh only checks a mesh against the naming contract. Exit 2 on bad input.
#include <meshgen/aircraft_file.hpp>
#include <meshgen/geometry_error.hpp>
#include <meshgen/inspect_mesh.hpp>
#include <meshgen/mesh_cache.hpp>

#include <scenario/scenario_error.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>

namespace mg = flightsim::meshgen;

namespace {

int check(const std::string& file) {
  const mg::MeshInventory inv = mg::inspect_mesh(file);
  for (const auto& z : inv.zones) std::cout << "zone " << z.name << ": " << z.cells << " cells\n";
  for (const auto& g : inv.groups) std::cout << "group " << g.name << ": " << g.faces << " faces in " << g.zone << '\n';
  std::cout << inv.interface_pairs << " interface pairs, " << inv.conformal_zones << " conformal rotor zones\n";
  for (const auto& i : inv.issues) std::cerr << "issue: " << i << '\n';
  return inv.issues.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Mesh an aircraft or one rotor (Gmsh, cached by parameters)"};
  std::string aircraft_file, out, preset = "coarse", rotor, cache_dir, check_file;
  bool blades = false, no_blades = false, no_hub = false, pitch_zones = false, no_cache = false, verbose = false, sliding = false;
  int threads = 1;
  app.add_option("aircraft", aircraft_file, "aircraft or scenario file (YAML)");
  app.add_option("--preset", preset, "coarse | medium | fine")->check(CLI::IsMember({"coarse", "medium", "fine"}));
  app.add_option("--out", out, "where to write the .msh (v4.1)");
  app.add_flag("--blades", blades, "resolved blades in every rotor zone");
  app.add_flag("--no-blades", no_blades, "bladeless rotor zones for the actuator-disk model (default)");
  app.add_flag("--sliding-zones", sliding,
               "bladeless zones meshed apart behind sliding interfaces (default: one conformal mesh)");
  app.add_flag("--no-hub", no_hub, "blades end in flat roots at the cutout, no hub body");
  app.add_flag("--pitch-zones", pitch_zones, "each blade in its own pitch zone (with --blades; no hub)");
  app.add_option("--rotor", rotor, "mesh only this rotor, alone in a far field");
  app.add_option("--threads", threads, "Gmsh threads")->check(CLI::PositiveNumber);
  app.add_option("--cache-dir", cache_dir, "cache directory (default $FLIGHTSIM_MESH_CACHE or ~/.cache/flightsim/meshes)");
  app.add_flag("--no-cache", no_cache, "mesh even if cached (the result still replaces the cache entry)");
  app.add_flag("--verbose", verbose, "Gmsh's own log");
  app.add_option("--check", check_file, "check a .msh against the naming contract and exit");
  try {
    app.parse(argc, argv);
    if (pitch_zones && !blades) throw CLI::ValidationError("--pitch-zones needs --blades");
    if (blades && no_blades) throw CLI::ValidationError("--blades and --no-blades exclude each other");
    if (check_file.empty() && (aircraft_file.empty() || out.empty()))
      throw CLI::ValidationError("give AIRCRAFT.yaml and --out FILE.msh (or --check FILE.msh)");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (!check_file.empty()) return check(check_file);
    const flightsim::scenario::Aircraft aircraft = mg::load_aircraft_file(aircraft_file);
    const mg::RotorZoneOptions opt{.resolved = blades, .hub = !no_hub, .pitch_zones = pitch_zones};
    mg::MeshRequest req;
    if (rotor.empty()) {
      req = mg::aircraft_mesh_request(aircraft, mg::parse_preset(preset), opt);
    } else {
      const auto it = std::find_if(aircraft.rotors.begin(), aircraft.rotors.end(),
                                   [&](const auto& r) { return r.name == rotor; });
      if (it == aircraft.rotors.end()) {
        std::cerr << "no rotor '" << rotor << "' in " << aircraft_file << '\n';
        return 2;
      }
      req = mg::single_rotor_mesh_request(*it, mg::parse_preset(preset), opt);
    }
    // Actuator disks do not turn: one conformal mesh unless the sliding layout is asked for.
    if (!blades && !sliding) req = mg::conformal(req);
    req.threads = threads;
    mg::CacheOptions cache{.dir = cache_dir};
    if (no_cache) {
      const mg::MeshStats st = mg::generate_mesh(req, out, {.verbose = verbose});
      std::cout << "cells " << st.cells << "\nseconds " << st.seconds << "\nfile " << out << "\ncached no\n";
      return 0;
    }
    const mg::MeshResult res = mg::cached_mesh(req, cache, {.verbose = verbose});
    if (std::filesystem::absolute(out) != std::filesystem::absolute(res.file))
      std::filesystem::copy_file(res.file, out, std::filesystem::copy_options::overwrite_existing);
    std::cout << "cells " << res.stats.cells << "\nseconds " << res.stats.seconds << "\nfile " << out
              << "\ncached " << (res.from_cache ? "yes" : "no") << " (" << res.file.string() << ")\n";
    for (const auto& z : res.stats.zones) std::cout << "zone " << z.zone << ' ' << z.cells << '\n';
    return 0;
  } catch (const flightsim::scenario::ScenarioError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const mg::GeometryError& e) {
    std::cerr << "geometry: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}
