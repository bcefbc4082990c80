// SPDX-License-Identifier: MIT
// A typed DDS writer with the QoS of its topic (topics.hpp).
#pragma once

#include <chrono>
#include <thread>

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "bus/participant.hpp"

namespace flightsim::bus {

template <class Msg>
class Writer {
 public:
  explicit Writer(Participant& participant) : participant_(participant) {
    writer_ = participant.publisher().create_datawriter(&participant.topic<Msg>(), writer_qos(Wire<Msg>::topic));
    if (writer_ == nullptr) throw BusError("could not create a DDS writer on " + topic_name(Wire<Msg>::topic));
  }
  ~Writer() { participant_.publisher().delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Throws BusError when the sample cannot be queued (e.g. a keep-all history stayed full
  // past max_blocking_time because a reader stopped acknowledging).
  void write(const Msg& sample) {
    if (!try_write(sample)) {
      throw BusError("DDS write on " + topic_name(Wire<Msg>::topic) + " failed (readers not acknowledging?)");
    }
  }

  // False when the sample could not be queued: for best-effort topics, where a lost sample is
  // the topic's contract and the next one replaces it.
  [[nodiscard]] bool try_write(const Msg& sample) { return writer_->write(const_cast<Msg*>(&sample)); }

  [[nodiscard]] int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

  // Waits until at least `count` readers have matched; false on timeout.
  bool wait_for_readers(int count, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (matched_readers() < count) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }

  // Waits until every sample written so far has been acknowledged by all matched readers.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const auto seconds = std::chrono::duration<double>(timeout).count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) == ReturnCode_t::RETCODE_OK;
  }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace flightsim::bus
