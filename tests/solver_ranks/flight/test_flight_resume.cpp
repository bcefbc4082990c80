// SPDX-License-Identifier: MIT
// A flight on the Euler solver goes on from its checkpoint bit for bit (issue 22), at 1 and 2
// ranks: one small rotor (tests/integration/resolved_rotor_aircraft.yaml, its mesh made here,
// about 9 k cells) flies 7 steps through a scripted port (the body climbing and yawing, the
// rpm and collective changing every step), checkpointing every 3; a second flight made afresh
// resumes at step 3 (the one of step 6 removed). Its loads of steps 3-6 equal the straight flight's to the bit, and so does
// rotor_loads.csv byte for byte. Resolved blades (pitching) and actuator disks alike. A
// flipped bit in a checkpoint is refused by its checksum, naming the file.
#include "flight/flight_driver.hpp"
#include "flight/flow_flight_setup.hpp"
#include "io/checkpoint.hpp"
#include "mesh/gmsh_reader.hpp"
#include "support/mpi_test_mesh.hpp"

#include <meshgen/aircraft_file.hpp>
#include <meshgen/generate.hpp>
#include <meshgen/mesh_request.hpp>
#include <scenario/load_scenario.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fs = flightsim::solver;
namespace ft = flightsim::solver::testing;
namespace mg = flightsim::meshgen;
namespace stdfs = std::filesystem;

