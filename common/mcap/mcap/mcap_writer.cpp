// SPDX-License-Identifier: MIT
#include "mcap/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "mcap/mcap_error.hpp"
#include "mcap/record_serialize.hpp"
#include "mcap/zstd_codec.hpp"

namespace flightsim::mcap {

using namespace wire;

McapWriter::McapWriter(const std::filesystem::path& path, WriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (options_.compression == Compression::zstd) zstd_ = std::make_unique<ZstdCompressor>(options_.zstd_level);
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw McapError("cannot create " + path.string() + ": " + std::strerror(errno));
  emit(magic);
  Bytes header;
  put_header(header, Header{options_.profile, options_.library});
  emit(header);
  if (std::fflush(file_) != 0) throw McapError("cannot write " + path_.string() + ": " + std::strerror(errno));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw; close() reports
  }
  if (file_ != nullptr) std::fclose(file_);
}

void McapWriter::require_open() const {
  if (file_ == nullptr) throw std::logic_error("McapWriter: " + path_.string() + " is already closed");
}

void McapWriter::emit(std::span<const std::uint8_t> bytes) {
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw McapError(position_, "cannot write " + path_.string() + ": " + std::strerror(errno));
  }
  section_crc_.update(bytes);
  position_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::span<const std::uint8_t> data) {
  const std::lock_guard lock(mutex_);
  require_open();
  Schema s{0, std::string(name), std::string(encoding), Bytes(data.begin(), data.end())};
  for (const Schema& e : schemas_) {
    if (e.name == s.name && e.encoding == s.encoding && e.data == s.data) return e.id;
  }
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max()) throw std::length_error("McapWriter: too many schemas");
  s.id = static_cast<std::uint16_t>(schemas_.size() + 1);  // 0 means "no schema"
  put_schema(chunk_, s);
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t McapWriter::add_channel(std::string_view topic, std::string_view message_encoding,
                                      std::uint16_t schema_id, const StringMap& metadata) {
  const std::lock_guard lock(mutex_);
  require_open();
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument("McapWriter::add_channel: unknown schema id " + std::to_string(schema_id));
  }
  Channel c{0, schema_id, std::string(topic), std::string(message_encoding), metadata};
  for (const Channel& e : channels_) {
    if (e.schema_id == c.schema_id && e.topic == c.topic &&
        e.message_encoding == c.message_encoding && e.metadata == c.metadata) {
      return e.id;
    }
  }
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max()) throw std::length_error("McapWriter: too many channels");
  c.id = static_cast<std::uint16_t>(channels_.size() + 1);
  put_channel(chunk_, c);
  channels_.push_back(std::move(c));
  return channels_.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  const std::lock_guard lock(mutex_);
  require_open();
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::invalid_argument("McapWriter::write: unknown channel id " + std::to_string(channel_id));
  }
  const std::uint64_t offset = chunk_.size();
  put_u8(chunk_, static_cast<std::uint8_t>(Opcode::message));
  put_u64(chunk_, message_fixed_size + data.size());
  put_u16(chunk_, channel_id);
  put_u32(chunk_, sequence);
  put_u64(chunk_, log_time_ns);
  put_u64(chunk_, publish_time_ns);
  put_raw(chunk_, data);
  chunk_message_index_[channel_id].push_back({log_time_ns, offset});

  if (!chunk_has_messages_) {
    chunk_start_time_ = chunk_end_time_ = log_time_ns;
    chunk_has_messages_ = true;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time_ns);
  chunk_end_time_ = std::max(chunk_end_time_, log_time_ns);
  if (stats_.message_count == 0) stats_.message_start_time = stats_.message_end_time = log_time_ns;
  stats_.message_start_time = std::min(stats_.message_start_time, log_time_ns);
  stats_.message_end_time = std::max(stats_.message_end_time, log_time_ns);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];

  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::end_chunk() {
  const std::lock_guard lock(mutex_);
  require_open();
  flush_chunk();
  if (std::fflush(file_) != 0) throw McapError("cannot write " + path_.string() + ": " + std::strerror(errno));
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  const std::string compression = options_.compression == Compression::zstd ? "zstd" : "";
  const std::uint32_t crc = crc32(chunk_);
  std::span<const std::uint8_t> records = chunk_;
  if (zstd_) {
    zstd_->compress(chunk_, scratch_);
    records = scratch_;
  }

  ChunkIndex ci;
  ci.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  ci.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  ci.chunk_start_offset = position_;
  ci.compression = compression;
  ci.compressed_size = records.size();
  ci.uncompressed_size = chunk_.size();

  Bytes head;
  const std::size_t b = begin_record(head, Opcode::chunk);
  put_u64(head, ci.message_start_time);
  put_u64(head, ci.message_end_time);
  put_u64(head, ci.uncompressed_size);
  put_u32(head, crc);
  put_string(head, compression);
  put_u64(head, records.size());
  patch_u64(head, b - 8, head.size() - b + records.size());
  emit(head);
  emit(records);
  ci.chunk_length = position_ - ci.chunk_start_offset;

  Bytes index;
  const std::uint64_t index_start = position_;
  for (const auto& [channel_id, entries] : chunk_message_index_) {
    if (entries.empty()) continue;
    ci.message_index_offsets[channel_id] = index_start + index.size();
    put_message_index(index, channel_id, entries);
  }
  emit(index);
  ci.message_index_length = index.size();
  if (std::fflush(file_) != 0) throw McapError(position_, "cannot flush " + path_.string() + ": " + std::strerror(errno));

  chunk_indexes_.push_back(std::move(ci));
  ++stats_.chunk_count;
  chunk_.clear();
  for (auto& [id, entries] : chunk_message_index_) entries.clear();  // keep capacity
  chunk_has_messages_ = false;
  if (chunk_.capacity() > 4 * options_.chunk_size) Bytes().swap(chunk_);  // after a huge message
}

