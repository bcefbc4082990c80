// SPDX-License-Identifier: MIT
// interface_bench (`flightsim bench interface`, DESIGN §6): the sliding interfaces' share of a
// flow-solver step on the SD-03 octorotor's coarse mesh with its 8 rotor zones (bladeless)
// turning at hover rpm behind sliding interfaces, one rank, 4 inner iterations per step as
// the flights run; both the eq. (4) ghosts and the conservative per-piece fluxes. --quick:
// one SD-03 rotor alone (and the resolved rotor below at test sizes). Then blade pitch (issue
// 20): one SD-03 rotor with resolved blades,
// fixed in its zone (hub, as meshed without pitch zones) and each blade in its pitch zone
// following a collective and cyclic law; `pitching_cost` is the second step's time over the
// first's, minus one (target at most 0.2). Progress on stderr, one JSON line last on stdout.
#include "mesh/gmsh_reader.hpp"
#include "mesh_naming/naming.hpp"
#include "motion/spinning_rotors.hpp"
#include "motion/turning_zones.hpp"
#include "time/flow_solver.hpp"

#include <meshgen/aircraft_file.hpp>
#include <meshgen/mesh_cache.hpp>
#include <meshgen/mesh_request.hpp>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace fs = flightsim::solver;
namespace mg = flightsim::meshgen;

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Result {
  double step_s = 0.0;
  fs::InterfaceTiming timing;
  std::size_t pieces = 0, faces = 0;
};

// Solver units with L = 1 m: c_inf = 1 is 340.29 m/s.
constexpr double c_inf_m_s = 340.29;

Result run(const fs::Mesh& mesh, const mg::MeshRequest& req, bool conservative, int steps) {
  std::vector<fs::InterfaceAxis> axes;
  for (const auto& z : req.rotors)
    axes.push_back({z.name, z.hub_m, z.axis});
  const fs::Primitive still{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4};
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{.cfl = 2.5, .max_inner = 4, .tolerance = 0.0},
                        fs::BoundaryData{still});
  solver.set_interfaces(axes, conservative);
  // Each zone turns at its rotor's hover rpm with its spin; 2 degrees per step.
  std::vector<fs::RotorTurn> turns;
  for (const auto& z : req.rotors)
    turns.push_back({z.name, z.hub_m, z.axis, z.spin, z.hover_rpm});
  const auto zones = fs::turning_zones(mesh, turns, 1.0 / c_inf_m_s);
  double omega_max = 0.0;
  for (const auto& z : zones) omega_max = std::max(omega_max, std::abs(z.omega));
  const double dt = (omega_max > 0.0 ? 2.0 * std::numbers::pi / 180.0 / omega_max : 0.01);
  auto poses = [&](double t) { return fs::zone_poses_at(mesh.zones.size(), zones, t); };
  solver.set_zone_poses(poses(0.0));
  solver.set_state([&](double, double, double) { return still; });
  (void)solver.advance_zones(dt, poses(dt));  // warm-up: first touch of every array
  const fs::InterfaceTiming before = solver.interfaces()->timing();
  const double t0 = now_s();
  for (int n = 2; n < 2 + steps; ++n) (void)solver.advance_zones(dt, poses(n * dt));
  Result r;
  r.step_s = (now_s() - t0) / steps;
  const fs::InterfaceTiming& after = solver.interfaces()->timing();
  r.timing = {(after.update_s - before.update_s) / steps, (after.ghosts_s - before.ghosts_s) / steps,
              (after.fluxes_s - before.fluxes_s) / steps, (after.closure_iterations - before.closure_iterations) / steps};
  r.pieces = solver.interfaces()->pieces();
  r.faces = solver.interfaces()->faces();
  return r;
}

// One resolved rotor turning 2 degrees per step (its blades pitching when it has pitch zones:
// collective 10 deg, cyclic 3 deg cos psi), eq. (4) ghosts.
Result run_resolved(const fs::Mesh& mesh, const mg::RotorZoneSpec& z, int steps) {
  const flightsim::Vec3 hub = z.hub_m, axis = z.axis;
  fs::RotorTurn turn{z.name, hub, axis, z.spin, z.hover_rpm};
  if (z.pitch) turn.pitch = fs::BladePitch{z.blade.blades, z.blade.collective_rad};
  fs::SpinningRotors rotors(mesh, std::span(&turn, 1));
  std::vector<fs::InterfaceAxis> axes{{z.name, hub, axis}};
  for (std::size_t k = 0; k < rotors.pitching_blades(0); ++k)
    axes.push_back({flightsim::mesh_naming::pitch_zone_name(z.name, static_cast<int>(k)), hub, rotors.pitch_axis(0, k)});
  const fs::Primitive still{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4};
  fs::FlowSolver solver(mesh, fs::SchemeParams{}, fs::DualTimeParams{.cfl = 2.5, .max_inner = 4, .tolerance = 0.0},
                        fs::BoundaryData{still});
  solver.set_interfaces(axes, false);
  constexpr double deg = std::numbers::pi / 180.0;
  const fs::SpinningRotors::PitchCommand law{10.0 * deg, 3.0 * deg, 0.0};
  rotors.set_pitch(std::span(&law, 1));
  const double omega = fs::rpm_to_rad_s(z.hover_rpm) / c_inf_m_s, dt = 2.0 * deg / omega;
  solver.set_zone_poses(rotors.poses({}));
  solver.set_state([&](double, double, double) { return still; });
  auto step = [&] {
    rotors.turn(std::vector<double>{omega}, dt);
    (void)solver.advance_zones(dt, rotors.poses({}));
  };
  step();  // warm-up
  const fs::InterfaceTiming before = solver.interfaces()->timing();
  const double t0 = now_s();
  for (int n = 0; n < steps; ++n) step();
  Result r;
  r.step_s = (now_s() - t0) / steps;
  const fs::InterfaceTiming& after = solver.interfaces()->timing();
  r.timing = {(after.update_s - before.update_s) / steps, (after.ghosts_s - before.ghosts_s) / steps,
              (after.fluxes_s - before.fluxes_s) / steps, 0};
  r.pieces = solver.interfaces()->pieces();
  r.faces = solver.interfaces()->faces();
  return r;
}

