// SPDX-License-Identifier: MIT
// The launcher's meshing step: which scenarios need a mesh, the mesh_preset -> mesh_file
// rewrite through meshgen's cache, and the errors that stop a run before anything starts.
#include "prepare_mesh.hpp"

#include <meshgen/aircraft_file.hpp>
#include <scenario/to_resolved_yaml.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace fl = flightsim::launcher;
namespace sc = flightsim::scenario;

namespace {

// The SD-03-like octorotor with its front left pair only (FLU over FLL): two disks, the cabin
// and one arm, about 6 s of meshing. (FLU alone, one arm without its coaxial pair, never
// leaves Gmsh 4.8's surface mesher: the launcher's time limit is for that.)
sc::Scenario front_pair_euler_scenario() {
  sc::Scenario s;
  s.aircraft = flightsim::meshgen::load_aircraft_file(FLIGHTSIM_CONFIGS_DIR "/aircraft/sd03_octorotor.yaml");
  s.aircraft.rotors.resize(2);
  s.solver.model = sc::SolverModel::euler;
  s.solver.rotor_model = sc::RotorModel::actuator_disk;
  s.solver.euler.mesh_preset = "coarse";
  return s;
}

class PrepareMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = std::filesystem::temp_directory_path() / ("launcher_mesh_cache_" + std::to_string(::getpid()));
    std::filesystem::remove_all(cache_);
  }
  void TearDown() override { std::filesystem::remove_all(cache_); }
  std::filesystem::path cache_;
};

}  // namespace

TEST_F(PrepareMesh, OnlyEulerWithoutAMeshFileNeedsMeshing) {
  sc::Scenario fixture;
  EXPECT_FALSE(fl::prepare_mesh(fixture, {.cache_dir = cache_}).has_value());
  EXPECT_FALSE(std::filesystem::exists(cache_));  // nothing meshed
}

// A user's mesh_file is checked, not meshed: missing, or not a Gmsh .msh (Gmsh would run
// any other text as a script), it is refused naming the key and the file.
TEST_F(PrepareMesh, AMeshFileThatIsMissingOrNoGmshMeshIsRefusedNamingIt) {
  sc::Scenario given = front_pair_euler_scenario();
  given.solver.euler.mesh_preset.clear();
  auto refusal = [&](const std::filesystem::path& file) -> std::string {
    given.solver.euler.mesh_file = file;
    try {
      (void)fl::prepare_mesh(given, {.cache_dir = cache_});
    } catch (const fl::MeshPreparationError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(refusal("/somewhere/own.msh"),
            "solver.euler.mesh_file /somewhere/own.msh: expected a readable Gmsh mesh, found No such file or directory");
  const auto text = std::filesystem::temp_directory_path() / ("flightsim_not_a_mesh_" + std::to_string(::getpid()));
  std::ofstream(text) << "Point(1) = {0, 0, 0};\n";
  EXPECT_EQ(refusal(text), "solver.euler.mesh_file " + text.string() +
                               ": expected a Gmsh .msh file (first line $MeshFormat), found 'Point(1) = {0, 0, 0};'");
  std::filesystem::remove(text);
  EXPECT_EQ(given.solver.euler.mesh_file, text);  // the scenario untouched
  EXPECT_FALSE(std::filesystem::exists(cache_));
}

TEST_F(PrepareMesh, EulerWithNeitherKeyIsAnErrorNamingBoth) {
  sc::Scenario s = front_pair_euler_scenario();
  s.solver.euler.mesh_preset.clear();
  try {
    (void)fl::prepare_mesh(s, {.cache_dir = cache_});
    FAIL() << "no error";
  } catch (const fl::MeshPreparationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mesh_file"), std::string::npos) << what;
    EXPECT_NE(what.find("mesh_preset"), std::string::npos) << what;
  }
}

TEST_F(PrepareMesh, MeshingErrorNamesTheAircraftFile) {
  sc::Scenario s = front_pair_euler_scenario();
  s.aircraft.rotors.clear();  // meshgen refuses an aircraft without rotors
  try {
    (void)fl::prepare_mesh(s, {.cache_dir = cache_});
    FAIL() << "no error";
  } catch (const fl::MeshPreparationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sd03_octorotor.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("no rotors"), std::string::npos) << what;
  }
  EXPECT_TRUE(s.solver.euler.mesh_file.empty());
}

TEST_F(PrepareMesh, MeshingPastTheTimeLimitIsKilledAndReported) {
  sc::Scenario s = front_pair_euler_scenario();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    (void)fl::prepare_mesh(s, {.cache_dir = cache_, .time_limit_s = 0.3});
    FAIL() << "no error";
  } catch (const fl::MeshPreparationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("did not finish within 0.3 s"), std::string::npos) << what;
    EXPECT_NE(what.find("sd03_octorotor.yaml"), std::string::npos) << what;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
  EXPECT_TRUE(s.solver.euler.mesh_file.empty());
}

TEST_F(PrepareMesh, InterruptionKillsTheMeshingProcess) {
  sc::Scenario s = front_pair_euler_scenario();
  const auto t0 = std::chrono::steady_clock::now();
  auto after_200ms = [&] { return std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(200); };
  try {
    (void)fl::prepare_mesh(s, {.cache_dir = cache_, .interrupted = after_200ms});
    FAIL() << "no error";
  } catch (const fl::MeshPreparationError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupted"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 3.0);
}

TEST_F(PrepareMesh, PresetBecomesTheCachedMeshFileInTheResolvedScenario) {
  sc::Scenario s = front_pair_euler_scenario();
  std::vector<std::string> said;
  const fl::PrepareMeshOptions opt{.cache_dir = cache_, .say = [&](const std::string& t) { said.push_back(t); }};
  const auto first = fl::prepare_mesh(s, opt);
  ASSERT_TRUE(first.has_value());
  EXPECT_FALSE(first->from_cache);
  EXPECT_TRUE(std::filesystem::exists(first->file));
  EXPECT_EQ(first->file.parent_path(), cache_);
  EXPECT_GT(first->cells, 10000u);
  EXPECT_EQ(s.solver.euler.mesh_file, first->file);
  EXPECT_TRUE(s.solver.euler.mesh_preset.empty());  // mesh_file and mesh_preset exclude each other
  ASSERT_EQ(said.size(), 2u);
  EXPECT_NE(said[0].find("meshing " + s.aircraft.name + ", coarse"), std::string::npos) << said[0];
  EXPECT_NE(said[1].find(" cells in "), std::string::npos) << said[1];
  const std::string yaml = flightsim::scenario::to_resolved_yaml(s);
  EXPECT_NE(yaml.find(first->file.string()), std::string::npos);
  EXPECT_EQ(yaml.find("mesh_preset"), std::string::npos);

  // The same request again (say, the next run): the cached file, no meshing.
  sc::Scenario again = front_pair_euler_scenario();
  said.clear();
  const auto second = fl::prepare_mesh(again, opt);
  ASSERT_TRUE(second.has_value());
  EXPECT_TRUE(second->from_cache);
  EXPECT_EQ(second->file, first->file);
  EXPECT_EQ(second->cells, first->cells);
  ASSERT_EQ(said.size(), 2u);
  EXPECT_NE(said[1].find("mesh from cache"), std::string::npos) << said[1];
}