void McapWriter::write_metadata(std::string_view name, const StringMap& entries) {
  const std::lock_guard lock(mutex_);
  require_open();
  Bytes rec;
  put_metadata(rec, Metadata{std::string(name), entries});
  metadata_indexes_.push_back({position_, rec.size(), std::string(name)});
  emit(rec);
  ++stats_.metadata_count;
  if (std::fflush(file_) != 0) throw McapError(position_, "cannot flush " + path_.string() + ": " + std::strerror(errno));
}

void McapWriter::close() {
  const std::lock_guard lock(mutex_);
  if (file_ == nullptr) return;
  try {
    finish();
  } catch (...) {  // a failed close leaves no half-open writer behind
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) throw McapError("cannot close " + path_.string() + ": " + std::strerror(errno));
}

void McapWriter::finish() {
  flush_chunk();

  Bytes out;
  put_data_end(out, section_crc_.value());
  emit(out);

  // Summary: records grouped by opcode, one Summary Offset per group.
  section_crc_.reset();
  const std::uint64_t summary_start = position_;
  std::vector<SummaryOffset> groups;
  auto group = [&](Opcode op, auto&& write_records) {
    out.clear();
    write_records();
    if (out.empty()) return;
    groups.push_back({static_cast<std::uint8_t>(op), position_, out.size()});
    emit(out);
  };
  group(Opcode::schema, [&] { for (const Schema& s : schemas_) put_schema(out, s); });
  group(Opcode::channel, [&] { for (const Channel& c : channels_) put_channel(out, c); });
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  group(Opcode::statistics, [&] { put_statistics(out, stats_); });
  group(Opcode::chunk_index, [&] { for (const ChunkIndex& c : chunk_indexes_) put_chunk_index(out, c); });
  group(Opcode::metadata_index, [&] { for (const MetadataIndex& m : metadata_indexes_) put_metadata_index(out, m); });

  const std::uint64_t summary_offset_start = position_;
  out.clear();
  for (const SummaryOffset& g : groups) put_summary_offset(out, g);
  emit(out);

  // Footer: summary_crc covers the summary through the footer's summary_offset_start field.
  out.clear();
  put_u8(out, static_cast<std::uint8_t>(Opcode::footer));
  put_u64(out, footer_content_size);
  put_u64(out, summary_start);
  put_u64(out, summary_offset_start);
  section_crc_.update(out);
  put_u32(out, section_crc_.value());
  out.insert(out.end(), magic.begin(), magic.end());
  if (std::fwrite(out.data(), 1, out.size(), file_) != out.size()) {
    throw McapError(position_, "cannot write " + path_.string() + ": " + std::strerror(errno));
  }
  position_ += out.size();
  if (std::fflush(file_) != 0) throw McapError(position_, "cannot flush " + path_.string() + ": " + std::strerror(errno));
}

std::uint64_t McapWriter::message_count() const {
  const std::lock_guard lock(mutex_);
  return stats_.message_count;
}

std::uint64_t McapWriter::bytes_written() const {
  const std::lock_guard lock(mutex_);
  return position_;
}

}  // namespace flightsim::mcap
