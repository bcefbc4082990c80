// SPDX-License-Identifier: MIT
#include "mcap/mcap_reader.hpp"

#include <algorithm>
#include <cstring>
#include <queue>

#include "mcap/chunk_decoder.hpp"
#include "mcap/crc32.hpp"
#include "mcap/mcap_error.hpp"
#include "mcap/record_parse.hpp"

namespace flightsim::mcap {

using namespace wire;

namespace {

// Footer record: opcode, uint64 length, 20 bytes of content.
constexpr std::uint64_t footer_record_size = record_prefix_size + footer_content_size;

std::string opcode_name(std::uint8_t op) {
  static constexpr const char* names[] = {"?",           "Header",          "Footer",     "Schema",
                                          "Channel",     "Message",         "Chunk",      "Message Index",
                                          "Chunk Index", "Attachment",      "Attachment Index",
                                          "Statistics",  "Metadata",        "Metadata Index",
                                          "Summary Offset", "Data End"};
  if (op >= 1 && op <= 0x0F) return names[op];
  return "opcode " + std::to_string(op);
}

struct RecordHead {
  std::uint8_t op = 0;
  std::uint64_t offset = 0;  // of the opcode
  std::uint64_t length = 0;  // of the content
  [[nodiscard]] std::uint64_t content() const { return offset + record_prefix_size; }
  [[nodiscard]] std::uint64_t end() const { return content() + length; }
};

}  // namespace

struct McapReader::State {
  std::unique_ptr<ByteSource> src;
  ReaderOptions opt;
  Header header;
  bool complete = false;
  bool summary = false;
  std::uint64_t data_begin = 0;
  std::uint64_t data_end = 0;
  std::string damage;
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  Statistics stats;
  std::vector<ChunkIndex> chunk_indexes;
  std::vector<Metadata> metadata;

  // The record starting at `pos`, whose content must end by `bound`.
  RecordHead read_head(std::uint64_t pos, std::uint64_t bound) const {
    if (bound < pos || bound - pos < record_prefix_size) {
      throw McapError(pos, "expected a record header of 9 bytes (opcode, uint64 length), only " +
                               std::to_string(bound > pos ? bound - pos : 0) + " bytes remain");
    }
    std::uint8_t raw[record_prefix_size];
    src->read(pos, raw);
    RecordHead h{raw[0], pos, load_u64(raw + 1)};
    if (h.length > bound - pos - record_prefix_size) {
      throw McapError(pos, opcode_name(h.op) + " record claims " + std::to_string(h.length) +
                               " content bytes, only " + std::to_string(bound - pos - record_prefix_size) +
                               " remain");
    }
    return h;
  }

  void open() {
    const std::uint64_t size = src->size();
    std::uint8_t m[magic.size()] = {};
    if (size < magic.size()) {
      throw McapError(0, "not an MCAP file: expected 8 magic bytes, the file has " + std::to_string(size));
    }
    src->read(0, m);
    if (std::memcmp(m, magic.data(), magic.size()) != 0) {
      throw McapError(0, "not an MCAP file: expected magic 89 4D 43 41 50 30 0D 0A");
    }
    data_begin = data_end = magic.size();
    RecordHead h;
    try {
      h = read_head(magic.size(), size);
    } catch (const McapError& e) {
      if (!opt.tolerate_truncation) throw;
      damage = e.what();
      return;
    }
    if (h.op != static_cast<std::uint8_t>(Opcode::header)) {
      throw McapError(h.offset, "expected Header record (opcode 0x01) after the magic, found " + opcode_name(h.op));
    }
    {
      const Bytes content = src->read(h.content(), h.length);
      ByteCursor c(content, Origin{h.content(), false}, "Header");
      header = parse_header(c);
    }
    data_begin = data_end = h.end();

    const std::uint64_t tail = magic.size() + footer_record_size;
    if (size >= data_begin + tail) {
      src->read(size - magic.size(), m);
      if (std::memcmp(m, magic.data(), magic.size()) == 0) {
        const std::uint64_t footer_offset = size - tail;
        try {
          const Footer f = read_footer(footer_offset);
          complete = true;
          if (f.summary_start != 0) {
            read_summary(f, footer_offset);
            return;
          }
        } catch (const McapError& e) {
          if (!opt.tolerate_truncation) throw;
          damage = e.what();
          reset_index();
        }
        scan(footer_offset);
        return;
      }
    }
    scan(size);
  }

