// SPDX-License-Identifier: MIT
// The flight driver (issue 20): the step protocol's order of calls over a recording port and
// model, a failed step, the captive run's last loads; the flow's loads as named parts.
#include "flight/captive_port.hpp"
#include "flight/flight_driver.hpp"
#include "flight/part_loads.hpp"
#include "flight/rotor_commands.hpp"
#include "mesh/gmsh_reader.hpp"
#include "support/test_meshes.hpp"
#include "time/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace fs = flightsim::solver;

namespace {

using Log = std::vector<std::string>;

class RecordingPort final : public fs::StepPort {
 public:
  explicit RecordingPort(Log& log, std::int64_t stop_at = -1) : log_(log), stop_at_(stop_at) {}
  fs::BodyState wait_state(std::int64_t n) override {
    log_.push_back("state " + std::to_string(n));
    return {.step = n, .time_s = 0.5 * static_cast<double>(n)};
  }
  std::vector<fs::RotorCommand> wait_commands(std::int64_t n) override {
    log_.push_back("commands " + std::to_string(n));
    return {{.rpm = 100.0 * static_cast<double>(n)}};
  }
  void publish_loads(std::int64_t n, double, std::span<const fs::PartLoad> parts) override {
    log_.push_back("publish " + std::to_string(n) + " " + parts.front().part);
  }
  void beat(std::string_view state, std::int64_t n, std::string_view detail) override {
    if (state == "computing") return;
    std::string line = "beat ";
    line.append(state).append(" ").append(std::to_string(n));
    if (!detail.empty()) line.append(" ").append(detail);
    log_.push_back(line);
  }
  bool stop_at(std::int64_t n) override { return n == stop_at_; }
  void finish() override { log_.push_back("port finish"); }

 private:
  Log& log_;
  std::int64_t stop_at_;
};

class RecordingModel final : public fs::FlightModel {
 public:
  RecordingModel(Log& log, std::int64_t fail_at = -1) : log_(log), fail_at_(fail_at) {}
  void start(const fs::BodyState& s) override { log_.push_back("start " + std::to_string(s.step)); }
  void resume(const fs::BodyState& s) override { log_.push_back("resume " + std::to_string(s.step)); }
  std::vector<fs::PartLoad> loads(const fs::BodyState& s) override {
    log_.push_back("loads " + std::to_string(s.step));
    std::string part = "p";
    part += std::to_string(s.step);
    return {{.part = part}};
  }
  void observe(const fs::BodyState& s) override { log_.push_back("observe " + std::to_string(s.step)); }
  void command(const fs::BodyState& s, std::span<const fs::RotorCommand> c) override {
    log_.push_back("command " + std::to_string(s.step) + " rpm " + std::to_string(static_cast<int>(c.front().rpm)));
  }
  fs::StepReport advance(const fs::BodyState& now, const fs::BodyState& next, const fs::StepProgress& progress) override {
    log_.push_back("advance " + std::to_string(now.step) + "->" + std::to_string(next.step));
    if (progress) progress(1, 1);
    if (next.step == fail_at_) throw fs::StepFailure("negative pressure in cell 7");
    return {};
  }
  void stepped(const fs::BodyState& s) override { log_.push_back("stepped " + std::to_string(s.step)); }
  void checkpoint(const fs::BodyState& s) override { log_.push_back("checkpoint " + std::to_string(s.step)); }
  void finish(double) override { log_.push_back("model finish"); }

 private:
  Log& log_;
  std::int64_t fail_at_;
};

}  // namespace

TEST(FlightDriver, EachStepPublishesTheLoadsOfItsStateThenWaitsItsCommandAndTheNextState) {
  Log log;
  RecordingPort port(log);
  RecordingModel model(log);
  ASSERT_EQ(fs::fly(port, model, {.steps = 2}), 0);
  const Log expected = {"beat waiting -1 for state of step 0", "state 0", "start 0",
                        "beat running 0", "loads 0", "publish 0 p0", "observe 0", "commands 0", "command 0 rpm 0",
                        "state 1", "advance 0->1", "stepped 1",
                        "beat running 1", "loads 1", "publish 1 p1", "observe 1", "commands 1", "command 1 rpm 100",
                        "state 2", "advance 1->2", "stepped 2",
                        "beat done 2", "port finish", "model finish"};
  EXPECT_EQ(log, expected);
}

