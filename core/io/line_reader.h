#pragma once
// Reads a text stream line by line through a fixed buffer (never the whole file): plain or
// gzip files, or any ByteSource. Line breaks "\n" and "\r\n" are accepted. Not thread-safe.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/byte_source.h"

namespace parkmap {

class LineReader {
 public:
  // Lines longer than this are bad input (a binary file, or a format without line breaks).
  static constexpr size_t kMaxLineBytes = size_t{16} << 20;

  // Throws IoError when the file cannot be opened.
  explicit LineReader(const std::string& path);
  explicit LineReader(std::unique_ptr<ByteSource> source);

  // The next line without its line break, or nullopt at the end. The view stays valid until
  // the next call. Throws InputError naming the file and line when the stream is corrupt or
  // truncated (e.g. a cut gzip file) or a line exceeds kMaxLineBytes.
  std::optional<std::string_view> next();

  // 1-based number of the line last returned (0 before the first).
  int64_t line_number() const { return line_; }
  const std::string& name() const { return source_->name(); }

 private:
  bool fill();  // reads more bytes after end_; false at the end of the stream

  std::unique_ptr<ByteSource> source_;
  std::vector<char> buf_;
  size_t begin_ = 0;  // start of the unread data
  size_t end_ = 0;    // end of the valid data
  size_t scan_ = 0;   // bytes before this (from begin_) contain no '\n'
  bool eof_ = false;
  int64_t line_ = 0;
};

}  // namespace parkmap
