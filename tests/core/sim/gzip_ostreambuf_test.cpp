#include "core/sim/gzip_ostreambuf.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <sstream>
#include <string>

namespace parkmap {
namespace {

std::string gunzip(const std::string& in) {
  z_stream s{};
  EXPECT_EQ(inflateInit2(&s, 15 + 16), Z_OK);
  std::string out;
  char buf[4096];
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  s.avail_in = static_cast<uInt>(in.size());
  int rc = Z_OK;
  while (rc == Z_OK) {
    s.next_out = reinterpret_cast<Bytef*>(buf);
    s.avail_out = sizeof buf;
    rc = inflate(&s, Z_NO_FLUSH);
    out.append(buf, sizeof buf - s.avail_out);
  }
  EXPECT_EQ(rc, Z_STREAM_END);
  inflateEnd(&s);
  return out;
}

TEST(GzipOstreambuf, CompressesToAGzipStreamThatInflatesBack) {
  std::string text;
  for (int i = 0; i < 50000; ++i) text += "ROBOTLASER1 " + std::to_string(i * 7919 % 10007) + "\n";
  std::ostringstream sink;
  {
    GzipOstreambuf gz(sink);
    std::ostream out(&gz);
    out << text.substr(0, 1000);
    out.write(text.data() + 1000, static_cast<std::streamsize>(text.size() - 1000));
    gz.finish();
  }
  const std::string z = sink.str();
  EXPECT_EQ(z.substr(0, 2), "\x1f\x8b");
  EXPECT_LT(z.size(), text.size() / 3);
  EXPECT_EQ(gunzip(z), text);
  // Deterministic: no timestamp in the header.
  std::ostringstream again;
  {
    GzipOstreambuf gz(again);
    std::ostream out(&gz);
    out << text;
    gz.finish();
  }
  EXPECT_EQ(again.str(), z);
}

TEST(GzipOstreambuf, EmptyInputIsAValidEmptyGzip) {
  std::ostringstream sink;
  GzipOstreambuf gz(sink);
  gz.finish();
  EXPECT_EQ(gunzip(sink.str()), "");
}

}  // namespace
}  // namespace parkmap
