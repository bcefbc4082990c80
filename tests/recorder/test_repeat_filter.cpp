// SPDX-License-Identifier: MIT
// The recorder keeps one copy of a lock-step sample sent again by a rejoined service.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "repeat_filter.hpp"

namespace flightsim::recorder {
namespace {

// A little-endian CDR sample whose first field is `step`, then one payload byte.
std::vector<std::uint8_t> sample(std::int64_t step, std::uint8_t payload, std::size_t size = 13) {
  std::vector<std::uint8_t> bytes(size, 0);
  bytes[1] = 0x01;
  std::memcpy(bytes.data() + 4, &step, 8);
  bytes[12] = payload;
  return bytes;
}

TEST(RepeatFilter, TheSameBytesOfAStepOnAChannelAreKeptOnce) {
  RepeatFilter f;
  EXPECT_TRUE(f.first_time(1, sample(10, 7)));
  EXPECT_FALSE(f.first_time(1, sample(10, 7)));
  EXPECT_TRUE(f.first_time(2, sample(10, 7)));   // another channel
  EXPECT_TRUE(f.first_time(1, sample(10, 8)));   // other bytes of the step (another rank's forces)
  EXPECT_TRUE(f.first_time(1, sample(11, 7)));
  EXPECT_EQ(f.repeats(), 1u);
}

TEST(RepeatFilter, LargeSamplesAndStepsOutsideTheWindowAreNotCompared) {
  RepeatFilter f;
  const auto big = sample(3, 1, RepeatFilter::largest_compared + 1);
  EXPECT_TRUE(f.first_time(1, big));
  EXPECT_TRUE(f.first_time(1, big));
  EXPECT_TRUE(f.first_time(1, sample(5, 1)));
  EXPECT_TRUE(f.first_time(1, sample(5 + 2 * RepeatFilter::window_steps, 1)));
  EXPECT_TRUE(f.first_time(1, sample(5, 1)));  // forgotten: far behind the newest step
  EXPECT_EQ(f.repeats(), 0u);
}

}  // namespace
}  // namespace flightsim::recorder
