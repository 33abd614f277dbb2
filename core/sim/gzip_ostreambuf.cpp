#include "core/sim/gzip_ostreambuf.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>

#include "core/io/diagnostic.h"

namespace parkmap {

struct GzipOstreambuf::State {
  z_stream s{};
};

GzipOstreambuf::GzipOstreambuf(std::ostream& sink, int level)
    : z_(std::make_unique<State>()), sink_(sink), in_(1 << 16), out_(1 << 16) {
  // windowBits 15 + 16: a gzip (not zlib) wrapper; zlib writes mtime 0, so output is
  // byte-for-byte reproducible.
  if (deflateInit2(&z_->s, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw IoError("gzip: cannot initialise zlib");
  }
  setp(in_.data(), in_.data() + in_.size());
}

GzipOstreambuf::~GzipOstreambuf() { deflateEnd(&z_->s); }

void GzipOstreambuf::deflate_buffer(int flush) {
  z_stream& s = z_->s;
  s.next_in = reinterpret_cast<Bytef*>(pbase());
  s.avail_in = static_cast<uInt>(pptr() - pbase());
  int rc = Z_OK;
  do {
    s.next_out = reinterpret_cast<Bytef*>(out_.data());
    s.avail_out = static_cast<uInt>(out_.size());
    rc = deflate(&s, flush);
    if (rc == Z_STREAM_ERROR) throw IoError("gzip: zlib deflate failed");
    const auto produced = static_cast<std::streamsize>(out_.size() - s.avail_out);
    if (produced > 0 && !sink_.write(out_.data(), produced)) throw IoError("gzip: write failed");
  } while (s.avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
  setp(in_.data(), in_.data() + in_.size());
}

GzipOstreambuf::int_type GzipOstreambuf::overflow(int_type ch) {
  if (finished_) return traits_type::eof();
  deflate_buffer(Z_NO_FLUSH);
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
  }
  return traits_type::not_eof(ch);
}

std::streamsize GzipOstreambuf::xsputn(const char* s, std::streamsize n) {
  std::streamsize done = 0;
  while (done < n) {
    if (pptr() == epptr() &&
        traits_type::eq_int_type(overflow(traits_type::eof()), traits_type::eof())) {
      break;
    }
    const std::streamsize room = epptr() - pptr();
    const std::streamsize chunk = std::min(room, n - done);
    std::memcpy(pptr(), s + done, static_cast<size_t>(chunk));
    pbump(static_cast<int>(chunk));
    done += chunk;
  }
  return done;
}

int GzipOstreambuf::sync() { return 0; }  // compressed data is flushed by finish()

void GzipOstreambuf::finish() {
  if (finished_) return;
  deflate_buffer(Z_FINISH);
  finished_ = true;
}

}  // namespace parkmap
