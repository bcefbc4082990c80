// SPDX-License-Identifier: MIT
// The files of whole-run checkpoints and rejoin points (issue 22): what is written is read back
// bit for bit, and a damaged, truncated, foreign or misplaced file is refused with its name.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>

#include "util/checkpoint_file.hpp"

namespace flightsim::util {
namespace {
namespace fs = std::filesystem;

fs::path fresh_folder(const char* name) {
  const fs::path dir = fs::temp_directory_path() / ("flightsim-ckpt-" + std::string(name) + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void flip_byte(const fs::path& file, std::streamoff at) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(at);
  char c = 0;
  f.get(c);
  f.seekp(at);
  f.put(static_cast<char>(c ^ 0x10));
}

std::string error_of(const fs::path& file, std::uint64_t hash, std::int64_t step) {
  try {
    (void)read_service_checkpoint(file, hash, step);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return {};
}

TEST(CheckpointFile, AServicePartIsReadBackBitForBit) {
  const fs::path file = fresh_folder("roundtrip") / "step_0000000042" / "dynamics.ckpt";
  write_service_checkpoint(file, {0xabcdefull, 42, 0.084, {1.0 / 3.0, -0.0, 1e-310}});
  const ServiceCheckpoint c = read_service_checkpoint(file, 0xabcdefull, 42);
  EXPECT_EQ(c.step, 42);
  EXPECT_EQ(c.time_s, 0.084);
  ASSERT_EQ(c.values.size(), 3u);
  EXPECT_EQ(c.values[0], 1.0 / 3.0);
  EXPECT_TRUE(std::signbit(c.values[1]));
  EXPECT_EQ(c.values[2], 1e-310);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST(CheckpointFile, DamagedTruncatedForeignOrMisplacedPartsAreRefusedByName) {
  const fs::path dir = fresh_folder("refused");
  const fs::path file = dir / "control.ckpt";
  write_service_checkpoint(file, {7, 10, 0.5, {1.0, 2.0}});
  EXPECT_NE(error_of(file, 8, 10).find("from another scenario"), std::string::npos);
  EXPECT_NE(error_of(file, 7, 11).find("is of step 10, expected step 11"), std::string::npos);
  EXPECT_EQ(error_of(file, 7, any_step), "");
  flip_byte(file, 30);
  EXPECT_NE(error_of(file, 7, 10).find(file.string() + " is truncated or damaged"), std::string::npos);
  write_service_checkpoint(file, {7, 10, 0.5, {1.0, 2.0}});
  fs::resize_file(file, fs::file_size(file) - 3);
  EXPECT_NE(error_of(file, 7, 10).find("truncated or damaged"), std::string::npos);
  EXPECT_NE(error_of(dir / "absent.ckpt", 7, 10).find("absent.ckpt is missing"), std::string::npos);
}

TEST(CheckpointFile, ARejoinPointIsRewrittenInPlaceWhateverItsSize) {
  const fs::path root = fresh_folder("rejoin");
  const fs::path file = rejoin_point_file(root, "control_svc");
  EXPECT_EQ(file, root / "rejoin" / "control_svc.ckpt");
  RejoinPointWriter points(file);
  points.write({5, 1, 0.002, {1.0, 2.0, 3.0}});
  points.write({5, 2, 0.004, {4.0}});  // shorter: the file is cut to it
  ServiceCheckpoint c = read_service_checkpoint(file, 5, any_step);
  EXPECT_EQ(c.step, 2);
  EXPECT_EQ(c.values, std::vector<double>{4.0});
  points.write({5, 3, 0.006, {5.0, 6.0}});
  c = read_service_checkpoint(file, 5, any_step);
  EXPECT_EQ(c.step, 3);
  EXPECT_EQ(c.values, (std::vector<double>{5.0, 6.0}));
  // A rejoin point is no step folder: listing and pruning the checkpoints pass it by.
  for (const std::int64_t k : {250, 500, 750}) write_service_checkpoint(checkpoint_step_dir(root, k) / "dynamics.ckpt", {5, k, 0.0, {}});
  EXPECT_EQ(checkpoint_steps(root), (std::vector<std::int64_t>{750, 500, 250}));
  prune_checkpoints(root, 2);
  EXPECT_EQ(checkpoint_steps(root), (std::vector<std::int64_t>{750, 500}));
  EXPECT_TRUE(fs::exists(file));
}

}  // namespace
}  // namespace flightsim::util
