// SPDX-License-Identifier: MIT
// The FLU stop flown on the real solver (issue 6): Euler + actuator disks, coarse mesh, 2 MPI
// ranks, dynamics_svc and control_svc through the launcher. Captive spin-up and trim 2.5 s,
// hover 1.5 s, then FLU stops for 1 s. In computed air the attitude after the stop is held
// within |pitch| < 10°, |roll| < 20° (measured: 4.3° and 9.6° in the first second; the study
// shows about 4° of pitch), and the aircraft stays within 1 m of its 0.5 m hover (measured
// down to -0.06 m: released after a fixed 2.5 s, before the wake and the trim have settled).
// Long: meshes the octorotor (cached) and flies 250 steps, about 2 to 4 min.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "plot/csv_table.hpp"
#include "run_helpers.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(RotorStopEuler, AttitudeHeldAfterTheFluStopInComputedAir) {
  const fs::path scenario_file = fs::path(FLIGHTSIM_TEST_DIR) / "rotor_stop_euler.yaml";
  const fs::path out = testing::temp_folder("rotor-stop-euler");
  const auto launcher = testing::start_launcher(scenario_file, out, testing::unique_run_id("rotor-stop-euler"));
  ASSERT_EQ(testing::wait_launcher(launcher, 900s), 0) << testing::read_file(launcher.output);
  const auto control = plot::CsvTable::read(out / "control.csv");
  const auto trajectory = plot::CsvTable::read(out / "trajectory.csv");
  ASSERT_EQ(trajectory.rows(), 251u);
  const std::size_t release = 125, stop = 200;  // 2.5 s and 4.0 s at 20 ms
  for (std::size_t n = 0; n <= release; ++n) ASSERT_EQ(trajectory.column("y_m")[n], 0.5) << n;  // captive
  EXPECT_GT(control.column("FLU.rpm")[stop - 1], 1500.0);
  EXPECT_EQ(control.column("FLU.rpm")[stop], 0.0);
  double max_pitch = 0.0, max_roll = 0.0, min_y = 1e9, hover_roll = 0.0;
  for (std::size_t n = release; n < stop; ++n) hover_roll = std::max(hover_roll, std::abs(trajectory.column("roll_deg")[n]));
  for (std::size_t n = stop; n < trajectory.rows(); ++n) {
    max_pitch = std::max(max_pitch, std::abs(trajectory.column("pitch_deg")[n]));
    max_roll = std::max(max_roll, std::abs(trajectory.column("roll_deg")[n]));
    min_y = std::min(min_y, trajectory.column("y_m")[n]);
  }
  std::cout << "computed air: max |roll| in hover " << hover_roll << " deg; after the FLU stop max |pitch| " << max_pitch
            << " deg, max |roll| " << max_roll << " deg, min altitude " << min_y << " m\n";
  EXPECT_LT(hover_roll, 2.0);
  EXPECT_GT(max_pitch, 1.0);  // the stop is felt
  EXPECT_LT(max_pitch, 10.0);
  EXPECT_LT(max_roll, 20.0);
  EXPECT_GT(min_y, -0.5);
}

}  // namespace
}  // namespace flightsim
