#include "core/io/byte_source.h"

#include <zlib.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

// gzFile reads gzip and (transparently) plain files alike.
class GzFileSource final : public ByteSource {
 public:
  explicit GzFileSource(const std::string& path) : path_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw IoError(path + ": is a directory, expected a file");
    file_ = gzopen(path.c_str(), "rb");
    if (file_ == nullptr) {
      throw IoError("cannot open " + path + ": " +
                    (errno ? std::strerror(errno) : "out of memory"));
    }
    gzbuffer(file_, 1 << 17);
  }
  ~GzFileSource() override {
    if (file_ != nullptr) gzclose(file_);
  }
  GzFileSource(const GzFileSource&) = delete;
  GzFileSource& operator=(const GzFileSource&) = delete;

  size_t read(char* buf, size_t n) override {
    if (n > static_cast<size_t>(INT_MAX)) n = static_cast<size_t>(INT_MAX);
    const int got = gzread(file_, buf, static_cast<unsigned>(n));
    int err = Z_OK;
    const char* msg = gzerror(file_, &err);
    if (got < 0 || (err != Z_OK && err != Z_BUF_ERROR)) {
      if (err == Z_ERRNO) throw IoError("cannot read " + path_ + ": " + std::strerror(errno));
      throw InputError(
          Diagnostic{path_, 0, offset_, std::string("corrupt gzip data (") + msg + ")"});
    }
    // zlib reports a gzip stream that ends before its trailer as Z_BUF_ERROR at end of input
    // (zlib.h, gzread): a truncated file, not a clean end.
    if (got == 0 && err == Z_BUF_ERROR) {
      throw InputError(Diagnostic{path_, 0, offset_,
                                  "gzip data ends unexpectedly (truncated file): expected more "
                                  "compressed data and the gzip trailer"});
    }
    offset_ += got;
    return static_cast<size_t>(got);
  }
  const std::string& name() const override { return path_; }
  int64_t offset() const override { return offset_; }

 private:
  std::string path_;
  gzFile file_ = nullptr;
  int64_t offset_ = 0;
};

}  // namespace

std::unique_ptr<ByteSource> open_file_bytes(const std::string& path) {
  return std::make_unique<GzFileSource>(path);
}

}  // namespace parkmap
