// SPDX-License-Identifier: MIT
#include "mcap/mcap_recover.hpp"

#include "mcap/mcap_reader.hpp"

namespace flightsim::mcap {

RecoverReport recover(const std::filesystem::path& in, const std::filesystem::path& out, WriterOptions options) {
  const McapReader reader(in, ReaderOptions{.tolerate_truncation = true, .verify_crc = true});
  RecoverReport report;
  report.input_size = reader.file_size();
  report.readable_bytes = reader.data_end();
  report.input_complete = reader.is_complete();
  report.damage = reader.damage();

  options.profile = reader.header().profile;
  McapWriter writer(out, options);
  // The writer numbers ids densely from 1; map the input's ids onto them.
  std::map<std::uint16_t, std::uint16_t> schema_ids{{0, 0}};
  for (const auto& [id, s] : reader.schemas()) schema_ids[id] = writer.add_schema(s.name, s.encoding, s.data);
  std::map<std::uint16_t, std::uint16_t> channel_ids;
  for (const auto& [id, c] : reader.channels()) {
    const auto sid = schema_ids.find(c.schema_id);
    channel_ids[id] = writer.add_channel(c.topic, c.message_encoding, sid == schema_ids.end() ? 0 : sid->second,
                                         c.metadata);
  }
  for (const Metadata& m : reader.metadata()) writer.write_metadata(m.name, m.entries);
  reader.for_each_message([&](const MessageView& m) {
    writer.write(channel_ids.at(m.channel_id), m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
    ++report.messages;
  });
  writer.close();
  return report;
}

}  // namespace flightsim::mcap