  Footer read_footer(std::uint64_t at) const {
    const Bytes rec = src->read(at, footer_record_size);
    if (rec[0] != static_cast<std::uint8_t>(Opcode::footer) || load_u64(rec.data() + 1) != footer_content_size) {
      throw McapError(at, "expected Footer record (opcode 0x02, length 20) before the trailing magic, found " +
                              opcode_name(rec[0]) + " of length " + std::to_string(load_u64(rec.data() + 1)));
    }
    const std::span<const std::uint8_t> content = std::span(rec).subspan(record_prefix_size);
    ByteCursor c(content, Origin{at + record_prefix_size, false}, "Footer");
    return parse_footer(c);
  }

  void reset_index() {
    summary = false;
    schemas.clear();
    channels.clear();
    stats = {};
    chunk_indexes.clear();
    metadata.clear();
  }

  void read_summary(const Footer& f, std::uint64_t footer_offset) {
    const std::uint64_t ss = f.summary_start;
    if (ss < data_begin || ss > footer_offset) {
      throw McapError(footer_offset, "Footer summary_start " + std::to_string(ss) + " is outside the file's [" +
                                         std::to_string(data_begin) + ", " + std::to_string(footer_offset) + "]");
    }
    const std::uint64_t so = f.summary_offset_start;
    if (so != 0 && (so < ss || so > footer_offset)) {
      throw McapError(footer_offset, "Footer summary_offset_start " + std::to_string(so) +
                                         " is outside the summary [" + std::to_string(ss) + ", " +
                                         std::to_string(footer_offset) + "]");
    }
    const Bytes bytes = src->read(ss, footer_offset - ss);
    if (opt.verify_crc && f.summary_crc != 0) {
      Crc32 crc;
      crc.update(bytes);
      const Bytes footer_head = src->read(footer_offset, record_prefix_size + 16);
      crc.update(footer_head);
      if (crc.value() != f.summary_crc) {
        throw McapError(ss, "summary CRC mismatch: Footer says " + std::to_string(f.summary_crc) +
                                ", summary hashes to " + std::to_string(crc.value()));
      }
    }
    const std::uint64_t records_end = so != 0 ? so : footer_offset;
    const std::span<const std::uint8_t> records = std::span(bytes).first(static_cast<std::size_t>(records_end - ss));
    ByteCursor c(records, Origin{ss, false}, "summary");
    bool have_stats = false;
    std::vector<MetadataIndex> metadata_indexes;
    while (!c.empty()) {
      const auto op = static_cast<Opcode>(c.u8("opcode"));
      ByteCursor body = c.sub(c.u64("record length"), "record content");
      switch (op) {
        case Opcode::schema: {
          Schema s = parse_schema(body);
          if (s.id != 0) schemas[s.id] = std::move(s);
          break;
        }
        case Opcode::channel: {
          Channel ch = parse_channel(body);
          channels[ch.id] = std::move(ch);
          break;
        }
        case Opcode::statistics:
          stats = parse_statistics(body);
          have_stats = true;
          break;
        case Opcode::chunk_index: {
          ChunkIndex ci = parse_chunk_index(body);
          if (ci.chunk_start_offset < data_begin || ci.chunk_length > ss ||
              ci.chunk_start_offset > ss - ci.chunk_length) {
            body.fail("Chunk Index points at [" + std::to_string(ci.chunk_start_offset) + ", +" +
                      std::to_string(ci.chunk_length) + ") outside the data section");
          }
          chunk_indexes.push_back(std::move(ci));
          break;
        }
        case Opcode::metadata_index:
          metadata_indexes.push_back(parse_metadata_index(body));
          break;
        default:
          break;
      }
    }
    for (const MetadataIndex& mi : metadata_indexes) {
      const RecordHead h = read_head(mi.offset, ss);
      if (h.op != static_cast<std::uint8_t>(Opcode::metadata)) {
        throw McapError(mi.offset, "Metadata Index points at " + opcode_name(h.op) + ", expected Metadata");
      }
      const Bytes content = src->read(h.content(), h.length);
      ByteCursor mc(content, Origin{h.content(), false}, "Metadata");
      metadata.push_back(parse_metadata(mc));
    }
    summary = true;
    data_end = ss;
    if (!have_stats) scan(ss);  // statistics are optional in the summary; count them ourselves
  }

