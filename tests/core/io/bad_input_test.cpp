// Bad input through the readers, one test per row of docs/reliability.md: each gets a message
// naming the file and the line (or byte offset) and what was expected, and either the read
// continues past it (the record skipped and counted) or it stops with InputError.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/carmen_reader.h"
#include "core/io/log_open.h"
#include "core/io/native_log_reader.h"
#include "core/io/native_log_writer.h"
#include "core/io/params_json.h"
#include "core/io/victoria_park_reader.h"
#include "core/sensor/lms_commands.h"
#include "core/sensor/lms_device.h"
#include "core/sensor/lms_protocol.h"
#include "tests/core/io/log_test_helpers.h"

namespace parkmap {
namespace {

using test::LogTempDir;

std::string flaser(int n, double range, double t) {
  std::string s = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) s += " " + std::to_string(range);
  return s + " 0 0 0 0 0 0 " + std::to_string(t) + " host " + std::to_string(t) + "\n";
}

std::vector<ScanRecord> read_all(ScanSource& s) {
  std::vector<ScanRecord> out;
  while (auto r = s.next()) out.push_back(std::move(*r));
  return out;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(BadInput, TruncatedPlainLogKeepsTheCompleteRecordsAndReportsTheCutLine) {
  LogTempDir dir;
  const std::string whole = flaser(180, 2.0, 1) + flaser(180, 2.0, 2) + flaser(180, 2.0, 3);
  test::write_plain_file(dir.file("cut.log"), whole.substr(0, whole.size() - 500));
  CarmenReader r(dir.file("cut.log"));
  EXPECT_EQ(read_all(r).size(), 2u);
  ASSERT_EQ(r.stats().skipped, 1);
  const Diagnostic& d = r.stats().diagnostics[0];
  EXPECT_EQ(d.file, dir.file("cut.log"));
  EXPECT_EQ(d.line, 3);
  EXPECT_TRUE(contains(d.message, "expected 191 fields")) << d.message;
}

TEST(BadInput, TruncatedGzipDeliversTheRecordsBeforeTheCutThenStopsWithFileAndLine) {
  LogTempDir dir;
  std::string text;
  for (int i = 0; i < 400; ++i) text += flaser(180, 2.0 + 0.001 * i, i);
  test::write_gzip_file(dir.file("full.gz"), text);
  const std::string gz = test::read_binary_file(dir.file("full.gz"));
  test::write_plain_file(dir.file("cut.gz"), gz.substr(0, gz.size() / 2));
  CarmenReader r(dir.file("cut.gz"));
  int records = 0;
  try {
    while (r.next()) ++records;
    FAIL() << "a cut gzip file must not end silently";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, dir.file("cut.gz"));
    EXPECT_EQ(e.diagnostic.line, r.stats().lines + 1);
    EXPECT_TRUE(contains(e.what(), "truncated")) << e.what();
  }
  EXPECT_GT(records, 0);
  EXPECT_LT(records, 400);
}

TEST(BadInput, BinaryGarbageFileIsAnUnknownFormatNamingTheFile) {
  LogTempDir dir;
  std::string garbage;
  for (int i = 0; i < 4096; ++i) garbage += static_cast<char>((i * 7919 + 13) % 256);
  test::write_plain_file(dir.file("garbage.bin"), garbage);
  try {
    open_log(dir.file("garbage.bin"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, dir.file("garbage.bin"));
    EXPECT_TRUE(contains(e.what(), "unknown log format")) << e.what();
  }
}

TEST(BadInput, BinaryGarbageLinesInsideACarmenLogAreSkippedWithTheirLine) {
  LogTempDir dir;
  const std::string junk = std::string("\x7f\x01\xfe\xff ELF \x80\x90", 12) + "\n";
  test::write_plain_file(dir.file("junk.log"), flaser(180, 2.0, 1) + junk + "flaser 1 2\n" +
                                                   flaser(180, 2.0, 2) + "NEFF 3\n");
  CarmenReader r(dir.file("junk.log"));
  EXPECT_EQ(read_all(r).size(), 2u);
  ASSERT_EQ(r.stats().skipped, 2);
  EXPECT_EQ(r.stats().ignored, 1);  // NEFF: a well-formed message this reader does not use
  EXPECT_EQ(r.stats().diagnostics[0].line, 2);
  EXPECT_EQ(r.stats().diagnostics[1].line, 3);
  EXPECT_TRUE(contains(r.stats().diagnostics[0].message, "expected a CARMEN message"))
      << r.stats().diagnostics[0].message;
}

TEST(BadInput, LineLongerThanTheLimitStopsWithFileAndLine) {
  // A file without line breaks (e.g. a binary blob) is not read into memory whole.
  class NoNewlines final : public ByteSource {
   public:
    size_t read(char* buf, size_t n) override {
      if (offset_ > static_cast<int64_t>(LineReader::kMaxLineBytes) + (1 << 20)) return 0;
      std::memset(buf, 'x', n);
      offset_ += static_cast<int64_t>(n);
      return n;
    }
    const std::string& name() const override { return name_; }
    int64_t offset() const override { return offset_; }

   private:
    std::string name_ = "blob.log";
    int64_t offset_ = 0;
  };
  CarmenReader r(std::make_unique<NoNewlines>());
  try {
    r.next();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, "blob.log");
    EXPECT_EQ(e.diagnostic.line, 1);
    EXPECT_TRUE(contains(e.what(), "line longer than 16 MiB")) << e.what();
  }
}

TEST(BadInput, NanAndInfiniteRangesSkipTheLineNegativeRangesAreInvalidBeams) {
  LogTempDir dir;
  std::string nan_line = flaser(4, 2.0, 1), inf_line = flaser(4, 2.0, 2);
  nan_line.replace(nan_line.find("2.000000"), 8, "nan");
  inf_line.replace(inf_line.find("2.000000"), 8, "-inf");
  std::string neg = flaser(4, 2.0, 3);
  neg.replace(neg.find("2.000000"), 8, "-1.5");
  test::write_plain_file(dir.file("nan.log"), nan_line + inf_line + neg);
  CarmenReader r(dir.file("nan.log"));
  const auto recs = read_all(r);
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_FALSE(recs[0].scan.is_valid(0));
  EXPECT_TRUE(recs[0].scan.is_valid(1));
  ASSERT_EQ(r.stats().skipped, 2);
  EXPECT_EQ(r.stats().diagnostics[0].to_string(),
            dir.file("nan.log") + ":1: range 1 of 4 is 'nan', expected a number (metres)");
  EXPECT_EQ(r.stats().diagnostics[1].line, 2);
}

TEST(BadInput, VictoriaParkNanRangeSkipsTheRecordWithItsByteOffset) {
  LogTempDir dir;
  std::string rec1 = "1.5", rec2 = "1.7";
  for (int i = 0; i < 361; ++i) {
    rec1 += i == 3 ? "\tnan" : "\t5";
    rec2 += "\t6";
  }
  test::write_plain_file(dir.file("LASER.txt"), rec1 + "\t" + rec2 + "\n");
  test::write_plain_file(dir.file("DRS.txt"), "1.0 1.0 0.0\n");
  VictoriaParkReader r(dir.path().string());
  const auto recs = read_all(r);
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_DOUBLE_EQ(recs[0].scan.t_s, 1.7);
  ASSERT_EQ(r.stats().skipped, 1);
  EXPECT_EQ(r.stats().diagnostics[0].byte_offset, 0);
  EXPECT_TRUE(contains(r.stats().diagnostics[0].to_string(),
                       "LASER.txt @byte 0: record of 362 "
                       "numbers: range 3 is 'nan'"))
      << r.stats().diagnostics[0].to_string();
}

TEST(BadInput, BeamCountsThatChangeMidLogGiveEachScanItsOwnGeometry) {
  LogTempDir dir;
  test::write_plain_file(dir.file("mixed.log"), flaser(180, 2, 1) + flaser(361, 2, 2) +
                                                    flaser(181, 2, 3) + flaser(180, 2, 4));
  CarmenReader r(dir.file("mixed.log"));
  const auto recs = read_all(r);
  ASSERT_EQ(recs.size(), 4u);
  const std::vector<int> beams = {180, 361, 181, 180};
  const std::vector<double> step_deg = {1.0, 0.5, 1.0, 1.0};
  for (size_t i = 0; i < recs.size(); ++i) {
    EXPECT_EQ(recs[i].scan.size(), beams[i]);
    EXPECT_EQ(recs[i].scan.valid.size(), recs[i].scan.ranges_m.size());
    EXPECT_NEAR(recs[i].scan.angle_increment_rad * 180.0 / kPi, step_deg[i], 1e-9) << i;
  }
  EXPECT_EQ(r.stats().skipped, 0);
}

TEST(BadInput, NativeRecordingTimesGoingBackwardsAreMadeIncreasingAndCounted) {
  // A host clock that steps back: scans received at 1.0, 0.5 and 2.0 s.
  const lms::LmsVariant v{100, 100};
  lms::LmsDevice dev;
  dev.receive(lms::encode_telegram(lms::kAddressToDevice, lms::request_variant(v)));
  LaserScan scan;
  scan.angle_min_rad = v.angle_min_rad();
  scan.angle_increment_rad = v.resolution_rad();
  scan.max_range_m = 81.83;
  scan.ranges_m.assign(static_cast<size_t>(v.beam_count()), 2.0f);
  scan.mark_valid_by_range();
  std::ostringstream text;
  NativeLogWriter w(text);
  w.session(0.0, NativeSession{v, lms::LmsUnits::kCm, 0, 38400, ""});
  for (const double t : {1.0, 0.5, 2.0}) w.telegram(t, dev.scan_telegrams(scan, false)[0]);
  w.close();
  LogTempDir dir;
  test::write_plain_file(dir.file("back.lms"), text.str());
  NativeLogReader r(dir.file("back.lms"));
  const auto recs = read_all(r);
  ASSERT_EQ(recs.size(), 3u);
  EXPECT_DOUBLE_EQ(recs[0].scan.t_s, 1.0);
  EXPECT_DOUBLE_EQ(recs[1].scan.t_s, 1.0 + NativeLogReader::kSynthesizedPeriodS);
  EXPECT_DOUBLE_EQ(recs[2].scan.t_s, 2.0);
  EXPECT_EQ(r.stats().synthesized_timestamps, 1);
}

TEST(BadInput, ParamsOfTheWrongTypeOrOutOfRangeAreAllReportedByName) {
  LogTempDir dir;
  test::write_plain_file(dir.file("p.json"),
                         R"({"vehicle": {"length_m": "long", "width_m": -3},
                             "slam": {"particles": 2.5}, "colour": "red"})");
  try {
    load_params_file(dir.file("p.json"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(contains(m, dir.file("p.json"))) << m;
    EXPECT_TRUE(contains(m, "vehicle.length_m: expected a number, got string \"long\"")) << m;
    EXPECT_TRUE(contains(m, "vehicle.width_m: -3 is out of range")) << m;
    EXPECT_TRUE(contains(m, "slam.particles: expected an integer, got number 2.5")) << m;
    EXPECT_TRUE(contains(m, "colour: unknown key")) << m;
  }
}

TEST(BadInput, ParamsThatAreNotJsonGiveTheByteOffset) {
  LogTempDir dir;
  test::write_plain_file(dir.file("p.json"), "{\"vehicle\": {\"length_m\": 4.5,\n");
  try {
    load_params_file(dir.file("p.json"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, dir.file("p.json"));
    EXPECT_GE(e.diagnostic.byte_offset, 28);
    EXPECT_TRUE(contains(e.what(), "invalid JSON")) << e.what();
  }
}

// A log generated on the fly (never stored) streams through the reader in bounded memory.
class GeneratedCarmen final : public ByteSource {
 public:
  explicit GeneratedCarmen(int64_t bytes) : limit_(bytes) {}
  size_t read(char* buf, size_t n) override {
    size_t done = 0;
    while (done < n && offset_ < limit_) {
      if (pos_ == line_.size()) {
        line_ = flaser(180, 2.0 + 0.001 * static_cast<double>(k_ % 100), static_cast<double>(k_));
        ++k_;
        pos_ = 0;
      }
      const size_t take =
          std::min({n - done, line_.size() - pos_, static_cast<size_t>(limit_ - offset_)});
      std::memcpy(buf + done, line_.data() + pos_, take);
      pos_ += take;
      done += take;
      offset_ += static_cast<int64_t>(take);
    }
    return done;
  }
  const std::string& name() const override { return name_; }
  int64_t offset() const override { return offset_; }

 private:
  int64_t limit_;
  int64_t offset_ = 0;
  int64_t k_ = 0;
  std::string line_;
  size_t pos_ = 0;
  std::string name_ = "generated.log";
};

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

TEST(BadInput, AHugeLogStreamsInBoundedMemory) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "sanitizer allocators keep freed memory in quarantine";
#endif
  constexpr int64_t kBytes = int64_t{64} << 20;  // 64 MB, about 37,000 scans
  const long before = peak_rss_kb();
  CarmenReader r(std::make_unique<GeneratedCarmen>(kBytes));
  int64_t n = 0;
  while (r.next()) ++n;
  EXPECT_GT(n, 30000);
  EXPECT_EQ(r.stats().skipped, 1);  // the last line, cut at kBytes
  // The reader keeps one 256 KiB line buffer and one record: a few MiB at most, not 64.
  EXPECT_LT(peak_rss_kb() - before, 8 * 1024) << "KiB of growth reading " << kBytes << " bytes";
}

}  // namespace
}  // namespace parkmap
