// SPDX-License-Identifier: MIT
#include "bus_recorder.hpp"

#include <fnmatch.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <spdlog/spdlog.h>

#include "bus/participant.hpp"
#include "bus/cdr_step.hpp"
#include "bus/dds_security.hpp"
#include "carry_over.hpp"
#include "repeat_filter.hpp"
#include "util/checkpoint_file.hpp"
#include "project_schemas.hpp"
#include "qos_metadata.hpp"
#include "raw_type.hpp"

namespace flightsim::recorder {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

std::string guid_text(const rtps::GUID_t& g) {
  std::ostringstream s;
  s << g;
  return s.str();
}

bool partition_matches(const std::string& ours, const std::vector<std::string>& theirs) {
  if (theirs.empty()) return ours.empty();
  for (const auto& p : theirs) {
    if (p == ours || fnmatch(ours.c_str(), p.c_str(), 0) == 0 || fnmatch(p.c_str(), ours.c_str(), 0) == 0) return true;
  }
  return false;
}

struct Item {
  std::uint16_t channel = 0;
  bool stepped = false;  // a lock-step topic's sample: its first field is the step
  std::uint32_t sequence = 0;
  std::uint64_t log_ns = 0;
  std::uint64_t publish_ns = 0;
  std::vector<std::uint8_t> bytes;
};

// What one subscription is for: a reader matches every writer of its class on the topic.
struct ReaderKey {
  std::string topic, type;
  bool reliable, transient_local, keyed;
  auto operator<=>(const ReaderKey&) const = default;
};

struct Discovered {
  rtps::GUID_t guid;
  std::string topic;
  WriterQosSummary qos;
};

struct WriterTally {
  std::string topic;
  std::uint16_t channel = 0;
  bool stepped = false;
  const void* reader = nullptr;  // the ReaderEntry whose samples of this writer are kept
  bool reliable = true;  // a best-effort writer's gaps are by design, not counted as loss
  std::int64_t first_seq = -1, last_seq = -1;
  std::uint64_t received = 0, bytes = 0;
  [[nodiscard]] std::uint64_t missing() const {
    const std::uint64_t expected = last_seq > 0 ? static_cast<std::uint64_t>(last_seq) : 0;
    return expected > received ? expected - received : 0;
  }
};

}  // namespace

