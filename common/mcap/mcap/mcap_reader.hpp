// SPDX-License-Identifier: MIT
#pragma once
// Reads MCAP files: the summary when the file has one (else one scan of the data section),
// messages in file order or in log-time order. Malformed input of any kind (not MCAP, cut
// short, corrupted) raises McapError naming the byte offset and what was expected there.
#include <filesystem>
#include <functional>
#include <memory>

#include "mcap/byte_source.hpp"
#include "mcap/mcap_error.hpp"
#include "mcap/mcap_records.hpp"

namespace flightsim::mcap {

struct ReaderOptions {
  // For a file without a usable summary (a recording cut short): stop quietly before the first
  // incomplete or damaged record instead of throwing; damage() tells where and why.
  bool tolerate_truncation = false;
  bool verify_crc = true;  // chunk, data-section and summary CRCs (a stored 0 means "none")
};

enum class ReadOrder { file, log_time };

using MessageCallback = std::function<void(const MessageView&)>;

class McapReader {
 public:
  explicit McapReader(const std::filesystem::path& path, ReaderOptions options = {});
  explicit McapReader(Bytes bytes, ReaderOptions options = {});
  ~McapReader();
  McapReader(McapReader&&) noexcept;
  McapReader& operator=(McapReader&&) noexcept;

  [[nodiscard]] const Header& header() const noexcept;
  [[nodiscard]] bool is_complete() const noexcept;  // Footer and trailing magic present
  [[nodiscard]] bool has_summary() const noexcept;  // summary section read (else scanned)
  [[nodiscard]] std::uint64_t file_size() const noexcept;
  // End of the data section that is read: Data End, or where a tolerant scan stopped.
  [[nodiscard]] std::uint64_t data_end() const noexcept;
  // Empty, or why a tolerant scan stopped before the end of the file.
  [[nodiscard]] const std::string& damage() const noexcept;

  [[nodiscard]] const std::map<std::uint16_t, Schema>& schemas() const noexcept;
  [[nodiscard]] const std::map<std::uint16_t, Channel>& channels() const noexcept;
  [[nodiscard]] const Statistics& statistics() const noexcept;
  // From the summary, or rebuilt by the scan of a file without one.
  [[nodiscard]] const std::vector<ChunkIndex>& chunk_indexes() const noexcept;
  [[nodiscard]] const std::vector<Metadata>& metadata() const noexcept;

  // Calls `fn` for every message. Log-time order is stable: equal times keep file order.
  void for_each_message(const MessageCallback& fn, ReadOrder order = ReadOrder::file) const;
  // The Message Index record at a file offset (from ChunkIndex::message_index_offsets).
  [[nodiscard]] MessageIndex read_message_index(std::uint64_t offset) const;

  struct State;

 private:
  std::unique_ptr<State> s_;
};

}  // namespace flightsim::mcap
