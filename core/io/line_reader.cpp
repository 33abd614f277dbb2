#include "core/io/line_reader.h"

#include <cstring>

#include "core/io/diagnostic.h"

namespace parkmap {

LineReader::LineReader(const std::string& path) : LineReader(open_file_bytes(path)) {}

LineReader::LineReader(std::unique_ptr<ByteSource> source)
    : source_(std::move(source)), buf_(size_t{1} << 18) {}

bool LineReader::fill() {
  if (eof_) return false;
  // Move the partial line to the front, growing the buffer only for very long lines.
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buf_.size()) {
    if (buf_.size() >= kMaxLineBytes) {
      throw InputError(Diagnostic{name(), line_ + 1, -1,
                                  "line longer than " + std::to_string(kMaxLineBytes >> 20) +
                                      " MiB: expected a text file with line breaks"});
    }
    buf_.resize(buf_.size() * 2);
  }
  size_t got = 0;
  try {
    got = source_->read(buf_.data() + end_, buf_.size() - end_);
  } catch (const InputError& e) {
    Diagnostic d = e.diagnostic;
    if (d.file.empty()) d = Diagnostic{name(), 0, -1, e.what()};
    d.line = line_ + 1;  // the line being read when the stream broke
    throw InputError(d);
  }
  if (got == 0) {
    eof_ = true;
    return false;
  }
  end_ += got;
  return true;
}

std::optional<std::string_view> LineReader::next() {
  for (;;) {
    const size_t from = begin_ + scan_;
    const void* nl = from < end_ ? std::memchr(buf_.data() + from, '\n', end_ - from) : nullptr;
    if (nl != nullptr || (eof_ && begin_ < end_)) {
      const size_t stop =
          nl != nullptr ? static_cast<size_t>(static_cast<const char*>(nl) - buf_.data()) : end_;
      size_t len = stop - begin_;
      if (len > 0 && buf_[begin_ + len - 1] == '\r') --len;
      std::string_view line(buf_.data() + begin_, len);
      begin_ = nl != nullptr ? stop + 1 : end_;
      scan_ = 0;
      ++line_;
      return line;
    }
    if (eof_) return std::nullopt;
    scan_ = end_ - begin_;
    fill();
  }
}

}  // namespace parkmap
