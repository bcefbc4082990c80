// SPDX-License-Identifier: MIT
// A flight with resolved rotors through the launcher and the bus (issue 4): the Euler solver
// on 2 MPI ranks turns a rotor zone behind its sliding interface in substeps, its blades'
// loads go to dynamics_svc as one part named after the rotor, and the rotor's angle follows
// the commanded signed rpm. The rotor is alone (no body), 2 blades of 0.5 m in an 8.7 k-cell
// mesh that the test makes (3 s); held in all but the vertical, open loop at 600 rpm. A flight
// step (120 substeps, about 3 s) outlasts the bus timeout of 1 s: the solver's "computing" beats
// keep the other processes' waits open. (Slowing, stopping and reversing:
// motion/test_spinning_rotors.cpp.) Last, the same rotor as an actuator disk in a tilting
// nacelle: the disk tilts on the body's grid, and its thrust with it.
#include <gtest/gtest.h>

#include <meshgen/aircraft_file.hpp>
#include <meshgen/generate.hpp>
#include <meshgen/mesh_request.hpp>

#include <signal.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <thread>

#include "plot/csv_table.hpp"
#include "run_helpers.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
namespace mg = meshgen;
using namespace std::chrono_literals;

constexpr double dt = 0.01, mass = 2.0, g = 9.80665;
constexpr int steps = 6, substeps = 120;

// Resolved: each blade in its pitch zone (the scenario sets blade_pitch, which a multicopter
// would have off by default), so that the flights below carry pitch zones through the bus.
void write_rotor_mesh(const fs::path& aircraft, const fs::path& file, bool resolved = true) {
  const auto ac = mg::load_aircraft_file(aircraft);
  mg::MeshRequest req = mg::single_rotor_mesh_request(ac.rotors.front(), mg::Preset::coarse,
                                                      {.resolved = resolved, .pitch_zones = resolved});
  if (!resolved) req = mg::conformal(req);
  req.sizes.blade_m = 0.04, req.sizes.interface_m = 0.08, req.sizes.far_m = 1.5, req.sizes.growth = 0.4;
  req.sizes.far_field_radius_m = 5.0;
  (void)mg::generate_mesh(req, file);
}

std::string scenario_text(const fs::path& aircraft, const fs::path& mesh, int n_steps = steps, int n_substeps = substeps,
                          const std::string& open_loop = "{rpm: 600}", const std::string& rotor_model = "resolved") {
  return "name: resolved-flight\n"
         "aircraft: " + aircraft.string() + "\n"
         "time: {dt_s: 0.01, steps: " + std::to_string(n_steps) + "}\n"
         "solver:\n"
         "  model: euler\n  ranks: 2\n  rotor_model: " + rotor_model + "\n"
         "  euler: {mesh_file: " + mesh.string() + ", max_inner: 3, tolerance: 1e-2, output_every: 0}\n"
         "  resolved: {substeps: " + std::to_string(n_substeps) + ", blade_pitch: true}\n"
         "bus: {peer_timeout_s: 1, startup_timeout_s: 60}\n"
         "dynamics: {dofs: {x: fixed, y: free, z: fixed, roll: fixed, yaw: fixed, pitch: fixed}}\n"
         "control: {law: open_loop, open_loop: " + open_loop + "}\n"
         "output: {record: false, video: false}\n";
}

