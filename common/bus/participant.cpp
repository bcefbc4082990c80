// SPDX-License-Identifier: MIT
#include "bus/participant.hpp"

#include "bus/dds_security.hpp"

#include <cstdlib>
#include <memory>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "bus/dds_profile_text.hpp"

namespace flightsim::bus {
namespace dds = eprosima::fastdds::dds;
namespace {

constexpr const char* participant_profile = "flightsim_participant";

void load_profile_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    // A run over several hosts brings its own profile; otherwise the embedded copy makes
    // every process self-sufficient.
    if (const char* file = std::getenv("FLIGHTSIM_DDS_PROFILE"); file != nullptr && *file != '\0') {
      if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
        throw BusError(std::string("could not load the DDS XML profile named by FLIGHTSIM_DDS_PROFILE: ") + file);
      }
      return;
    }
    if (factory->load_XML_profiles_string(dds_profile_xml, sizeof dds_profile_xml - 1) !=
        ReturnCode_t::RETCODE_OK) {
      throw BusError("could not load the embedded DDS XML profile (common/bus/flightsim_dds_profile.xml)");
    }
  });
}

template <class Qos>
void apply(const TopicQos& spec, Qos& qos) {
  qos.reliability().kind = spec.reliability == Reliability::reliable ? dds::RELIABLE_RELIABILITY_QOS
                                                                     : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = spec.durability == Durability::transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                          : dds::VOLATILE_DURABILITY_QOS;
  if (spec.history == History::keep_all) {
    qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = spec.depth;
    qos.resource_limits().max_instances = 1;
    qos.resource_limits().max_samples_per_instance = spec.depth;
    qos.resource_limits().allocated_samples = std::min<std::int32_t>(spec.depth, 64);
  } else {
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = spec.depth;
  }
}
}  // namespace

dds::DataWriterQos writer_qos(TopicKind kind) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  apply(topic_spec(kind).qos, qos);
  // A keep-all writer whose readers lag blocks up to this long, then write() fails loudly.
  // Longer than the participant lease (4 s, XML profile): a reader that died without
  // saying so is dropped by its lease first, and a slow one (the recorder on a loaded
  // machine) only slows the flight instead of failing it.
  qos.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(20, 0);
  // Large samples (field slices, surface meshes) are sent from the writer's own thread;
  // the lock-step topics are sent synchronously (lowest latency).
  if (kind == TopicKind::field_slice || kind == TopicKind::surface_mesh) {
    qos.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
  }
  // Events are few: without a frequent heartbeat a reader acknowledges one only at the next
  // periodic heartbeat (3 s by default), and the stop protocol waits for every acknowledgment
  // (bus/run_stop.hpp) while mpirun gives ranks it signalled a second to end.
  if (kind == TopicKind::events) qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50'000'000);
  // Generated flightsim types are plain (not bounded) so data sharing does not apply.
  qos.data_sharing().off();
  return qos;
}

dds::DataReaderQos reader_qos(TopicKind kind) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  apply(topic_spec(kind).qos, qos);
  if (topic_spec(kind).qos.history == History::keep_all) {
    // Readers hold more than any one writer so that N ranks never fill them.
    qos.resource_limits().max_samples = 16 * topic_spec(kind).qos.depth;
    qos.resource_limits().max_samples_per_instance = 16 * topic_spec(kind).qos.depth;
  }
  qos.data_sharing().off();
  return qos;
}

Participant::Participant(const BusOptions& options) : options_(options) {
  load_profile_once();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(participant_profile, pqos) != ReturnCode_t::RETCODE_OK) {
    throw BusError("DDS profile '" + std::string(participant_profile) + "' missing from the XML profile");
  }
  pqos.name(options.who);
  if (!options.shared_memory) {
    auto& transports = pqos.transport().user_transports;
    std::erase_if(transports, [](const auto& t) {
      return std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) != nullptr;
    });
    if (transports.empty()) throw BusError("the DDS profile has no transport but shared memory, which " + options.who + " must leave out");
  }
  apply_security(pqos, options.who);
  participant_ = factory->create_participant(options.domain_id, pqos);
  if (participant_ == nullptr) {
    throw BusError("could not create a DDS participant on domain " + std::to_string(options.domain_id) +
                   " for " + options.who);
  }
  dds::PublisherQos pub_qos = dds::PUBLISHER_QOS_DEFAULT;
  pub_qos.partition().push_back(partition_name(options.run_id).c_str());
  publisher_ = participant_->create_publisher(pub_qos);
  dds::SubscriberQos sub_qos = dds::SUBSCRIBER_QOS_DEFAULT;
  sub_qos.partition().push_back(partition_name(options.run_id).c_str());
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw BusError("could not create the DDS publisher/subscriber for partition " + partition_name(options.run_id));
  }
}

Participant::~Participant() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

dds::Topic& Participant::topic(TopicKind kind, dds::TypeSupport type) {
  const std::lock_guard lock(topics_mutex_);
  if (auto it = topics_.find(kind); it != topics_.end()) return *it->second;
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw BusError("could not register DDS type " + type.get_type_name());
  }
  dds::Topic* topic = participant_->create_topic(topic_name(kind), type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw BusError("could not create DDS topic " + topic_name(kind));
  topics_[kind] = topic;
  return *topic;
}

}  // namespace flightsim::bus