struct Resolved {
  unsigned cells = 0;
  Result result;
};

// --quick: at test sizes (blade 2.5 cm, interfaces 14 cm; some 20 k cells) instead of the preset's.
Resolved resolved_variant(const flightsim::scenario::RotorSpec& rotor, bool pitch_zones, int steps, bool quick) {
  mg::MeshRequest req = mg::single_rotor_mesh_request(rotor, mg::Preset::coarse, {.resolved = true, .pitch_zones = pitch_zones});
  if (quick) req.sizes.blade_m = 0.025, req.sizes.interface_m = 0.14, req.sizes.far_m = 0.8, req.sizes.far_field_radius_m = 3.0;
  std::fprintf(stderr, "interface bench: meshing (or reading from the cache) %s with resolved blades%s ...\n", req.name.c_str(),
               pitch_zones ? " in pitch zones" : "");
  const fs::Mesh mesh = fs::load_gmsh_mesh(mg::cached_mesh(req, {}).file);
  return {mesh.n_cells(), run_resolved(mesh, req.rotors.front(), steps)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Sliding-interface share of a flow-solver step (flightsim bench interface)"};
  bool quick = false;
  int steps = 3;
  app.add_flag("--quick", quick, "one SD-03 rotor alone instead of the octorotor");
  app.add_option("--steps", steps, "timed steps per variant")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    const auto aircraft = mg::load_aircraft_file(FLIGHTSIM_CONFIGS_DIR "/aircraft/sd03_octorotor.yaml");
    const mg::MeshRequest req = quick ? mg::single_rotor_mesh_request(aircraft.rotors.front(), mg::Preset::coarse, {.resolved = false})
                                      : mg::aircraft_mesh_request(aircraft, mg::Preset::coarse, {.resolved = false});
    std::fprintf(stderr, "interface bench: meshing (or reading from the cache) %s, sliding bladeless zones ...\n",
                 req.name.c_str());
    const mg::MeshResult mesh_file = mg::cached_mesh(req, {});
    const fs::Mesh mesh = fs::load_gmsh_mesh(mesh_file.file);
    std::fprintf(stderr, "interface bench: %u cells, %zu zones; timing %d steps per variant\n", mesh.n_cells(),
                 mesh.zones.size(), steps);
    const Result ghosts = run(mesh, req, false, steps);
    const Result pieces = run(mesh, req, true, steps);
    auto share = [](const Result& r) { return r.timing.total_s() / r.step_s; };
    const Resolved fixed = resolved_variant(aircraft.rotors.front(), false, steps, quick);
    const Resolved pitching = resolved_variant(aircraft.rotors.front(), true, steps, quick);
    std::printf(
        "{\"benchmark\": \"interface\", \"mesh\": \"%s\", \"cells\": %u, \"zones\": %zu, \"interfaces\": %zu, "
        "\"interface_faces\": %zu, \"overlap_pieces\": %zu, \"ranks\": 1, \"inner_iterations_per_step\": 4, "
        "\"step_s\": %.6g, \"interface_s\": %.6g, \"interface_share\": %.4f, \"update_s\": %.6g, \"ghosts_s\": %.6g, "
        "\"conservative_step_s\": %.6g, \"conservative_interface_s\": %.6g, \"conservative_interface_share\": %.4f, "
        "\"conservative_fluxes_s\": %.6g, \"conservative_closure_iterations_per_step\": %llu, \"target_share\": 0.15, "
        "\"resolved_cells\": %u, \"resolved_step_s\": %.6g, \"resolved_interface_s\": %.6g, "
        "\"pitching_cells\": %u, \"pitching_interface_faces\": %zu, \"pitching_step_s\": %.6g, \"pitching_interface_s\": %.6g, "
        "\"pitching_cost\": %.4f, \"pitching_cost_per_cell\": %.4f, \"target_pitching_cost\": 0.2}\n",
        req.name.c_str(), mesh.n_cells(), mesh.zones.size(), req.rotors.size(), ghosts.faces, ghosts.pieces,
        ghosts.step_s, ghosts.timing.total_s(), share(ghosts), ghosts.timing.update_s, ghosts.timing.ghosts_s,
        pieces.step_s, pieces.timing.total_s(), share(pieces), pieces.timing.fluxes_s,
        static_cast<unsigned long long>(pieces.timing.closure_iterations), fixed.cells, fixed.result.step_s,
        fixed.result.timing.total_s(), pitching.cells, pitching.result.faces, pitching.result.step_s,
        pitching.result.timing.total_s(), pitching.result.step_s / fixed.result.step_s - 1.0,
        (pitching.result.step_s / pitching.cells) / (fixed.result.step_s / fixed.cells) - 1.0);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "interface bench: %s\n", e.what());
    return 1;
  }
}