TEST(FlightDriver, AResumedFlightWaitsTheStateOfItsCheckpointAndGoesOnFromThere) {
  Log log;
  RecordingPort port(log);
  RecordingModel model(log);
  ASSERT_EQ(fs::fly(port, model, {.steps = 3, .resume_at = 2}), 0);
  const Log expected = {"beat waiting -1 for state of step 2", "state 2", "resume 2",
                        "beat running 2", "loads 2", "publish 2 p2", "observe 2", "commands 2", "command 2 rpm 200",
                        "state 3", "advance 2->3", "stepped 3",
                        "beat done 3", "port finish", "model finish"};
  EXPECT_EQ(log, expected);
}

TEST(FlightDriver, CheckpointsComeOnTheirStepsButNotAtTheEnd) {
  Log log;
  RecordingPort port(log);
  RecordingModel model(log);
  ASSERT_EQ(fs::fly(port, model, {.steps = 6, .checkpoint_every = 2}), 0);
  Log checkpoints;
  for (const auto& line : log)
    if (line.starts_with("checkpoint")) checkpoints.push_back(line);
  EXPECT_EQ(checkpoints, (Log{"checkpoint 2", "checkpoint 4"}));
  EXPECT_EQ(log[log.size() - 3], "beat done 6");
}

TEST(FlightDriver, AStopOnThePortCheckpointsThatStepAndEndsWithoutItsLoads) {
  Log log;
  RecordingPort port(log, 3);
  RecordingModel model(log);
  ASSERT_EQ(fs::fly(port, model, {.steps = 10, .checkpoint_every = 5}), 0);
  const Log tail(log.end() - 5, log.end());
  EXPECT_EQ(tail, (Log{"advance 2->3", "stepped 3", "checkpoint 3", "beat stopped 3", "port finish"}));
}

TEST(FlightDriver, AFailedStepIsReportedOnThePortAndExitsThree) {
  Log log;
  RecordingPort port(log);
  RecordingModel model(log, 2);
  EXPECT_EQ(fs::fly(port, model, {.steps = 5}), 3);
  ASSERT_GE(log.size(), 2u);
  EXPECT_EQ(log.back(), "beat failed 1 negative pressure in cell 7");
  EXPECT_EQ(log[log.size() - 2], "advance 1->2");
}

TEST(FlightDriver, ACaptiveRunAlsoGetsTheLoadsOfItsLastState) {
  Log log;
  std::vector<std::int64_t> published;
  fs::CaptivePort port(0.25, {{.rpm = 3000.0}}, [&](std::int64_t n, double t, std::span<const fs::PartLoad>) {
    published.push_back(n);
    EXPECT_DOUBLE_EQ(t, 0.25 * static_cast<double>(n));
  });
  RecordingModel model(log);
  ASSERT_EQ(fs::fly(port, model, {.steps = 3, .loads_after_last_step = true}), 0);
  EXPECT_EQ(published, (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(log[3], "command 0 rpm 3000");
}

TEST(RotorCommands, RpmBecomesSolverRadiansPerTimeUnitOnce) {
  const fs::ReferenceScales scales{.length_m = 2.0};
  const std::vector<fs::RotorCommand> si = {{.rpm = 600.0, .collective_rad = 0.2, .tilt_rad = -0.5, .stopped = true}};
  const std::vector<fs::DiskCommand> c = fs::disk_commands(si, scales);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].omega, 20.0 * M_PI * scales.time_s(), 1e-15);  // 600 rpm = 20 pi rad/s
  EXPECT_EQ(c[0].collective, 0.2);
  EXPECT_EQ(c[0].tilt, -0.5);
  EXPECT_TRUE(c[0].stopped);
}

