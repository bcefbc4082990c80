// SPDX-License-Identifier: MIT
#include "mcap/mcap_info.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "mcap/mcap_reader.hpp"

namespace flightsim::mcap {
namespace {

struct Span {
  std::uint64_t count = 0;
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  void add(std::uint64_t t) {
    if (count++ == 0) first = last = t;
    first = std::min(first, t);
    last = std::max(last, t);
  }
};

// Per-channel spans from the Message Index records alone (no decompression). Returns false if
// the indexes do not account for every message the statistics count.
bool spans_from_indexes(const McapReader& r, std::map<std::uint16_t, Span>& spans) {
  for (const ChunkIndex& ci : r.chunk_indexes()) {
    for (const auto& [channel, offset] : ci.message_index_offsets) {
      const MessageIndex mi = r.read_message_index(offset);
      if (mi.channel_id != channel) return false;
      for (const MessageIndexEntry& e : mi.entries) spans[channel].add(e.log_time);
    }
  }
  for (const auto& [channel, count] : r.statistics().channel_message_counts) {
    if (count != 0 && (!spans.contains(channel) || spans[channel].count != count)) return false;
  }
  std::uint64_t total = 0;
  for (const auto& [channel, s] : spans) total += s.count;
  return total == r.statistics().message_count;
}

std::string seconds(std::uint64_t ns) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%llu.%09llu", static_cast<unsigned long long>(ns / 1000000000u),
                static_cast<unsigned long long>(ns % 1000000000u));
  return buf;
}

std::string human_bytes(std::uint64_t n) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double v = static_cast<double>(n);
  int u = 0;
  while (v >= 1024.0 && u < 4) {
    v /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", v, units[u]);
  return buf;
}

}  // namespace

McapInfo info(const std::filesystem::path& path) {
  const McapReader r(path, ReaderOptions{.tolerate_truncation = true, .verify_crc = true});
  McapInfo out;
  out.path = path;
  out.file_size = r.file_size();
  out.profile = r.header().profile;
  out.library = r.header().library;
  out.complete = r.is_complete();
  out.damage = r.damage();
  out.readable_bytes = r.data_end();
  out.chunk_count = r.chunk_indexes().size();
  for (const ChunkIndex& ci : r.chunk_indexes()) ++out.compression_chunks[ci.compression.empty() ? "none" : ci.compression];
  out.metadata = r.metadata();

  std::map<std::uint16_t, Span> spans;
  out.indexed = r.has_summary() && spans_from_indexes(r, spans);
  if (!out.indexed) {
    spans.clear();
    r.for_each_message([&](const MessageView& m) { spans[m.channel_id].add(m.log_time_ns); });
  }

  std::map<std::string, TopicInfo> topics;
  Span all;
  for (const auto& [id, ch] : r.channels()) {
    TopicInfo& t = topics[ch.topic];
    t.topic = ch.topic;
    if (t.message_encoding.empty()) t.message_encoding = ch.message_encoding;
    const auto schema = r.schemas().find(ch.schema_id);
    if (t.schema_name.empty() && schema != r.schemas().end()) {
      t.schema_name = schema->second.name;
      t.schema_encoding = schema->second.encoding;
    }
    const auto s = spans.find(id);
    if (s == spans.end() || s->second.count == 0) continue;
    if (t.message_count == 0) t.first_log_time_ns = t.last_log_time_ns = s->second.first;
    t.message_count += s->second.count;
    t.first_log_time_ns = std::min(t.first_log_time_ns, s->second.first);
    t.last_log_time_ns = std::max(t.last_log_time_ns, s->second.last);
    all.add(s->second.first);
    all.add(s->second.last);
    out.message_count += s->second.count;
  }
  for (auto& [name, t] : topics) {
    if (t.message_count >= 2 && t.last_log_time_ns > t.first_log_time_ns) {
      t.rate_hz = static_cast<double>(t.message_count - 1) /
                  (static_cast<double>(t.last_log_time_ns - t.first_log_time_ns) * 1e-9);
    }
    out.topics.push_back(std::move(t));
  }
  if (all.count > 0) {
    out.start_ns = all.first;
    out.end_ns = all.last;
    out.duration_s = static_cast<double>(all.last - all.first) * 1e-9;
  }
  return out;
}

std::string render_info(const McapInfo& info) {
  std::ostringstream o;
  char buf[256];
  o << "file:      " << info.path.string() << "\n";
  o << "size:      " << human_bytes(info.file_size) << " (" << info.file_size << " bytes)\n";
  if (info.damage.empty()) {
    o << "state:     " << (info.complete ? "complete" : "incomplete (no footer)")
      << (info.indexed ? ", indexed" : ", not indexed (scanned)") << "\n";
  } else {
    o << "state:     damaged, readable up to byte " << info.readable_bytes << " of " << info.file_size
      << " (run `recorder recover`)\n"
      << "           " << info.damage << "\n";
  }
  o << "profile:   " << (info.profile.empty() ? "(none)" : info.profile) << "\n";
  o << "library:   " << info.library << "\n";
  o << "messages:  " << info.message_count << "\n";
  o << "chunks:    " << info.chunk_count;
  for (const auto& [c, n] : info.compression_chunks) o << (c == info.compression_chunks.begin()->first ? " (" : ", ") << c << ": " << n;
  o << (info.compression_chunks.empty() ? "" : ")") << "\n";
  std::snprintf(buf, sizeof buf, "%.3f s", info.duration_s);
  o << "start:     " << seconds(info.start_ns) << " s\n";
  o << "end:       " << seconds(info.end_ns) << " s\n";
  o << "duration:  " << buf << "\n";

  std::size_t wt = 5, ws = 4;
  for (const TopicInfo& t : info.topics) {
    wt = std::max(wt, t.topic.size());
    ws = std::max(ws, t.schema_name.size());
  }
  o << "topics:    " << info.topics.size() << "\n";
  std::snprintf(buf, sizeof buf, "  %-*s  %-*s  %10s  %10s  %-10s\n", static_cast<int>(wt), "topic",
                static_cast<int>(ws), "type", "messages", "rate_hz", "encoding");
  o << buf;
  for (const TopicInfo& t : info.topics) {
    std::snprintf(buf, sizeof buf, "  %-*s  %-*s  %10llu  %10.2f  %-10s\n", static_cast<int>(wt), t.topic.c_str(),
                  static_cast<int>(ws), t.schema_name.c_str(), static_cast<unsigned long long>(t.message_count),
                  t.rate_hz, t.message_encoding.c_str());
    o << buf;
  }
  if (!info.metadata.empty()) {
    o << "metadata:\n";
    for (const Metadata& m : info.metadata) {
      o << "  " << m.name << ":";
      for (const auto& [k, v] : m.entries) o << " " << k << "=" << v;
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace flightsim::mcap
