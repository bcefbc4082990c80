// SPDX-License-Identifier: MIT
// `flightsim study`'s plan: a study's cases from the committed files, the --cases pattern,
// what a study folder already holds (for --resume), and the ETA across cases.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "study_plan.hpp"

namespace flightsim::launcher {
namespace {
namespace fs = std::filesystem;

const fs::path studies = fs::path(FLIGHTSIM_SOURCE_DIR) / "configs" / "studies";

std::vector<std::string> names(const std::vector<StudyCase>& cases) {
  std::vector<std::string> out;
  for (const auto& c : cases) out.push_back(c.name);
  return out;
}

TEST(StudyPlan, EachStudyHasItsCommittedCasesInNameOrder) {
  EXPECT_EQ(names(study_cases(studies, "000", "")), (std::vector<std::string>{"000_descent_002", "000_descent_004"}));
  const auto stops = names(study_cases(studies, "001", "001_flu*"));
  EXPECT_EQ(stops, (std::vector<std::string>{"001_flu_fll_stop_limited", "001_flu_fll_stop_unlimited", "001_flu_stop"}));
  EXPECT_EQ(study_cases(studies, "001", "").size(), 11u);  // and eight captive-lift speeds (Fig. 14)
  EXPECT_EQ(study_cases(studies, "003", "").size(), 14u);
  EXPECT_EQ(names(study_cases(studies, "003", "*_60kmh")),
            (std::vector<std::string>{"003_accelerating_turn_headwind_60kmh", "003_constant_speed_turn_headwind_60kmh"}));
  EXPECT_EQ(study_cases(studies, "003", "").front().file, studies / "003_accelerating_turn_headwind_00kmh.yaml");
}

TEST(StudyPlan, AnUnknownStudyOrAnEmptyPatternIsRefusedWithWhatThereIs) {
  try {
    (void)study_cases(studies, "002", "");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown study '002'; the studies are 000, 001, 003 and all");
  }
  try {
    (void)study_cases(studies, "000", "*_003");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--cases '*_003' matches no case of study 000; its cases:\n  000_descent_002\n  000_descent_004");
  }
}

TEST(StudyPlan, ACaseFolderSaysWhetherItsRunCompleted) {
  const fs::path dir = fs::temp_directory_path() / ("flightsim_study_plan_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  EXPECT_EQ(read_case(dir / "a").outcome, "not_run");
  fs::create_directories(dir / "a");
  EXPECT_EQ(read_case(dir / "a").outcome, "incomplete");  // cut off before its summary
  std::ofstream(dir / "a" / "summary.json") << R"({"scenario": "a", "outcome": "completed", "steps": 3, "wall_s": 12.5})";
  EXPECT_EQ(read_case(dir / "a").outcome, "completed");
  EXPECT_EQ(read_case(dir / "a").wall_s, 12.5);
  fs::create_directories(dir / "b");
  std::ofstream(dir / "b" / "summary.json") << R"({"outcome": "failed: solver_ranks (pid 7) exited with \"status\" 1"})";
  EXPECT_EQ(read_case(dir / "b").outcome, R"(failed: solver_ranks (pid 7) exited with \"status\" 1)");
  fs::remove_all(dir);
}

TEST(StudyPlan, TheEtaScalesTheWallTimePerSimulatedSecondSoFar) {
  EXPECT_FALSE(study_eta_s(10.0, 0.0, 5.0));
  EXPECT_DOUBLE_EQ(*study_eta_s(100.0, 10.0, 24.0), 240.0);
  EXPECT_DOUBLE_EQ(*study_eta_s(100.0, 10.0, -3.0), 0.0);  // a case longer than planned: never a negative ETA
}

}  // namespace
}  // namespace flightsim::launcher
