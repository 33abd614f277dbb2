#pragma once
// Reads whitespace-separated fields from a ByteSource through a fixed buffer, ignoring line
// structure: for formats without line breaks (Victoria Park's LASER.txt is one 15 MB "line").
// Not thread-safe.
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "core/io/byte_source.h"

namespace parkmap {

class TokenReader {
 public:
  static constexpr size_t kMaxTokenBytes = 4096;

  explicit TokenReader(std::unique_ptr<ByteSource> source);

  // The next field, or nullopt at the end; valid until the next call. Throws InputError when
  // the stream is corrupt or a field is longer than kMaxTokenBytes (not a text table).
  std::optional<std::string_view> next();

  // Byte offset of the field last returned (uncompressed stream).
  int64_t offset() const { return token_offset_; }
  const std::string& name() const { return source_->name(); }

 private:
  bool fill();

  std::unique_ptr<ByteSource> source_;
  std::vector<char> buf_;
  size_t begin_ = 0, end_ = 0;
  int64_t buf_offset_ = 0;  // stream offset of buf_[0]
  int64_t token_offset_ = -1;
  bool eof_ = false;
};

}  // namespace parkmap
