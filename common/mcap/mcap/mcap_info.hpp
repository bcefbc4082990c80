// SPDX-License-Identifier: MIT
#pragma once
// What `recorder info` prints: per topic its type, count, time span and rate; the file's
// duration, size, state (complete / indexed / damaged) and provenance metadata.
#include <filesystem>

#include "mcap/mcap_records.hpp"

namespace flightsim::mcap {

struct TopicInfo {
  std::string topic;
  std::string message_encoding;
  std::string schema_name;  // the type name; empty without a schema
  std::string schema_encoding;
  std::uint64_t message_count = 0;
  std::uint64_t first_log_time_ns = 0;
  std::uint64_t last_log_time_ns = 0;
  double rate_hz = 0.0;  // (count - 1) / (last - first); 0 for fewer than two messages
};

struct McapInfo {
  std::filesystem::path path;
  std::uint64_t file_size = 0;
  std::string profile;
  std::string library;
  bool complete = false;  // Footer and trailing magic present
  bool indexed = false;   // summary read (times from Message Index records, nothing decompressed)
  std::string damage;     // why reading stopped early; empty if it did not
  std::uint64_t readable_bytes = 0;
  std::uint64_t message_count = 0;
  std::uint64_t chunk_count = 0;
  std::uint64_t start_ns = 0;
  std::uint64_t end_ns = 0;
  double duration_s = 0.0;
  std::map<std::string, std::uint64_t> compression_chunks;  // "zstd" / "none" -> chunks
  std::vector<TopicInfo> topics;                           // sorted by topic
  std::vector<Metadata> metadata;
};

// Reads a (possibly damaged) file tolerantly; throws McapError if it is not MCAP at all.
[[nodiscard]] McapInfo info(const std::filesystem::path& path);
[[nodiscard]] std::string render_info(const McapInfo& info);

}  // namespace flightsim::mcap