  // Checks a decoded chunk against what is known before anything of it is registered, so a
  // damaged chunk leaves no trace in a tolerant scan.
  void validate_chunk(const DecodedChunk& d) const {
    std::map<std::uint16_t, const Schema*> new_schemas;
    std::map<std::uint16_t, const Channel*> new_channels;
    for (const DecodedChunk::Item& it : d.order) {
      switch (it.kind) {
        case DecodedChunk::Kind::schema: {
          const Schema& s = d.schemas[it.index];
          const auto old = schemas.find(s.id);
          const auto pending = new_schemas.find(s.id);
          if ((old != schemas.end() && !(old->second == s)) || (pending != new_schemas.end() && !(*pending->second == s))) {
            throw McapError(d.offset, "chunk redefines schema id " + std::to_string(s.id) + " differently");
          }
          new_schemas[s.id] = &s;
          break;
        }
        case DecodedChunk::Kind::channel: {
          const Channel& ch = d.channels[it.index];
          if (ch.schema_id != 0 && !schemas.contains(ch.schema_id) && !new_schemas.contains(ch.schema_id)) {
            throw McapError(d.offset, "channel " + std::to_string(ch.id) + " refers to schema " +
                                          std::to_string(ch.schema_id) + ", which is not defined before it");
          }
          const auto old = channels.find(ch.id);
          const auto pending = new_channels.find(ch.id);
          if ((old != channels.end() && !(old->second == ch)) || (pending != new_channels.end() && !(*pending->second == ch))) {
            throw McapError(d.offset, "chunk redefines channel id " + std::to_string(ch.id) + " differently");
          }
          new_channels[ch.id] = &ch;
          break;
        }
        case DecodedChunk::Kind::message: {
          const std::uint16_t id = d.messages[it.index].channel_id;
          if (!channels.contains(id) && !new_channels.contains(id)) {
            throw McapError(d.offset, "chunk holds a message on channel " + std::to_string(id) +
                                          ", which is not defined before it");
          }
          break;
        }
      }
    }
  }

  void count_message(const MessageView& m) {
    if (stats.message_count == 0) stats.message_start_time = stats.message_end_time = m.log_time_ns;
    stats.message_start_time = std::min(stats.message_start_time, m.log_time_ns);
    stats.message_end_time = std::max(stats.message_end_time, m.log_time_ns);
    ++stats.message_count;
    ++stats.channel_message_counts[m.channel_id];
  }

  // One pass over [data_begin, bound): rebuilds schemas, channels, statistics, chunk indexes
  // and metadata for a file without a summary. Tolerant: stops before the first bad record.
  void scan(std::uint64_t bound) {
    reset_index();
    std::uint64_t pos = data_begin;
    std::uint64_t index_end = 0;  // end of the current chunk's Message Index run
    try {
      while (pos < bound) {
        const RecordHead h = read_head(pos, bound);
        const auto op = static_cast<Opcode>(h.op);
        if (op == Opcode::data_end || op == Opcode::footer) break;
        Bytes content = src->read(h.content(), h.length);
        ByteCursor c(content, Origin{h.content(), false}, opcode_name(h.op));
        switch (op) {
          case Opcode::chunk: {
            DecodedChunk d = decode_chunk(std::move(content), h.offset, opt.verify_crc);
            validate_chunk(d);
            for (Schema& s : d.schemas) schemas.emplace(s.id, std::move(s));
            for (Channel& ch : d.channels) channels.emplace(ch.id, std::move(ch));
            for (const MessageView& m : d.messages) count_message(m);
            ChunkIndex ci;
            ci.message_start_time = d.message_start_time;
            ci.message_end_time = d.message_end_time;
            ci.chunk_start_offset = h.offset;
            ci.chunk_length = h.end() - h.offset;
            ci.compression = d.compression;
            ci.compressed_size = d.compressed_size;
            ci.uncompressed_size = d.uncompressed_size;
            chunk_indexes.push_back(std::move(ci));
            ++stats.chunk_count;
            index_end = h.end();
            break;
          }
          case Opcode::message_index: {
            const MessageIndex mi = parse_message_index(c);
            if (!chunk_indexes.empty() && index_end == h.offset) {  // part of the run after a chunk
              chunk_indexes.back().message_index_offsets[mi.channel_id] = h.offset;
              chunk_indexes.back().message_index_length += h.end() - h.offset;
              index_end = h.end();
            }
            break;
          }
          case Opcode::message: {
            const MessageView m = parse_message(c);
            if (!channels.contains(m.channel_id)) {
              throw McapError(h.offset, "message on channel " + std::to_string(m.channel_id) +
                                            ", which is not defined before it");
            }
            count_message(m);
            break;
          }
          case Opcode::schema: {
            Schema s = parse_schema(c);
            const auto old = schemas.find(s.id);
            if (old != schemas.end() && !(old->second == s)) {
              throw McapError(h.offset, "schema id " + std::to_string(s.id) + " redefined differently");
            }
            if (s.id != 0) schemas.emplace(s.id, std::move(s));
            break;
          }
          case Opcode::channel: {
            Channel ch = parse_channel(c);
            const auto old = channels.find(ch.id);
            if (old != channels.end() && !(old->second == ch)) {
              throw McapError(h.offset, "channel id " + std::to_string(ch.id) + " redefined differently");
            }
            channels.emplace(ch.id, std::move(ch));
            break;
          }
          case Opcode::metadata:
            metadata.push_back(parse_metadata(c));
            ++stats.metadata_count;
            break;
          case Opcode::attachment:
            ++stats.attachment_count;
            break;
          default:
            break;
        }
        pos = h.end();
      }
    } catch (const McapError& e) {
      if (!opt.tolerate_truncation) throw;
      damage = e.what();
    }
    data_end = pos;
    stats.schema_count = static_cast<std::uint16_t>(schemas.size());
    stats.channel_count = static_cast<std::uint32_t>(channels.size());
  }

