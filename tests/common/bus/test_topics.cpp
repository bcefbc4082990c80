// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "bus/participant.hpp"
#include "bus/topics.hpp"

namespace flightsim::bus {
namespace {

TEST(Topics, NamesFollowRos2Convention) {
  EXPECT_EQ(topic_name(TopicKind::forces), "rt/flightsim/forces");
  EXPECT_EQ(topic_name(TopicKind::rotor_cmd), "rt/flightsim/rotor_cmd");
  EXPECT_EQ(partition_name("abc-1"), "run/abc-1");
}

TEST(Topics, TypeNamesAreRos2Style) {
  msg::StatePubSubType state;
  EXPECT_STREQ(state.getName(), "flightsim::msg::dds_::State_");
  msg::ForcesPubSubType forces;
  EXPECT_STREQ(forces.getName(), "flightsim::msg::dds_::Forces_");
}

TEST(Topics, LockStepTopicsAreReliableTransientLocalKeepAll) {
  for (const TopicKind kind : {TopicKind::forces, TopicKind::state, TopicKind::rotor_cmd}) {
    const auto w = writer_qos(kind);
    EXPECT_EQ(w.reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
    EXPECT_EQ(w.durability().kind, eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS);
    EXPECT_EQ(w.history().kind, eprosima::fastdds::dds::KEEP_ALL_HISTORY_QOS);
    EXPECT_EQ(w.resource_limits().max_samples, lockstep_bound);
    const auto r = reader_qos(kind);
    EXPECT_EQ(r.reliability().kind, w.reliability().kind);
    EXPECT_EQ(r.durability().kind, w.durability().kind);
  }
  EXPECT_EQ(writer_qos(TopicKind::status).reliability().kind, eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS);
}

}  // namespace
}  // namespace flightsim::bus

namespace flightsim::bus {
namespace {
// One message serializes to the same bytes whatever the payload buffer held before (a rejoined
// service's repeat is recognised by its bytes).
TEST(Topics, AMessageSerializesToTheSameBytesOverAnyOldBuffer) {
  msg::RotorCmd cmd;
  cmd.step(311);
  cmd.time_s(0.622);
  msg::RotorCommand rotor;
  rotor.rotor("FLU");
  rotor.rpm(1930.5);
  cmd.rotors().push_back(rotor);
  cmd.telemetry().phase("hover");
  ZeroPadded<msg::RotorCmdPubSubType> type;
  std::vector<std::vector<unsigned char>> bytes;
  for (const unsigned char garbage : {0x00, 0xa5, 0xff}) {
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&cmd)());
    std::memset(payload.data, garbage, payload.max_size);
    ASSERT_TRUE(type.serialize(&cmd, &payload));
    bytes.emplace_back(payload.data, payload.data + payload.length);
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(bytes[0], bytes[2]);
}
}  // namespace
}  // namespace flightsim::bus
