// SPDX-License-Identifier: MIT
#pragma once
// A project message from its CDR bytes as on the wire (encapsulation header first): what a
// recording holds and what a raw subscription takes. False when they do not decode.
#include <cstdint>
#include <cstring>
#include <span>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "bus/topics.hpp"

namespace flightsim::bus {

template <class Msg>
bool decode_cdr(std::span<const std::uint8_t> data, Msg& out) {
  typename Wire<Msg>::PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(data.size()));
  std::memcpy(payload.data, data.data(), data.size());
  payload.length = static_cast<std::uint32_t>(data.size());
  return type.deserialize(&payload, &out);
}

}  // namespace flightsim::bus