  void check_channel(const MessageView& m, std::uint64_t at) const {
    if (!channels.contains(m.channel_id)) {
      throw McapError(at, "message on unknown channel " + std::to_string(m.channel_id));
    }
  }

  DecodedChunk load_chunk(const RecordHead& h, Bytes content) const {
    DecodedChunk d = decode_chunk(std::move(content), h.offset, opt.verify_crc);
    for (const MessageView& m : d.messages) check_channel(m, h.offset);
    return d;
  }

  void read_file_order(const MessageCallback& fn) const {
    Crc32 crc;
    const bool crc_on = opt.verify_crc;
    if (crc_on) crc.update(src->read(0, data_begin));
    std::uint64_t pos = data_begin;
    while (pos < data_end) {
      const RecordHead h = read_head(pos, data_end);
      const auto op = static_cast<Opcode>(h.op);
      if (op == Opcode::footer) break;
      Bytes content = src->read(h.content(), h.length);
      if (op == Opcode::data_end) {
        ByteCursor c(content, Origin{h.content(), false}, "Data End");
        const std::uint32_t stored = parse_data_end(c);
        if (crc_on && stored != 0 && stored != crc.value()) {
          throw McapError(h.offset, "data section CRC mismatch: Data End says " + std::to_string(stored) +
                                        ", the data section hashes to " + std::to_string(crc.value()));
        }
        break;
      }
      if (crc_on) {
        std::uint8_t prefix[record_prefix_size];
        src->read(h.offset, prefix);
        crc.update(prefix);
        crc.update(content);
      }
      if (op == Opcode::chunk) {
        const DecodedChunk d = load_chunk(h, std::move(content));
        for (const MessageView& m : d.messages) fn(m);
      } else if (op == Opcode::message) {
        ByteCursor c(content, Origin{h.content(), false}, "Message");
        const MessageView m = parse_message(c);
        check_channel(m, h.offset);
        fn(m);
      }
      pos = h.end();
    }
  }

  void read_log_time_order(const MessageCallback& fn) const {
    struct Item {
      std::uint64_t start;
      RecordHead head;
    };
    std::vector<Item> items;
    for (std::uint64_t pos = data_begin; pos < data_end;) {
      const RecordHead h = read_head(pos, data_end);
      const auto op = static_cast<Opcode>(h.op);
      if (op == Opcode::data_end || op == Opcode::footer) break;
      if (op == Opcode::chunk || op == Opcode::message) {
        // Chunk: message_start_time is its first field; Message: log_time follows 6 bytes of ids.
        const std::uint64_t at = op == Opcode::chunk ? 0 : 6;
        if (h.length < at + 8) throw McapError(h.offset, opcode_name(h.op) + " record too short for its times");
        std::uint8_t t[8];
        src->read(h.content() + at, t);
        items.push_back({load_u64(t), h});
      }
      pos = h.end();
    }
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.start < b.start; });