TEST(PartLoads, ARotorsWallsAreInItsPartAndItsInertialLoadIsTurnedByTheAttitude) {
  fs::Mesh mesh;
  mesh.patches = {{"wall_body", fs::BoundaryKind::wall, 0, 0}, {"farfield", fs::BoundaryKind::farfield, 0, 0},
                  {"wall_FLU_blade1", fs::BoundaryKind::wall, 0, 0}};
  std::vector<fs::PatchForce> walls(3);
  walls[0].force_body = {1.0, 0.0, 0.0};
  walls[0].force_inertial = {0.0, 1.0, 0.0};
  const std::vector<int> patch_rotor = {-1, -1, 0};
  const std::vector<std::string> names = {"FLU"};
  std::vector<fs::RotorLoad> rotors(1);
  rotors[0].force_body = {0.0, 0.0, 2.0};
  const double s = std::sqrt(0.5);
  const fs::RigidPose pose{{}, {s, s, 0.0, 0.0}};  // 90 degrees about x: body z is inertial -y
  const fs::ReferenceScales scales{.length_m = 1.0};
  const auto parts = fs::part_loads(mesh, walls, patch_rotor, names, rotors, pose, scales);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].part, "wall_body");
  EXPECT_DOUBLE_EQ(parts[0].force_body_n.x, scales.force_n());
  EXPECT_DOUBLE_EQ(parts[0].force_inertial_n.y, scales.force_n());
  EXPECT_EQ(parts[1].part, "FLU");
  EXPECT_NEAR(parts[1].force_inertial_n.y, -2.0 * scales.force_n(), 1e-9 * scales.force_n());
  EXPECT_NEAR(parts[1].force_inertial_n.z, 0.0, 1e-9 * scales.force_n());
}

// A spheroid's wall in two groups (each an open surface): in still air each half's gauge load
// vanishes to round-off, though the pressure's own over a half is p_inf times its projected
// area (pi a b); in a stream the halves' gauge loads still add up to the closed wall's load.
TEST(PartLoads, EachAirframePartCarriesItsGaugePressureOnly) {
  constexpr double a = 1.0, b = 0.5;
  fs::testing::TempMesh file("spheroid_halves");
  fs::testing::write_spheroid_in_sphere(file.path(), a, b, 8.0, 0.2, 0.4, 2.0, true);
  const fs::Mesh mesh = fs::load_gmsh_mesh(file.path());
  std::vector<std::size_t> halves;
  for (std::size_t k = 0; k < mesh.patches.size(); ++k)
    if (mesh.patches[k].name.rfind("wall_body_", 0) == 0) halves.push_back(k);
  ASSERT_EQ(halves.size(), 2u);
  const fs::ReferenceScales scales{.length_m = 1.0};
  fs::SchemeParams scheme;
  scheme.reconstruction = fs::Reconstruction::first_order;
  fs::DualTimeParams time{.inner = fs::InnerScheme::lusgs, .cfl = 1000.0, .max_inner = 20, .tolerance = 1e-30};
  const double s = std::sqrt(0.5);
  const fs::RigidPose pose{{0.3, -0.2, 0.1}, {s, 0.0, s, 0.0}};  // moved and yawed 90°: body axes matter
  for (const double mach : {0.0, 0.3}) {
    SCOPED_TRACE(mach);
    const fs::Primitive inf{1.0, mach, 0.0, 0.0, 1.0 / scheme.roe.gamma};
    fs::FlowSolver solver(mesh, scheme, time, {inf});
    solver.set_pose(pose);
    solver.set_state([&](double, double, double) { return inf; });
    if (mach > 0.0) (void)solver.advance(1e6, {});
    const auto walls = solver.wall_forces(pose.translation);
    const std::vector<double> gauge = fs::gauge_patch_loads(mesh, solver.geometry(), walls, halves, pose, scales);
    ASSERT_EQ(gauge.size(), 12u);
    const double p_area = scales.force_n() * scales.p_inf() * std::numbers::pi * a * b;  // p_inf over a half's projection
    // In still air the raw pressure force on the top half (body y up) is -p_inf pi a b along
    // body y (the faceted rim's polygon a little less).
    const double top_sign = mesh.patches[halves[0]].name == "wall_body_top" ? -1.0 : 1.0;
    if (mach == 0.0) {
      EXPECT_NEAR(walls[halves[0]].force_body.y * scales.force_n() / p_area, top_sign, 0.02);
    }
    for (int c = 0; c < 6; ++c) {
      const double closed = c < 3 ? (walls[halves[0]].force_body[c] + walls[halves[1]].force_body[c]) * scales.force_n()
                                  : (walls[halves[0]].moment_body[c - 3] + walls[halves[1]].moment_body[c - 3]) * scales.moment_nm();
      EXPECT_NEAR(gauge[c] + gauge[6 + c], closed, 1e-12 * p_area) << "component " << c;
      if (mach == 0.0) {
        EXPECT_NEAR(gauge[c], 0.0, 1e-12 * p_area) << "component " << c;
      }
    }
  }
}
