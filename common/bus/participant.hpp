// SPDX-License-Identifier: MIT
// One DDS participant per process: domain id + run id (partition run/<run-id>), the
// project's XML profile (large shared-memory segment, big socket buffers), and the
// topics of DESIGN §3 created on demand. RAII: the destructor deletes every entity.
#pragma once

#include <cstring>

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "bus/topics.hpp"

namespace flightsim::bus {

// A DDS entity could not be created or used: thrown at construction (STYLE §3.5).
class BusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BusOptions {
  int domain_id = 0;
  std::string run_id;        // partition run/<run_id>
  std::string who;           // this process, e.g. dynamics_svc, solver_rank_1
  // A process restarted into a running run after a kill -9 (a service that rejoins) leaves
  // the shared-memory transport out and takes its data over UDP: it gets the killed one's
  // participant id, so its shared-memory port, which the others' writers keep pushing to, and
  // Fast DDS 2.x's SHM transport may deliver nothing to a reopened port of a killed
  // process (eProsima/Fast-DDS #2811, #5053, #5469; seen here as a rejoin that waited forever
  // for a step the writers held).
  bool shared_memory = true;
};

// A generated type whose samples serialize to the same bytes every time: Fast CDR skips the
// alignment padding without writing it, so the bytes there were whatever the payload pool left,
// and two writes of one message could differ. A service that rejoins a run sends its last message
// again, and the recorder knows the repeat by its bytes (measured: a rotor_cmd repeated with other
// padding was recorded twice).
template <class PubSub>
class ZeroPadded : public PubSub {
 public:
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    std::memset(payload->data, 0, payload->max_size);
    return PubSub::serialize(data, payload);
  }
};

class Participant {
 public:
  explicit Participant(const BusOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  [[nodiscard]] const BusOptions& options() const noexcept { return options_; }
  [[nodiscard]] eprosima::fastdds::dds::DomainParticipant& dds() noexcept { return *participant_; }
  [[nodiscard]] eprosima::fastdds::dds::Publisher& publisher() noexcept { return *publisher_; }
  [[nodiscard]] eprosima::fastdds::dds::Subscriber& subscriber() noexcept { return *subscriber_; }

  // The topic of `kind` carrying `Msg`, created (and its type registered) on first use.
  template <class Msg>
  eprosima::fastdds::dds::Topic& topic() {
    return topic(Wire<Msg>::topic, eprosima::fastdds::dds::TypeSupport(new ZeroPadded<typename Wire<Msg>::PubSub>()));
  }
  eprosima::fastdds::dds::Topic& topic(TopicKind kind, eprosima::fastdds::dds::TypeSupport type);

 private:
  BusOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<TopicKind, eprosima::fastdds::dds::Topic*> topics_;
};

// QoS of DESIGN §3 for a writer / reader of `kind`.
[[nodiscard]] eprosima::fastdds::dds::DataWriterQos writer_qos(TopicKind kind);
[[nodiscard]] eprosima::fastdds::dds::DataReaderQos reader_qos(TopicKind kind);

}  // namespace flightsim::bus