TEST(ResolvedFlight, RotorTurnsAtItsCommandedRpmAndItsLoadReachesDynamicsOnce) {
  const fs::path aircraft = fs::path(FLIGHTSIM_TEST_DIR) / "resolved_rotor_aircraft.yaml";
  const fs::path dir = testing::temp_folder("resolved-flight");
  write_rotor_mesh(aircraft, dir / "rotor.msh");
  const fs::path scenario = dir / "resolved_flight.yaml";
  std::ofstream(scenario) << scenario_text(aircraft, dir / "rotor.msh");
  const fs::path out = dir / "run";
  const auto launcher = testing::start_launcher(scenario, out, testing::unique_run_id("resolved-flight"));
  ASSERT_EQ(testing::wait_launcher(launcher, 600s), 0) << testing::read_file(launcher.output);

  const auto loads = plot::CsvTable::read(out / "rotor_loads.csv");
  const auto trajectory = plot::CsvTable::read(out / "trajectory.csv");
  ASSERT_EQ(loads.rows(), static_cast<std::size_t>(steps));
  ASSERT_EQ(trajectory.rows(), static_cast<std::size_t>(steps + 1));
  for (std::size_t n = 0; n < loads.rows(); ++n) {
    // The angle integrates the commanded rpm: 36 deg per flight step at 600 rpm.
    EXPECT_NEAR(loads.column("L_angle_deg")[n], 36.0 * n, 1e-9) << "step " << n;
    // dynamics_svc got the rotor's vertical force once: v(n+1) = v(n) + dt (F_y / m - g).
    const double fy = mass * ((trajectory.column("vy_m_s")[n + 1] - trajectory.column("vy_m_s")[n]) / dt + g);
    EXPECT_NEAR(fy, loads.column("L_fy_body_n")[n], 1e-9 * (1.0 + std::abs(fy))) << "step " << n;
    std::cout << "step " << n << ": angle " << loads.column("L_angle_deg")[n] << " deg, thrust "
              << loads.column("L_thrust_n")[n] << " N, torque " << loads.column("L_torque_nm")[n] << " N m\n";
  }
  // The blades push the air down: thrust along the axis, and a torque against the turn.
  EXPECT_GT(loads.column("L_thrust_n")[steps - 1], 0.0);
  EXPECT_GT(loads.column("L_torque_nm")[steps - 1], 0.0);
  const std::string log = testing::read_file(out / "logs" / "solver_rank_0.log");
  EXPECT_NE(log.find("120 solver substeps per flight step"), std::string::npos) << log;
}

// The test rotor in a nacelle pivoting 0.15 m below its hub (zone tree body -> tilt -> spin).
fs::path write_tilting_rotor_aircraft(const fs::path& dir) {
  fs::create_directories(dir);
  std::string text = testing::read_file(fs::path(FLIGHTSIM_TEST_DIR) / "resolved_rotor_aircraft.yaml");
  const std::string entry = "spin: 1}";
  if (text.find(entry) == std::string::npos) throw std::runtime_error("no '" + entry + "' in the test aircraft");
  text.replace(text.find(entry), entry.size(), "spin: 1, tilt: {pivot_m: [0.0, -0.15, 0.0]}}");
  const fs::path aircraft = dir / "tilting_rotor.yaml";
  std::ofstream(aircraft) << text;
  return aircraft;
}

// A flight of that rotor commanded open loop to `tilt_deg` of tilt: rotor_loads.csv gives the
// tilt (0 at step 0, before the first command) and the rotor's force leaning with its axis,
// (sin t, cos t, 0) in body axes, within `tolerance_deg` (the blades' or the disk's in-plane force).
void expect_force_leans_with_the_nacelle(const std::string& name, const std::string& rotor_model, int n_steps,
                                         int substeps, double tilt_deg, double tolerance_deg) {
  const bool resolved = rotor_model == "resolved";
  const fs::path dir = testing::temp_folder(name);
  const fs::path aircraft = write_tilting_rotor_aircraft(dir);
  write_rotor_mesh(aircraft, dir / "rotor.msh", resolved);
  const fs::path scenario = dir / (name + ".yaml");
  std::ofstream(scenario) << scenario_text(aircraft, dir / "rotor.msh", n_steps, substeps,
                                           "{rpm: 600, tilt_deg: " + std::to_string(tilt_deg) + "}", rotor_model);
  const fs::path out = dir / "run";
  const auto launcher = testing::start_launcher(scenario, out, testing::unique_run_id(name));
  ASSERT_EQ(testing::wait_launcher(launcher, 600s), 0) << testing::read_file(launcher.output);

  const auto loads = plot::CsvTable::read(out / "rotor_loads.csv");
  ASSERT_EQ(loads.rows(), static_cast<std::size_t>(n_steps));
  for (std::size_t n = 0; n < loads.rows(); ++n) {
    const double tilt = n == 0 ? 0.0 : tilt_deg;
    EXPECT_NEAR(loads.column("L_tilt_deg")[n], tilt, 1e-12) << "step " << n;
    if (n == 0 && resolved) continue;  // no substep turned yet: no blade load
    const double fx = loads.column("L_fx_body_n")[n], fy = loads.column("L_fy_body_n")[n];
    const double lean = std::atan2(fx, fy) * 180.0 / M_PI;
    std::cout << "step " << n << ": tilt " << tilt << " deg, thrust " << loads.column("L_thrust_n")[n]
              << " N, body force (" << fx << ", " << fy << ") N, leaning " << lean << " deg\n";
    EXPECT_GT(loads.column("L_thrust_n")[n], 0.0);
    EXPECT_NEAR(lean, tilt, tolerance_deg) << "step " << n;
  }
}

