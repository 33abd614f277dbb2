#pragma once
// A std::streambuf that gzip-compresses everything written to it into another std::ostream
// (zlib, deterministic header without a timestamp). Call finish() after the last write; the
// destructor does not flush, so an aborted write leaves a truncated (invalid) gzip stream,
// which readers reject. Not thread-safe.
#include <memory>
#include <ostream>
#include <streambuf>
#include <vector>

namespace parkmap {

class GzipOstreambuf : public std::streambuf {
 public:
  // `sink` must outlive this object. level: zlib 1 (fast) .. 9 (small).
  explicit GzipOstreambuf(std::ostream& sink, int level = 6);
  ~GzipOstreambuf() override;
  GzipOstreambuf(const GzipOstreambuf&) = delete;
  GzipOstreambuf& operator=(const GzipOstreambuf&) = delete;

  // Compresses what is buffered, writes the gzip trailer. Throws IoError on a zlib or sink
  // failure.
  void finish();

 protected:
  int_type overflow(int_type ch) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  void deflate_buffer(int flush);

  struct State;
  std::unique_ptr<State> z_;
  std::ostream& sink_;
  std::vector<char> in_, out_;
  bool finished_ = false;
};

}  // namespace parkmap
