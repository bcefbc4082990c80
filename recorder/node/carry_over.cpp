// SPDX-License-Identifier: MIT
#include "carry_over.hpp"

#include <cstring>
#include <limits>
#include <map>

#include "mcap/mcap_reader.hpp"
#include "util/checkpoint_file.hpp"

namespace flightsim::recorder {

bool has_step_field(const std::string& t) {
  for (const char* name : {"State_", "Forces_", "RotorCmd_", "FieldSlice_", "Event_"})
    if (t == std::string("flightsim::msg::dds_::") + name) return true;
  return false;
}

std::int64_t step_of(std::span<const std::uint8_t> cdr) {
  if (cdr.size() < 12) return std::numeric_limits<std::int64_t>::max();  // not a sample: after every step
  std::uint64_t raw = 0;
  std::memcpy(&raw, cdr.data() + 4, 8);
  if (cdr[1] == 0x00) raw = __builtin_bswap64(raw);  // big-endian CDR
  return static_cast<std::int64_t>(raw);
}

CarryReport carry_over(const CarryOver& c, mcap::McapWriter& out,
                       const std::function<std::uint16_t(const std::string&)>& schema_for) {
  const mcap::McapReader in(c.from, {.tolerate_truncation = true});
  CarryReport report;
  report.damage = in.damage();
  struct Route {
    std::uint16_t id = 0;
    bool stepped = false, once_only = false;
  };
  std::map<std::uint16_t, Route> routes;
  for (const auto& [id, ch] : in.channels()) {
    const auto type = ch.metadata.find("dds.type_name");
    const std::string type_name = type == ch.metadata.end() ? std::string{} : type->second;
    const auto durability = ch.metadata.find("dds.durability");
    const bool transient = durability != ch.metadata.end() && durability->second == "transient_local";
    routes[id] = {out.add_channel(ch.topic, ch.message_encoding, schema_for(type_name), ch.metadata),
                  has_step_field(type_name), !has_step_field(type_name) && transient};
  }
  // Where the resumed step begins in log time: the first sample of it (or later) on any channel.
  std::uint64_t cut_ns = std::numeric_limits<std::uint64_t>::max();
  in.for_each_message([&](const mcap::MessageView& m) {
    if (routes[m.channel_id].stepped && step_of(m.data) >= c.before_step) cut_ns = std::min(cut_ns, m.log_time_ns);
  });
  in.for_each_message([&](const mcap::MessageView& m) {
    const Route& r = routes[m.channel_id];
    const bool keep = r.stepped ? step_of(m.data) < c.before_step : m.log_time_ns < cut_ns;
    if (!keep) {
      ++report.dropped;
      return;
    }
    out.write(r.id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
    if (r.once_only)
      report.once_only.insert(util::fnv1a64({reinterpret_cast<const char*>(m.data.data()), m.data.size()}));
    ++report.kept;
  }, mcap::ReadOrder::log_time);
  return report;
}

}  // namespace flightsim::recorder
