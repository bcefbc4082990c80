// SPDX-License-Identifier: MIT
#include "mcap/byte_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mcap/mcap_error.hpp"

namespace flightsim::mcap {
namespace {

void check_range(std::uint64_t size, std::uint64_t offset, std::uint64_t n) {
  if (offset > size || n > size - offset) {
    throw McapError(offset, "expected " + std::to_string(n) + " bytes, the file has " +
                                std::to_string(offset > size ? 0 : size - offset) + " left");
  }
}

class FileSource final : public ByteSource {
 public:
  explicit FileSource(const std::filesystem::path& path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw McapError("cannot open " + path.string() + ": " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw McapError(path.string() + " is not a regular file");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~FileSource() override { ::close(fd_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  std::uint64_t size() const noexcept override { return size_; }

  void read(std::uint64_t offset, std::span<std::uint8_t> out) const override {
    check_range(size_, offset, out.size());
    std::size_t done = 0;
    while (done < out.size()) {
      const ssize_t n = ::pread(fd_, out.data() + done, out.size() - done,
                                static_cast<off_t>(offset + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        throw McapError(offset + done, std::string("read failed: ") +
                                           (n == 0 ? "file shrank while reading" : std::strerror(errno)));
      }
      done += static_cast<std::size_t>(n);
    }
  }

 private:
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(Bytes bytes) : bytes_(std::move(bytes)) {}
  std::uint64_t size() const noexcept override { return bytes_.size(); }
  void read(std::uint64_t offset, std::span<std::uint8_t> out) const override {
    check_range(bytes_.size(), offset, out.size());
    if (!out.empty()) std::memcpy(out.data(), bytes_.data() + offset, out.size());
  }

 private:
  Bytes bytes_;
};

}  // namespace

Bytes ByteSource::read(std::uint64_t offset, std::uint64_t n) const {
  check_range(size(), offset, n);  // before allocating: n is bounded by the real size
  Bytes out(static_cast<std::size_t>(n));
  read(offset, std::span<std::uint8_t>(out));
  return out;
}

std::unique_ptr<ByteSource> open_file_source(const std::filesystem::path& path) {
  return std::make_unique<FileSource>(path);
}

std::unique_ptr<ByteSource> make_memory_source(Bytes bytes) {
  return std::make_unique<MemorySource>(std::move(bytes));
}

}  // namespace flightsim::mcap
