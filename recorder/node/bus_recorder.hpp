// SPDX-License-Identifier: MIT
// `recorder record`: one DDS participant whose listener sees every writer announced on the
// domain (topic, type name, key kind, QoS, partition). For each writer in the partition and
// the topic filter it subscribes with RawPubSubType and the writer's reliability and
// durability (reliable + transient-local writers hand a late reader their history), keeps
// every sample (keep-all, taken at once) and writes it to MCAP from a thread of its own,
// so the DDS receive threads never wait on compression or the disk.
//
// Loss accounting: every sample carries its writer's sequence number (1, 2, ...); per writer
// the recorder counts what it received against the numbers it saw, so a recording states
// itself whether it is complete (metadata "recorder.completeness").
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "carry_over.hpp"
#include "mcap/mcap_writer.hpp"
#include "message_sink.hpp"

namespace flightsim::bus {
class Participant;
}

namespace flightsim::recorder {

struct RecordOptions {
  int domain_id = 0;
  std::string partition;        // DDS partition to record ("" = the default partition); may use * and ?
  std::string topics = ".*";    // ECMAScript regex, whole topic name
  std::filesystem::path out;   // the MCAP file, unless `sink` is given
  mcap::WriterOptions mcap;
  std::shared_ptr<MessageSink> sink;
  std::string process_name = "recorder";  // who its status messages name  // instead of a file (the Foxglove bridge); no carry-over then
  mcap::StringMap provenance;   // written as Metadata "recorder.provenance" (scenario, run id ...)
  std::optional<CarryOver> carry;  // a resumed run: the old recording's messages before its step first
  // The run's checkpoint interval in steps (0: none): on the state of each step after a
  // checkpoint's, what is buffered goes to disk, so a crash keeps every message before it.
  std::int64_t checkpoint_every_steps = 0;
};

struct TopicTally {
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint64_t writers = 0;
  std::uint64_t missing = 0;    // sequence numbers of its reliable writers never received
};

class BusRecorder {
 public:
  // Opens the file and joins the domain; discovery callbacks are live when this returns.
  explicit BusRecorder(RecordOptions options);
  ~BusRecorder();  // stop()
  BusRecorder(const BusRecorder&) = delete;
  BusRecorder& operator=(const BusRecorder&) = delete;

  // Leaves the domain, writes every sample already received, the completeness metadata and
  // the summary, and closes the file. Idempotent; throws McapError when the file fails.
  void stop();

  [[nodiscard]] std::uint64_t messages_received() const noexcept;
  [[nodiscard]] std::uint64_t messages_written() const noexcept;
  [[nodiscard]] std::uint64_t bytes_received() const noexcept;
  [[nodiscard]] std::map<std::string, TopicTally> tally() const;
  // Whether a writer of the flightsim state topic (the run's dynamics_svc) is still there.
  [[nodiscard]] bool flight_running() const;
  // A participant of the project's kind on the run's partition (run/<id> when the recorded
  // partition is one), for the recorder's own status messages.
  [[nodiscard]] bus::Participant& status_participant() noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace flightsim::recorder
