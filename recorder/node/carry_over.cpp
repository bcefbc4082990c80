// SPDX-License-Identifier: MIT
#include "carry_over.hpp"

#include <cstring>
#include <limits>
#include <map>
#include <set>

#include "bus/cdr_step.hpp"
#include "mcap/mcap_reader.hpp"
#include "util/checkpoint_file.hpp"

namespace flightsim::recorder {

using bus::has_step_field;
using bus::step_of;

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
  // A sample recorded twice is carried once (seen after a killed mpirun: its ranks lived on,
  // and their transient-local forces writers handed their history to the next attempt's readers).
  std::set<std::pair<std::uint16_t, std::uint64_t>> seen;
  in.for_each_message([&](const mcap::MessageView& m) {
    const Route& r = routes[m.channel_id];
    const std::uint64_t hash = util::fnv1a64({reinterpret_cast<const char*>(m.data.data()), m.data.size()});
    const bool keep = r.stepped ? step_of(m.data) < c.before_step && seen.emplace(r.id, hash).second
                                : m.log_time_ns < cut_ns;
    if (!keep) {
      ++report.dropped;
      return;
    }
    out.write(r.id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
    if (r.once_only) report.once_only.insert(hash), report.once_only_channels.insert(r.id);
    ++report.kept;
  }, mcap::ReadOrder::log_time);
  return report;
}

}  // namespace flightsim::recorder