namespace {

constexpr int steps = 7, every = 3;
constexpr double dt = 0.01;

// States of a body climbing at a growing rate and yawing slowly; commands that change every step.
class ScriptedPort final : public fs::StepPort {
 public:
  fs::BodyState wait_state(std::int64_t n) override {
    const double t = dt * static_cast<double>(n), yaw = 0.2 * t;
    return {.step = n, .time_s = t, .position_m = {0.0, 0.5 * t * t, 0.0},
            .attitude = {std::cos(0.5 * yaw), 0.0, std::sin(0.5 * yaw), 0.0}, .velocity_m_s = {0.0, t, 0.0},
            .rates_rad_s = {0.0, 0.2, 0.0}};
  }
  std::vector<fs::RotorCommand> wait_commands(std::int64_t n) override {
    return {{.rpm = 600.0 + 25.0 * static_cast<double>(n), .collective_rad = 0.17 + 0.01 * static_cast<double>(n),
             .cyclic_lateral_rad = 0.02, .cyclic_longitudinal_rad = -0.01}};
  }
  void publish_loads(std::int64_t n, double, std::span<const fs::PartLoad> parts) override {
    for (const fs::PartLoad& p : parts)
      loads[n].insert(loads[n].end(), {p.force_body_n.x, p.force_body_n.y, p.force_body_n.z, p.moment_body_nm.x,
                                       p.moment_body_nm.y, p.moment_body_nm.z});
  }
  void beat(std::string_view, std::int64_t, std::string_view) override {}
  std::map<std::int64_t, std::vector<double>> loads;
};

std::string read(const stdfs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Case {
  const char* rotor_model;
  bool resolved_mesh;
};

class FlightResume : public ::testing::TestWithParam<Case> {};

flightsim::scenario::Scenario scenario_for(const Case& c, const stdfs::path& dir) {
  const stdfs::path aircraft = stdfs::path(FLIGHTSIM_TEST_DIR) / "resolved_rotor_aircraft.yaml";
  const stdfs::path mesh = dir / "rotor.msh";
  if (ft::world_rank() == 0) {
    const auto ac = mg::load_aircraft_file(aircraft);
    mg::MeshRequest req = mg::single_rotor_mesh_request(ac.rotors.front(), mg::Preset::coarse,
                                                        {.resolved = c.resolved_mesh, .pitch_zones = c.resolved_mesh});
    if (!c.resolved_mesh) req = mg::conformal(req);
    req.sizes.blade_m = 0.04, req.sizes.interface_m = 0.08, req.sizes.far_m = 1.5, req.sizes.growth = 0.4;
    req.sizes.far_field_radius_m = 5.0;
    (void)mg::generate_mesh(req, mesh);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const stdfs::path file = dir / "s.yaml";
  if (ft::world_rank() == 0)
    std::ofstream(file) << "name: resume\naircraft: " << aircraft.string() << "\ntime: {dt_s: 0.01, steps: " << steps << "}\n"
                        << "solver:\n  model: euler\n  ranks: 1\n  rotor_model: " << c.rotor_model << "\n"
                        << "  euler: {mesh_file: " << mesh.string() << ", max_inner: 3, tolerance: 1e-2}\n"
                        << "  resolved: {substeps: 4, blade_pitch: true}\n"
                        << "control: {law: open_loop, open_loop: {rpm: 600}}\n"
                        << "output: {record: false, video: false}\n"
                        << "run: {checkpoint_every_s: " << every * 0.01 << "}\n";
  MPI_Barrier(MPI_COMM_WORLD);
  return flightsim::scenario::load_scenario(file);
}

// The loads the port got, steps [from, steps).
std::map<std::int64_t, std::vector<double>> fly(const flightsim::scenario::Scenario& s, const stdfs::path& out,
                                                std::int64_t resume_at = -1) {
  if (ft::world_rank() == 0) stdfs::create_directories(out);
  MPI_Barrier(MPI_COMM_WORLD);
  fs::FlowRun run(fs::load_gmsh_mesh(s.solver.euler.mesh_file), MPI_COMM_WORLD, fs::scheme_of(s.solver.euler),
                  s.solver.euler.dual_time, fs::BoundaryData{{1.0, 0.0, 0.0, 0.0, 1.0 / 1.4}}, {});
  fs::FlowFlight flight(run, fs::flow_flight_setup(s, out, {}));
  ScriptedPort port;
  EXPECT_EQ(fs::fly(port, flight,
                    {.steps = steps, .resume_at = resume_at,
                     .checkpoint_every = flightsim::scenario::checkpoint_every_steps(s.run, s.time)}),
            0);
  return port.loads;
}

}  // namespace

TEST_P(FlightResume, GoesOnFromItsCheckpointBitForBit) {
  const ft::SharedDir shared(std::string("flight_resume_") + GetParam().rotor_model);
  const stdfs::path& dir = shared.path;
  if (ft::world_rank() == 0) stdfs::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto s = scenario_for(GetParam(), dir);
  const auto straight = fly(s, dir / "straight");
  const auto first = fly(s, dir / "resumed");  // the run that will "crash" after step 6's checkpoint is gone
  ASSERT_EQ(first, straight);
  // Resume from step 3: drop the later checkpoint, as if the run had died before writing it.
  MPI_Barrier(MPI_COMM_WORLD);
  if (ft::world_rank() == 0) stdfs::remove_all(fs::checkpoint_step_dir(dir / "resumed" / "checkpoints", 6));
  MPI_Barrier(MPI_COMM_WORLD);
  const auto resumed = fly(s, dir / "resumed", every);
  ASSERT_EQ(resumed.size(), static_cast<std::size_t>(steps - every));
  for (std::int64_t n = every; n < steps; ++n) {
    ASSERT_EQ(resumed.at(n).size(), straight.at(n).size());
    EXPECT_EQ(std::memcmp(resumed.at(n).data(), straight.at(n).data(), 8 * straight.at(n).size()), 0) << "step " << n;
  }
  if (ft::world_rank() == 0) {
    const std::string a = read(dir / "straight" / "rotor_loads.csv"), b = read(dir / "resumed" / "rotor_loads.csv");
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
    // The last two checkpoints are kept.
    EXPECT_TRUE(stdfs::exists(fs::checkpoint_step_dir(dir / "straight" / "checkpoints", 3)));
    EXPECT_TRUE(stdfs::exists(fs::checkpoint_step_dir(dir / "straight" / "checkpoints", 6)));
  }
  // A flipped bit is refused by the checksum, naming the file.
  MPI_Barrier(MPI_COMM_WORLD);
  const stdfs::path ckpt = fs::checkpoint_file(fs::checkpoint_step_dir(dir / "straight" / "checkpoints", 3), 0);
  if (ft::world_rank() == 0) {
    std::fstream f(ckpt, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    char c = 0;
    f.read(&c, 1);
    f.seekp(200);
    c = static_cast<char>(c ^ 0x10);
    f.write(&c, 1);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  try {
    (void)fly(s, dir / "straight", every);
    ADD_FAILURE() << "a damaged checkpoint was read";
  } catch (const fs::CheckpointError& e) {
    if (ft::world_rank() == 0) {
      EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(ckpt.string()), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RotorModels, FlightResume,
                         ::testing::Values(Case{"resolved", true}, Case{"actuator_disk", false}),
                         [](const auto& info) { return std::string(info.param.rotor_model); });
