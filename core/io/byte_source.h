#pragma once
// A sequential stream of bytes: a plain or gzip-compressed file (zlib reads both), or an entry
// of a zip archive (zip_entry_source.h). Readers are built on this so that every format can be
// streamed from any container. Not thread-safe.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace parkmap {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Reads up to `n` bytes into `buf` and returns how many were read; 0 only at the end.
  // Throws InputError (naming the source and the byte offset) when the data is corrupt or
  // truncated, e.g. a gzip stream that ends early; IoError when the file cannot be read.
  virtual size_t read(char* buf, size_t n) = 0;
  // The path (or "archive.zip:entry") used in messages.
  virtual const std::string& name() const = 0;
  // Bytes delivered so far (uncompressed).
  virtual int64_t offset() const = 0;
};

// Opens a plain or gzip file. Throws IoError naming the path when it cannot be opened.
std::unique_ptr<ByteSource> open_file_bytes(const std::string& path);

}  // namespace parkmap
