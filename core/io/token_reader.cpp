#include "core/io/token_reader.h"

#include <cstring>

#include "core/io/diagnostic.h"
#include "core/io/text_fields.h"

namespace parkmap {

TokenReader::TokenReader(std::unique_ptr<ByteSource> source)
    : source_(std::move(source)), buf_(size_t{1} << 18) {}

bool TokenReader::fill() {
  if (eof_) return false;
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    buf_offset_ += static_cast<int64_t>(begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  const size_t got = source_->read(buf_.data() + end_, buf_.size() - end_);
  if (got == 0) {
    eof_ = true;
    return false;
  }
  end_ += got;
  return true;
}

std::optional<std::string_view> TokenReader::next() {
  // Skip separators, refilling as needed.
  for (;;) {
    while (begin_ < end_ && is_field_space(buf_[begin_])) ++begin_;
    if (begin_ < end_) break;
    if (!fill()) return std::nullopt;
  }
  // The field ends at a separator; refill while it touches the end of the buffer.
  size_t i = begin_;
  for (;;) {
    while (i < end_ && !is_field_space(buf_[i])) ++i;
    if (i < end_ || eof_) break;
    if (i - begin_ > kMaxTokenBytes) {
      throw InputError(Diagnostic{name(), 0, buf_offset_ + static_cast<int64_t>(begin_),
                                  "field longer than " + std::to_string(kMaxTokenBytes) +
                                      " bytes: expected a table of numbers"});
    }
    // fill() moves the field to the front even when it then finds the end of the stream.
    const size_t consumed = i - begin_;
    const bool more = fill();
    i = begin_ + consumed;
    if (!more) break;
  }
  token_offset_ = buf_offset_ + static_cast<int64_t>(begin_);
  std::string_view token(buf_.data() + begin_, i - begin_);
  begin_ = i;
  return token;
}

}  // namespace parkmap
