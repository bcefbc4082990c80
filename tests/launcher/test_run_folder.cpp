// SPDX-License-Identifier: MIT
// The run folder's logs across attempts (a restart, `flightsim resume`): each process truncates
// its log when it starts, so the launcher moves the earlier attempt's aside first.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "run_folder.hpp"

namespace flightsim::launcher {
namespace {
namespace fs = std::filesystem;

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RunFolder, AnEarlierAttemptsLogsMoveToANumberedFolderAndCarriedRecordingsStay) {
  const fs::path dir = fs::temp_directory_path() / ("flightsim-run-folder-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "logs" / "viewer_rerender");
  EXPECT_TRUE(keep_earlier_logs(dir).empty()) << "no logs: nothing kept";
  std::ofstream(dir / "logs" / "dynamics_svc.log") << "first";
  std::ofstream(dir / "logs" / "solver_ranks.out") << "ranks";
  std::ofstream(dir / "logs" / "recording_before_step_250.mcap") << "carried";
  EXPECT_EQ(keep_earlier_logs(dir), dir / "logs" / "attempt_1");
  EXPECT_EQ(text_of(dir / "logs" / "attempt_1" / "dynamics_svc.log"), "first");
  EXPECT_TRUE(fs::exists(dir / "logs" / "attempt_1" / "solver_ranks.out"));
  EXPECT_FALSE(fs::exists(dir / "logs" / "dynamics_svc.log"));
  EXPECT_TRUE(fs::exists(dir / "logs" / "recording_before_step_250.mcap")) << "the resumed recorder reads it";
  EXPECT_TRUE(fs::is_directory(dir / "logs" / "viewer_rerender"));
  std::ofstream(dir / "logs" / "dynamics_svc.log") << "second";
  EXPECT_EQ(keep_earlier_logs(dir), dir / "logs" / "attempt_2");
  EXPECT_EQ(text_of(dir / "logs" / "attempt_2" / "dynamics_svc.log"), "second");
  EXPECT_EQ(text_of(dir / "logs" / "attempt_1" / "dynamics_svc.log"), "first");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flightsim::launcher