// The resolved rotor in that nacelle, commanded to 30 degrees: the nacelle starts there and
// carries the rotor's zone and thrust.
TEST(ResolvedFlight, ATiltedNacelleCarriesTheRotorAndItsThrust) {
  expect_force_leans_with_the_nacelle("resolved-tilt", "resolved", 3, 60, 30.0, 5.0);
}

// The same nacelle holding an actuator disk, commanded to 60 degrees: the disk tilts on the
// body's grid (a conformal mesh, refined where the disk is at zero tilt).
TEST(ResolvedFlight, AnActuatorDiskTiltsWithItsNacelle) {
  expect_force_leans_with_the_nacelle("disk-tilt", "actuator_disk", 8, 1, 60.0, 0.5);
}

// Long runs survive on the Euler solver too (issue 22; the fixture's kill tests: test_restarts.cpp):
// an actuator-disk flight with a checkpoint every 5 steps, under --restarts 3, loses dynamics_svc
// (it rejoins the running run) and then a solver rank (the whole run restarts from its newest
// checkpoint), and ends with the uninterrupted flight's trajectory.csv and rotor_loads.csv byte
// for byte. Then a mesh file changed since the checkpoints were written is refused by `resume`
// (exit 2, nothing changed).
TEST(EulerRestarts, ARejoinAndARestartGiveTheUninterruptedFlightAndAChangedMeshIsRefused) {
  constexpr int n_steps = 30;
  const fs::path aircraft = fs::path(FLIGHTSIM_TEST_DIR) / "resolved_rotor_aircraft.yaml";
  const fs::path dir = testing::temp_folder("euler-restarts");
  write_rotor_mesh(aircraft, dir / "rotor.msh", false);
  std::string text = scenario_text(aircraft, dir / "rotor.msh", n_steps, 1, "{rpm: 600}", "actuator_disk");
  // A rejoin takes a second or two: longer than the 1 s the other flights here wait for a peer.
  text.replace(text.find("peer_timeout_s: 1,"), 18, "peer_timeout_s: 10,");
  text += "run: {checkpoint_every_s: 0.05}\n";
  const fs::path scenario = dir / "euler_restarts.yaml";
  std::ofstream(scenario) << text;

  const fs::path whole = dir / "whole";
  const auto first = testing::start_launcher(scenario, whole, testing::unique_run_id("euler-whole"));
  ASSERT_EQ(testing::wait_launcher(first, 600s), 0) << testing::read_file(first.output);

  const fs::path out = dir / "killed";
  const std::string run_id = testing::unique_run_id("euler-killed");
  // A third restart for a rejoin that does not bring the run back (test_restarts.cpp says when).
  const auto run = testing::start_launcher(scenario, out, run_id, {"--restarts", "3"});
  for (const auto& [program, rows] : {std::pair<std::string, std::size_t>{"dynamics_svc", 10}, {"solver_ranks", 20}}) {
    const auto deadline = std::chrono::steady_clock::now() + 300s;
    while (testing::line_count(out / "trajectory.csv") < rows && testing::launcher_running(run) &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(5ms);
    const pid_t victim = testing::find_run_process(run_id, program);
    ASSERT_NE(victim, 0) << "no " << program << "\n" << testing::read_file(run.output);
    ASSERT_EQ(kill(victim, SIGKILL), 0);
  }
  ASSERT_EQ(testing::wait_launcher(run, 600s), 0) << testing::read_file(run.output);
  const std::string said = testing::read_file(run.output);
  EXPECT_NE(said.find("restart 1: dynamics_svc rejoined at step"), std::string::npos) << said;
  EXPECT_NE(said.find("restart 2 from step"), std::string::npos) << said;
  for (const char* file : {"trajectory.csv", "rotor_loads.csv"}) {
    EXPECT_EQ(testing::line_count(out / file), testing::line_count(whole / file)) << file;
    EXPECT_TRUE(testing::read_file(out / file) == testing::read_file(whole / file)) << file << " differs\n" << said;
  }

  std::ofstream(out / "checkpoints" / "mesh.fnv1a") << "0123456789abcdef " << (dir / "rotor.msh").string() << "\n";
  const std::string before = testing::read_file(out / "trajectory.csv");
  const std::string resumed =
      testing::command_output(std::string(FLIGHTSIM_BIN_DIR) + "/flightsim resume " + out.string() + " --quiet 2>&1");
  EXPECT_NE(resumed.find("is not the one the checkpoints were written on"), std::string::npos) << resumed;
  EXPECT_NE(resumed.find("exit 2"), std::string::npos) << resumed;
  EXPECT_TRUE(testing::read_file(out / "trajectory.csv") == before);
}

}  // namespace
}  // namespace flightsim
