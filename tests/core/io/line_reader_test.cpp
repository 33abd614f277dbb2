#include "core/io/line_reader.h"

#include <gtest/gtest.h>

#include "core/io/diagnostic.h"
#include "tests/core/io/log_test_helpers.h"

namespace parkmap {
namespace {

using test::LogTempDir;

std::vector<std::string> all_lines(LineReader& r) {
  std::vector<std::string> out;
  while (auto l = r.next()) out.emplace_back(*l);
  return out;
}

TEST(LineReader, PlainTextWithMixedLineBreaksAndNoFinalNewline) {
  LogTempDir dir;
  test::write_plain_file(dir.file("a.txt"), "one\ntwo\r\n\nlast");
  LineReader r(dir.file("a.txt"));
  EXPECT_EQ(all_lines(r), (std::vector<std::string>{"one", "two", "", "last"}));
  EXPECT_EQ(r.line_number(), 4);
  EXPECT_FALSE(r.next().has_value());
}

TEST(LineReader, GzipGivesTheSameLinesAsPlainText) {
  LogTempDir dir;
  std::string text;
  for (int i = 0; i < 50000; ++i) text += "line " + std::to_string(i) + "\n";
  test::write_gzip_file(dir.file("a.gz"), text);
  LineReader r(dir.file("a.gz"));
  const auto lines = all_lines(r);
  ASSERT_EQ(lines.size(), 50000u);
  EXPECT_EQ(lines[0], "line 0");
  EXPECT_EQ(lines[49999], "line 49999");
}

TEST(LineReader, LinesLongerThanTheBufferAreReturnedWhole) {
  LogTempDir dir;
  const std::string longline(700000, 'x');  // > the 256 KiB initial buffer
  test::write_plain_file(dir.file("long.txt"), "a\n" + longline + "\nb\n");
  LineReader r(dir.file("long.txt"));
  EXPECT_EQ(all_lines(r), (std::vector<std::string>{"a", longline, "b"}));
}

TEST(LineReader, TruncatedGzipIsAnInputErrorNamingFileAndLine) {
  LogTempDir dir;
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "ODOM " + std::to_string(i) + " 0 0 0 0 0 1.0 host 1.0\n";
  test::write_gzip_file(dir.file("full.gz"), text);
  const std::string bytes = test::read_binary_file(dir.file("full.gz"));
  test::write_plain_file(dir.file("cut.gz"), bytes.substr(0, bytes.size() / 2));
  LineReader r(dir.file("cut.gz"));
  int64_t lines = 0;
  try {
    while (r.next()) ++lines;
    FAIL() << "a truncated gzip file must not end silently";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, dir.file("cut.gz"));
    EXPECT_EQ(e.diagnostic.line, lines + 1);
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  EXPECT_GT(lines, 0);
  EXPECT_LT(lines, 20000);
}

TEST(LineReader, GzipCutAnywhereIsAnErrorNotASilentEnd) {
  LogTempDir dir;
  std::string text;
  for (int i = 0; i < 3000; ++i) text += "PARAM p" + std::to_string(i) + " 1 nohost 0\n";
  test::write_gzip_file(dir.file("full.gz"), text);
  const std::string bytes = test::read_binary_file(dir.file("full.gz"));
  // Inside the header, inside the data, and with only the 8-byte trailer (CRC, size) missing.
  for (size_t cut : {size_t{5}, bytes.size() / 3, bytes.size() - 8, bytes.size() - 1}) {
    test::write_plain_file(dir.file("cut.gz"), bytes.substr(0, cut));
    LineReader r(dir.file("cut.gz"));
    EXPECT_THROW(
        {
          while (r.next()) {
          }
        },
        InputError)
        << "cut at byte " << cut << " of " << bytes.size();
  }
}

TEST(LineReader, CorruptGzipIsAnInputError) {
  LogTempDir dir;
  std::string text(100000, 'a');
  test::write_gzip_file(dir.file("ok.gz"), text);
  std::string bytes = test::read_binary_file(dir.file("ok.gz"));
  for (size_t i = 20; i < 40; ++i) bytes[i] = static_cast<char>(bytes[i] ^ 0x5a);
  test::write_plain_file(dir.file("bad.gz"), bytes);
  LineReader r(dir.file("bad.gz"));
  EXPECT_THROW(
      {
        while (r.next()) {
        }
      },
      InputError);
}

TEST(LineReader, MissingFileIsAnIoErrorNamingThePath) {
  try {
    LineReader r("/nonexistent/parkmap/x.log");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/parkmap/x.log"), std::string::npos);
  }
}

}  // namespace
}  // namespace parkmap
