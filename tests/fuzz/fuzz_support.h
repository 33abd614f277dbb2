#pragma once
// Plumbing shared by the fuzz targets (fuzz_targets.h) and their regression test
// (tests/core/io/fuzz_regressions_test.cpp): invariant checks that fail loudly, an in-memory
// ByteSource that hands out its bytes in small chunks, and scratch files for the readers that
// open a path. Test code only; not thread-safe (libFuzzer runs one input at a time).
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/io/byte_source.h"
#include "core/io/diagnostic.h"

namespace parkmap::fuzz {

using Bytes = std::span<const uint8_t>;

// A broken invariant: a reader produced output its own contract rules out. The fuzzer turns
// it into a crash report; the regression test into a test failure.
class CheckFailure : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

inline void check(bool ok, const char* what) {
  if (!ok) throw CheckFailure(what);
}

inline std::string_view as_text(Bytes b) {
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

// Serves `data` (not owned; must outlive the source) in reads of at most `chunk` bytes, so the
// readers' refill paths run on every short input.
class ChunkedMemorySource final : public ByteSource {
 public:
  ChunkedMemorySource(std::string_view data, size_t chunk, std::string name = "memory")
      : data_(data), chunk_(std::max<size_t>(chunk, 1)), name_(std::move(name)) {}

  size_t read(char* buf, size_t n) override {
    const size_t take = std::min({n, chunk_, data_.size() - pos_});
    std::memcpy(buf, data_.data() + pos_, take);
    pos_ += take;
    return take;
  }
  const std::string& name() const override { return name_; }
  int64_t offset() const override { return static_cast<int64_t>(pos_); }

 private:
  std::string_view data_;
  size_t pos_ = 0;
  size_t chunk_;
  std::string name_;
};

// An anonymous in-memory file (memfd) reachable by path (/proc/self/fd/N), rewritten for each
// input: the readers open it like any log, gzip detection included.
class ScratchFile {
 public:
  ScratchFile() : fd_(::memfd_create("parkmap-fuzz", 0)) {
    if (fd_ < 0) throw std::runtime_error("memfd_create failed");
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  ~ScratchFile() { ::close(fd_); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  // Replaces the content with `data`; returns the path.
  const std::string& write(std::string_view data) {
    if (::ftruncate(fd_, 0) != 0) throw std::runtime_error("ftruncate failed");
    size_t done = 0;
    while (done < data.size()) {
      const ssize_t n =
          ::pwrite(fd_, data.data() + done, data.size() - done, static_cast<off_t>(done));
      if (n <= 0) throw std::runtime_error("pwrite failed");
      done += static_cast<size_t>(n);
    }
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  int fd_;
  std::string path_;
};

// A private folder under the temp dir (for readers that open named files in a folder),
// removed with its content on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "parkmap-fuzz-XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  void write(const std::string& name, std::string_view data) const {
    std::ofstream out(path_ / name, std::ios::binary | std::ios::trunc);
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    if (!out) throw std::runtime_error("cannot write scratch file " + name);
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace parkmap::fuzz
