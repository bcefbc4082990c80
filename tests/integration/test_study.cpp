// SPDX-License-Identifier: MIT
// `flightsim study` and the checks `flightsim run` makes before anything starts, as a user
// meets them: bad input exits 2 and leaves nothing behind; every study file starts and
// flies its first steps, and each study's report is written from those runs.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "run_helpers.hpp"

namespace flightsim {
namespace {
namespace fs = std::filesystem;
using testing::read_file;

const std::string bin = FLIGHTSIM_BIN_DIR;
const fs::path studies = fs::path(FLIGHTSIM_SOURCE_DIR) / "configs" / "studies";

struct Outcome {
  int status = -1;
  std::string output;
  double seconds = 0.0;
};

// A new, empty folder of this test process.
fs::path made_folder(const std::string& name) {
  const fs::path dir = testing::temp_folder(name);
  fs::create_directories(dir);
  return dir;
}

Outcome run(const std::string& args) {
  const fs::path log = made_folder("study_cli") / "out.txt";
  const auto start = std::chrono::steady_clock::now();
  const int raw = std::system((bin + "/flightsim " + args + " >" + log.string() + " 2>&1").c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(log),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

TEST(StudyCommand, AnUnknownStudyListsTheStudies) {
  const auto r = run("study 002");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown study '002'; the studies are 000, 001, 003 and all"), std::string::npos) << r.output;
}

TEST(StudyCommand, APatternThatMatchesNothingListsTheCases) {
  const fs::path out = testing::temp_folder("study_nomatch") / "s";
  const auto r = run("study 001 --cases '*_nothing' --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("matches no case of study 001; its cases:\n  001_captive_rotor_lift_m1000rpm"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyCommand, ABadSetIsRefusedBeforeAnythingRunsNamingTheKey) {
  const fs::path out = testing::temp_folder("study_badset") / "s";
  auto r = run("study 001 --set solver.rnaks=3 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--set solver.rnaks=3: solver.rnaks: expected a known key, found 'rnaks'; did you mean "
                          "'ranks'?"),
            std::string::npos)
      << r.output;
  r = run("study 003 --set time.dt_s=fast --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--set time.dt_s=fast: time.dt_s: expected a number > 0, found 'fast'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyCommand, AnExistingStudyFolderIsNeverOverwrittenWithoutResume) {
  const fs::path out = made_folder("study_used");
  { std::ofstream(out / "precious.txt") << "keep me"; }
  const auto r = run("study 001 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("already holds a study; --resume"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(out / "precious.txt"), "keep me");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator{}), 1);
}

TEST(RunChecks, MoreRanksThanCoresAreRefusedUnlessOversubscribed) {
  const fs::path out = testing::temp_folder("ranks") / "r";
  const auto r = run("run " + (studies / "001_flu_stop.yaml").string() + " --set solver.ranks=100000 --out " +
                     out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("solver.ranks 100000: expected at most the"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--oversubscribe"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunChecks, AMeshFileThatIsNoGmshMeshIsRefusedBeforeAnythingStarts) {
  const fs::path out = testing::temp_folder("badmesh") / "r";
  const auto r = run("run " + (studies / "001_flu_stop.yaml").string() +
                     " --set solver.euler.mesh_preset= --set solver.euler.mesh_file=/etc/passwd --out " +
                     out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("solver.euler.mesh_file /etc/passwd: expected a Gmsh .msh file (first line $MeshFormat), "
                          "found 'root:"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunChecks, AUsedRunFolderIsRefusedBeforeMeshing) {
  const fs::path out = made_folder("used_out");
  { std::ofstream(out / "precious.txt") << "keep me"; }
  // A preset that is not cached would take minutes to mesh: the refusal must come first.
  const auto r = run("run " + (studies / "001_flu_stop.yaml").string() + " --set solver.euler.mesh_preset=fine --out " +
                     out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("already holds an earlier run"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("meshing"), std::string::npos) << r.output;
  EXPECT_LT(r.seconds, 20.0);
  EXPECT_EQ(read_file(out / "precious.txt"), "keep me");
}

// Every study file as committed (the laptop tier) starts: validated, meshed on the coarse
// preset, three steps flown through the whole process chain; then each study's report.
TEST(StudyCommand, EveryStudyFileStartsAndEachStudysReportIsWritten) {
  const fs::path out = testing::temp_folder("study_all") / "studies";
  const auto r = run("study all --set time.duration_s=0.06 --set output.video=false --quiet --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  int cases = 0;
  for (const char* study : {"000", "001", "003"}) {
    SCOPED_TRACE(study);
    const std::string listing = read_file(out / study / "cases.json");
    const std::regex completed(R"re("status": "completed")re");
    const auto n = std::distance(std::sregex_iterator(listing.begin(), listing.end(), completed), std::sregex_iterator());
    EXPECT_EQ(listing.find("\"failed\""), std::string::npos) << listing;
    cases += static_cast<int>(n);
    const fs::path report = out / study / "report";
    EXPECT_TRUE(fs::exists(report / "index.html"));
    EXPECT_TRUE(fs::exists(report / "summary.md"));
    int figures = 0;
    for (const auto& f : fs::directory_iterator(report / "figures")) figures += f.path().extension() == ".png";
    EXPECT_GE(figures, 3);
    for (const auto& f : fs::directory_iterator(out / study)) {
      if (!f.is_directory() || f.path().filename() == "report" || f.path().filename() == "logs") continue;
      EXPECT_TRUE(fs::exists(f.path() / "trajectory.csv")) << f.path();
      EXPECT_TRUE(fs::exists(f.path() / "rotor_loads.csv")) << f.path();
      // The airframe's parts, each with its load; the first step's in still air is none (a
      // headwind's is the impulsive start's).
      std::istringstream parts(read_file(f.path() / "airframe_loads.csv"));
      std::string header, first;
      std::getline(parts, header), std::getline(parts, first);
      EXPECT_NE(header.find(std::string(study) == "000" ? "wing_fy_body_n" : "cabin_fx_body_n"), std::string::npos) << header;
      std::istringstream cells(first);
      std::string cell;
      const std::string name = f.path().filename().string();
      const bool still_air = name.find("headwind") == std::string::npos || name.find("_00kmh") != std::string::npos;
      for (int column = 0; still_air && std::getline(cells, cell, ','); ++column) {
        if (column < 2) continue;
        EXPECT_LT(std::abs(std::stod(cell)), 1e-3) << f.path() << " column " << column;
      }
    }
  }
  EXPECT_EQ(cases, 27);
  // The report as a reader opens it: headless Chromium, every figure loaded.
  const std::string shot = "bash " + (fs::path(FLIGHTSIM_SOURCE_DIR) / "tests" / "studies" / "screenshot_report.sh").string() +
                           " " + (out / "003" / "report").string() + " " + (out / "003_report.png").string() + " 2>&1";
  EXPECT_EQ(std::system(shot.c_str()), 0);
  EXPECT_TRUE(fs::exists(out / "003_report.png"));
  // --resume keeps every completed case and flies nothing.
  const auto again = run("study 001 --resume --quiet --out " + (out / "001").string());
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("case 11/11 001_flu_stop: completed earlier, kept"), std::string::npos) << again.output;
  EXPECT_LT(again.seconds, 60.0);
}

}  // namespace
}  // namespace flightsim