    struct Pending {
      std::uint64_t log_time;
      std::uint64_t file_offset;  // ties: earlier record first ...
      std::uint32_t index;        // ... then earlier in the chunk
      std::shared_ptr<const DecodedChunk> chunk;
      bool operator>(const Pending& o) const {
        if (log_time != o.log_time) return log_time > o.log_time;
        if (file_offset != o.file_offset) return file_offset > o.file_offset;
        return index > o.index;
      }
    };
    std::priority_queue<Pending, std::vector<Pending>, std::greater<>> heap;
    std::size_t next = 0;
    while (next < items.size() || !heap.empty()) {
      // Every message of a chunk not yet opened is at or after its start time, so the heap's
      // minimum is final once the next chunk starts later than it (a k-way merge).
      while (next < items.size() && (heap.empty() || items[next].start <= heap.top().log_time)) {
        const RecordHead& h = items[next].head;
        auto d = std::make_shared<DecodedChunk>();
        if (h.op == static_cast<std::uint8_t>(Opcode::chunk)) {
          *d = load_chunk(h, src->read(h.content(), h.length));
        } else {
          d->storage = src->read(h.content(), h.length);
          ByteCursor c(d->storage, Origin{h.content(), false}, "Message");
          d->messages.push_back(parse_message(c));
          check_channel(d->messages.back(), h.offset);
        }
        for (std::uint32_t i = 0; i < d->messages.size(); ++i) {
          heap.push({d->messages[i].log_time_ns, h.offset, i, d});
        }
        ++next;
      }
      if (heap.empty()) continue;
      const Pending p = heap.top();
      heap.pop();
      fn(p.chunk->messages[p.index]);
    }
  }
};

McapReader::McapReader(const std::filesystem::path& path, ReaderOptions options)
    : s_(std::make_unique<State>()) {
  s_->src = open_file_source(path);
  s_->opt = options;
  s_->open();
}

McapReader::McapReader(Bytes bytes, ReaderOptions options) : s_(std::make_unique<State>()) {
  s_->src = make_memory_source(std::move(bytes));
  s_->opt = options;
  s_->open();
}

McapReader::~McapReader() = default;
McapReader::McapReader(McapReader&&) noexcept = default;
McapReader& McapReader::operator=(McapReader&&) noexcept = default;

const Header& McapReader::header() const noexcept { return s_->header; }
bool McapReader::is_complete() const noexcept { return s_->complete; }
bool McapReader::has_summary() const noexcept { return s_->summary; }
std::uint64_t McapReader::file_size() const noexcept { return s_->src->size(); }
std::uint64_t McapReader::data_end() const noexcept { return s_->data_end; }
const std::string& McapReader::damage() const noexcept { return s_->damage; }
const std::map<std::uint16_t, Schema>& McapReader::schemas() const noexcept { return s_->schemas; }
const std::map<std::uint16_t, Channel>& McapReader::channels() const noexcept { return s_->channels; }
const Statistics& McapReader::statistics() const noexcept { return s_->stats; }
const std::vector<ChunkIndex>& McapReader::chunk_indexes() const noexcept { return s_->chunk_indexes; }
const std::vector<Metadata>& McapReader::metadata() const noexcept { return s_->metadata; }

void McapReader::for_each_message(const MessageCallback& fn, ReadOrder order) const {
  if (order == ReadOrder::file) {
    s_->read_file_order(fn);
  } else {
    s_->read_log_time_order(fn);
  }
}

MessageIndex McapReader::read_message_index(std::uint64_t offset) const {
  const RecordHead h = s_->read_head(offset, s_->data_end);
  if (h.op != static_cast<std::uint8_t>(Opcode::message_index)) {
    throw McapError(offset, "expected Message Index record (opcode 0x07), found " + opcode_name(h.op));
  }
  const Bytes content = s_->src->read(h.content(), h.length);
  ByteCursor c(content, Origin{h.content(), false}, "Message Index");
  return parse_message_index(c);
}

}  // namespace flightsim::mcap