struct BusRecorder::Impl : dds::DomainParticipantListener {
  struct ReaderEntry : dds::DataReaderListener {
    Impl* owner = nullptr;
    ReaderKey key;
    dds::DataReader* reader = nullptr;
    // Samples of writers not yet seen by on_publisher_discovery (matching can run ahead of
    // the participant callback); kept or dropped once the writer's class is known.
    std::map<rtps::GUID_t, std::vector<Item>> pending;
    std::uint64_t lost = 0;
    void on_data_available(dds::DataReader* r) override { owner->take(*this, r); }
    void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& s) override {
      lost = static_cast<std::uint64_t>(s.total_count);
    }
  };

  RecordOptions opt;
  std::regex topics;
  std::shared_ptr<MessageSink> owned_sink;
  MessageSink& sink;  // the MCAP file, or the given sink
  bus::Participant status_participant;  // loads the project's DDS profile; the app's status
  dds::DomainParticipant* participant = nullptr;
  dds::Subscriber* subscriber = nullptr;

  std::mutex state_mutex;  // everything below up to the queue
  std::map<std::string, dds::Topic*> dds_topics;
  std::map<ReaderKey, std::unique_ptr<ReaderEntry>> readers;
  std::map<std::string, std::uint16_t> schema_ids;   // by DDS type name
  std::map<std::tuple<std::string, std::string, std::string, bool, bool, bool>, std::uint16_t> channel_ids;
  std::map<rtps::GUID_t, WriterTally> writers;
  std::set<rtps::GUID_t> live_state_writers;  // the flight's pacer (dynamics_svc), while it runs
  bool stopping = false;

  std::mutex discovery_mutex;
  std::condition_variable discovery_cv;
  std::deque<Discovered> discovered;
  bool discovery_done = false;
  std::thread discovery_thread;

  std::mutex queue_mutex;
  std::condition_variable queue_cv;
  std::deque<Item> queue;
  bool queue_done = false;
  std::thread writer_thread;
  std::exception_ptr writer_error;

  RepeatFilter repeats;  // write thread only
  std::set<std::uint64_t> carried_once_only;
  std::set<std::uint16_t> carried_once_only_channels;
  std::atomic<std::uint16_t> state_channel{0};  // the flightsim state topic's, once it is recorded  // write thread only, after the constructor
  std::atomic<std::uint64_t> received{0}, written{0}, received_bytes{0};
  bool stopped = false;

  explicit Impl(RecordOptions o)
      : opt(std::move(o)),
        topics(opt.topics),
        owned_sink(opt.sink ? opt.sink : std::make_shared<McapFileSink>(opt.out, opt.mcap)),
        sink(*owned_sink),
        status_participant({opt.domain_id,
                            opt.partition.rfind("run/", 0) == 0 ? opt.partition.substr(4) : "recorder-status",
                            opt.process_name}) {
    if (!opt.provenance.empty()) sink.write_metadata("recorder.provenance", opt.provenance);
    if (opt.carry) {
      auto* file = dynamic_cast<McapFileSink*>(owned_sink.get());
      if (file == nullptr) throw std::invalid_argument("recorder: a carry-over needs an MCAP file to write");
      CarryReport r = carry_over(*opt.carry, file->writer(), [this](const std::string& type) { return schema_for(type); });
      spdlog::info("recorder: carried {} messages from {} (before step {}), left {} out{}", r.kept,
                   opt.carry->from.string(), opt.carry->before_step, r.dropped,
                   r.damage.empty() ? std::string{} : "; it was cut short: " + r.damage);
      carried_once_only = std::move(r.once_only);
      carried_once_only_channels = std::move(r.once_only_channels);
    }

    auto* factory = dds::DomainParticipantFactory::get_instance();
    dds::DomainParticipantQos pqos;
    if (factory->get_participant_qos_from_profile("flightsim_participant", pqos) != ReturnCode_t::RETCODE_OK) {
      throw bus::BusError("DDS profile 'flightsim_participant' not loaded");
    }
    pqos.name(opt.process_name);
    // Under a discovery server a client learns only of the topics it has endpoints on; the
    // recorder subscribes to what it discovers, so it must hear of everything.
    auto& discovery = pqos.wire_protocol().builtin.discovery_config.discoveryProtocol;
    if (discovery == eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT)
      discovery = eprosima::fastrtps::rtps::DiscoveryProtocol_t::SUPER_CLIENT;
    bus::apply_security(pqos, "recorder");  // the recorder's identity: the bridge reads what it may
    // The listener is attached at creation, so no writer can be announced before it listens.
    participant = factory->create_participant(opt.domain_id, pqos, this, dds::StatusMask::none());
    if (participant == nullptr) throw bus::BusError("recorder: could not join DDS domain " + std::to_string(opt.domain_id));
    dds::SubscriberQos sqos = dds::SUBSCRIBER_QOS_DEFAULT;
    if (!opt.partition.empty()) sqos.partition().push_back(opt.partition.c_str());
    subscriber = participant->create_subscriber(sqos);
    if (subscriber == nullptr) throw bus::BusError("recorder: could not create a subscriber for partition " + opt.partition);
    // Last: a constructor that throws must not leave threads behind. Writers announced
    // before this point wait in `discovered`.
    writer_thread = std::thread([this] { write_loop(); });
    discovery_thread = std::thread([this] { discovery_loop(); });
  }

  ~Impl() override {
    try {
      finish();
    } catch (const std::exception& e) {
      spdlog::error("recorder: {}", e.what());
    }
  }

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const auto& w = info.info;
    if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
      const std::lock_guard lock(state_mutex);
      live_state_writers.erase(w.guid());
      return;
    }
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    // Not our own writers (the recorder's status goes to the launcher, not into the file).
    if (participant != nullptr && w.guid().guidPrefix == participant->guid().guidPrefix) return;
    if (w.guid().guidPrefix == status_participant.dds().guid().guidPrefix) return;
    const std::string topic = w.topicName().to_string();
    if (!std::regex_match(topic, topics)) return;
    const std::vector<std::string> parts = w.m_qos.m_partition.names();
    if (!partition_matches(opt.partition, parts)) return;
    Discovered d;
    d.guid = w.guid();
    d.topic = topic;
    d.qos.dds_type_name = w.typeName().to_string();
    d.qos.keyed = w.topicKind() == rtps::WITH_KEY;
    d.qos.reliable = w.m_qos.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
    d.qos.transient_local = w.m_qos.m_durability.kind != dds::VOLATILE_DURABILITY_QOS;
    d.qos.exclusive_ownership = w.m_qos.m_ownership.kind == dds::EXCLUSIVE_OWNERSHIP_QOS;
    for (const auto& p : parts) d.qos.partition += (d.qos.partition.empty() ? "" : ",") + p;
    if (d.qos.dds_type_name == bus::state_type_name) {
      const std::lock_guard lock(state_mutex);
      live_state_writers.insert(d.guid);
    }
    {
      const std::lock_guard lock(discovery_mutex);
      discovered.push_back(std::move(d));
    }
    discovery_cv.notify_one();
  }

  // Entities are created here, not in the DDS callback thread.
  void discovery_loop() {
    for (;;) {
      Discovered d;
      {
        std::unique_lock lock(discovery_mutex);
        discovery_cv.wait(lock, [this] { return discovery_done || !discovered.empty(); });
        if (discovered.empty()) return;
        d = std::move(discovered.front());
        discovered.pop_front();
      }
      try {
        subscribe(d);
      } catch (const std::exception& e) {
        spdlog::error("recorder: cannot record {} ({}): {}", d.topic, d.qos.dds_type_name, e.what());
      }
    }
  }

  std::uint16_t schema_for(const std::string& type) {  // state_mutex held
    if (auto it = schema_ids.find(type); it != schema_ids.end()) return it->second;
    std::uint16_t id = 0;
    if (auto s = project_schema(type)) {
      id = sink.add_schema(s->name, s->encoding,
                           {reinterpret_cast<const std::uint8_t*>(s->text.data()), s->text.size()});
    } else {
      id = sink.add_schema(type, "", {});  // a foreign type: its name is all that is known
    }
    return schema_ids[type] = id;
  }

  // Bookkeeping under state_mutex; the DDS entities are created after it is released: a
  // reader's creation waits for Fast DDS locks that a reception thread may hold while its
  // on_data_available waits for state_mutex (take()), which deadlocked the recorder when a
  // topic appeared while others were flowing.
  void subscribe(const Discovered& d) {
    ReaderEntry* to_create = nullptr;
    {
      const std::lock_guard lock(state_mutex);
      if (stopping || writers.contains(d.guid)) return;
      const ReaderKey key{d.topic, d.qos.dds_type_name, d.qos.reliable, d.qos.transient_local, d.qos.keyed};
      const auto ckey = std::make_tuple(d.topic, d.qos.dds_type_name, d.qos.partition, d.qos.reliable,
                                        d.qos.transient_local, d.qos.keyed);
      auto cit = channel_ids.find(ckey);
      if (cit == channel_ids.end()) {
        const std::uint16_t schema = schema_for(d.qos.dds_type_name);
        cit = channel_ids.emplace(ckey, sink.add_channel(d.topic, "cdr", schema, channel_metadata(d.qos))).first;
        if (d.qos.dds_type_name == bus::state_type_name) state_channel = cit->second;
        spdlog::info("recording {} ({}, {}, {}, partition '{}')", d.topic, d.qos.dds_type_name,
                     d.qos.reliable ? "reliable" : "best effort", d.qos.transient_local ? "transient local" : "volatile",
                     d.qos.partition);
      }
      ReaderEntry* entry = nullptr;
      if (auto it = readers.find(key); it != readers.end()) entry = it->second.get();
      WriterTally& t = writers[d.guid];
      t.topic = d.topic;
      t.channel = cit->second;
      t.stepped = bus::has_step_field(d.qos.dds_type_name);
      t.reliable = d.qos.reliable;
      if (entry == nullptr) {
        auto owned = std::make_unique<ReaderEntry>();
        entry = owned.get();
        entry->owner = this;
        entry->key = key;
        readers.emplace(key, std::move(owned));
      }
      t.reader = entry;
      if (entry->reader == nullptr) to_create = entry;  // new, or its creation failed before
      // Samples that arrived before this callback: keep the ones of this writer's own reader.
      for (auto& [k, r] : readers) {
        auto p = r->pending.find(d.guid);
        if (p == r->pending.end()) continue;
        if (r.get() == entry) {
          for (Item& item : p->second) {
            item.channel = t.channel;
            item.stepped = t.stepped;
            account(t, item);
            enqueue(std::move(item));
          }
        }
        r->pending.erase(p);
      }
    }
    if (to_create != nullptr) create_reader(*to_create);
  }

  // Discovery thread only, without state_mutex (dds_topics and e.reader are this thread's
  // until finish() has joined it).
  void create_reader(ReaderEntry& e) {
    dds::Topic* topic = nullptr;
    if (auto it = dds_topics.find(e.key.topic); it != dds_topics.end()) {
      topic = it->second;
      if (topic->get_type_name() != e.key.type) {
        throw bus::BusError("topic already recorded with type " + topic->get_type_name());
      }
    } else {
      dds::TypeSupport type(new RawPubSubType(e.key.type, e.key.keyed));
      if (participant->find_type(e.key.type).empty() && type.register_type(participant) != ReturnCode_t::RETCODE_OK) {
        throw bus::BusError("could not register raw type " + e.key.type);
      }
      topic = participant->create_topic(e.key.topic, e.key.type, dds::TOPIC_QOS_DEFAULT);
      if (topic == nullptr) throw bus::BusError("could not create topic " + e.key.topic);
      dds_topics[e.key.topic] = topic;
    }
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    q.reliability().kind = e.key.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
    q.durability().kind = e.key.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
    // Keep everything: samples are taken as they arrive, the limits only bound a burst.
    q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    q.resource_limits().max_samples = 1 << 20;
    q.resource_limits().max_instances = 4096;
    q.resource_limits().max_samples_per_instance = 1 << 20;
    q.resource_limits().allocated_samples = 64;
    q.data_sharing().off();
    e.reader = subscriber->create_datareader(topic, q, &e);
    if (e.reader == nullptr) throw bus::BusError("could not create a reader on " + e.key.topic);
  }

  void account(WriterTally& t, const Item& item) {
    const auto seq = static_cast<std::int64_t>(item.sequence);
    if (t.first_seq < 0 || seq < t.first_seq) t.first_seq = seq;
    if (seq > t.last_seq) t.last_seq = seq;
    ++t.received;
    t.bytes += item.bytes.size();
  }

  void enqueue(Item&& item) {
    {
      const std::lock_guard lock(queue_mutex);
      queue.push_back(std::move(item));
    }
    queue_cv.notify_one();
  }

  void take(ReaderEntry& e, dds::DataReader* r) {
    RawSample sample;
    dds::SampleInfo info;
    while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      Item item;
      item.sequence = static_cast<std::uint32_t>(info.sample_identity.sequence_number().to64long());
      const std::int64_t rx = info.reception_timestamp.to_ns();
      item.log_ns = rx > 0 ? static_cast<std::uint64_t>(rx) : now_ns();
      const std::int64_t tx = info.source_timestamp.to_ns();
      item.publish_ns = tx > 0 ? static_cast<std::uint64_t>(tx) : item.log_ns;
      item.bytes = std::move(sample.bytes);
      received.fetch_add(1, std::memory_order_relaxed);
      received_bytes.fetch_add(item.bytes.size(), std::memory_order_relaxed);
      const rtps::GUID_t writer = rtps::iHandle2GUID(info.publication_handle);
      const std::lock_guard lock(state_mutex);
      auto it = writers.find(writer);
      if (it == writers.end()) {
        e.pending[writer].push_back(std::move(item));
        continue;
      }
      if (it->second.reader != &e) continue;  // another reader of ours records this writer
      item.channel = it->second.channel;
      item.stepped = it->second.stepped;
      account(it->second, item);
      enqueue(std::move(item));
    }
  }

  void write_loop() {
    std::deque<Item> batch;
    for (;;) {
      {
        std::unique_lock lock(queue_mutex);
        queue_cv.wait(lock, [this] { return queue_done || !queue.empty(); });
        if (queue.empty()) return;
        batch.swap(queue);
      }
      for (Item& item : batch) {
        if (!writer_error) {
          try {
            // A once-only sample carried from before a resume, published again by the resumed run.
            if (carried_once_only_channels.contains(item.channel) &&
                carried_once_only.erase(
                    util::fnv1a64({reinterpret_cast<const char*>(item.bytes.data()), item.bytes.size()})) > 0)
              continue;
            if (item.stepped && !repeats.first_time(item.channel, item.bytes)) continue;  // sent again by a rejoined service
            sink.write(item.channel, item.sequence, item.log_ns, item.publish_ns, item.bytes);
            written.fetch_add(1, std::memory_order_relaxed);
            // By state(K + 1) every message of the steps before checkpoint K has come (forces(K)
            // and rotor_cmd(K - 1) precede it in the step protocol): they reach the disk now.
            if (opt.checkpoint_every_steps > 0 && item.channel == state_channel.load() &&
                bus::step_of(item.bytes) % opt.checkpoint_every_steps == 1)
              sink.end_chunk();
          } catch (...) {
            writer_error = std::current_exception();  // e.g. disk full: reported by stop()
          }
        }
      }
      batch.clear();
    }
  }

  void finish() {
    if (stopped) return;
    stopped = true;
    {
      const std::lock_guard lock(state_mutex);
      stopping = true;
    }
    {
      const std::lock_guard lock(discovery_mutex);
      discovery_done = true;
    }
    discovery_cv.notify_one();
    if (discovery_thread.joinable()) discovery_thread.join();
    if (participant != nullptr) {
      // No callback runs after the readers are gone; what they took is in the queue.
      for (auto& [k, r] : readers) {
        if (r->reader != nullptr) r->reader->set_listener(nullptr);
      }
      participant->set_listener(nullptr);
      participant->delete_contained_entities();
      dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
      participant = nullptr;
    }
    {
      const std::lock_guard lock(queue_mutex);
      queue_done = true;
    }
    queue_cv.notify_one();
    if (writer_thread.joinable()) writer_thread.join();
    if (writer_error) std::rethrow_exception(writer_error);
    sink.write_metadata("recorder.completeness", completeness());
    sink.close();
  }

  // Per writer: "topic|first|last|received|missing"; missing counts the sequence numbers
  // from 1 to the last one seen that never arrived.
  mcap::StringMap completeness() {
    const std::lock_guard lock(state_mutex);
    mcap::StringMap m;
    std::uint64_t missing_total = 0;
    for (const auto& [guid, t] : writers) {
      const std::uint64_t missing = t.missing();
      if (t.reliable) missing_total += missing;
      m["writer " + guid_text(guid)] = t.topic + (t.reliable ? "" : " (best effort)") + " first " +
                                       std::to_string(t.first_seq) + " last " + std::to_string(t.last_seq) +
                                       " received " + std::to_string(t.received) + " missing " +
                                       std::to_string(missing);
    }
    std::uint64_t lost = 0;
    for (const auto& [k, r] : readers) lost += r->lost;
    m["missing_total"] = std::to_string(missing_total);
    m["samples_lost_reported_by_dds"] = std::to_string(lost);
    m["messages"] = std::to_string(written.load());
    m["repeats_left_out"] = std::to_string(repeats.repeats());
    return m;
  }

  std::map<std::string, TopicTally> tally() {
    const std::lock_guard lock(state_mutex);
    std::map<std::string, TopicTally> out;
    for (const auto& [guid, t] : writers) {
      TopicTally& x = out[t.topic];
      x.messages += t.received;
      x.bytes += t.bytes;
      ++x.writers;
      if (t.reliable) x.missing += t.missing();
    }
    return out;
  }
};

BusRecorder::BusRecorder(RecordOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
BusRecorder::~BusRecorder() = default;
void BusRecorder::stop() { impl_->finish(); }
std::uint64_t BusRecorder::messages_received() const noexcept { return impl_->received.load(); }
std::uint64_t BusRecorder::messages_written() const noexcept { return impl_->written.load(); }
std::uint64_t BusRecorder::bytes_received() const noexcept { return impl_->received_bytes.load(); }
std::map<std::string, TopicTally> BusRecorder::tally() const { return impl_->tally(); }
bool BusRecorder::flight_running() const {
  const std::lock_guard lock(impl_->state_mutex);
  return !impl_->live_state_writers.empty();
}
bus::Participant& BusRecorder::status_participant() noexcept { return impl_->status_participant; }

}  // namespace flightsim::recorder
