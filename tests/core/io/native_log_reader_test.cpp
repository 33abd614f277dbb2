#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/log_open.h"
#include "core/io/native_log_reader.h"
#include "core/io/native_log_writer.h"
#include "core/sensor/lms_device.h"
#include "core/sensor/lms_protocol.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

class NativeLogReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("parkmap_native_reader_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    const auto p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  fs::path dir_;
};

// Scans with ranges on the cm grid, so they survive encoding exactly.
LaserScan grid_scan(const lms::LmsVariant& v, int k) {
  LaserScan s;
  s.angle_min_rad = v.angle_min_rad();
  s.angle_increment_rad = v.resolution_rad();
  s.max_range_m = 81.83;
  for (int i = 0; i < v.beam_count(); ++i) {
    s.ranges_m.push_back(static_cast<float>((100 + (i * 13 + k * 7) % 5000) * 0.01));
  }
  s.mark_valid_by_range();
  s.valid[static_cast<size_t>(k)] = 0;
  return s;
}

// A recording of a device in variant v streaming `n` scans (interlaced), with odometry.
std::string recording(const lms::LmsVariant& v, int n, bool interlaced,
                      std::vector<LaserScan>* sent = nullptr) {
  lms::LmsDevice dev;
  dev.receive(lms::encode_telegram(lms::kAddressToDevice, lms::request_variant(v)));
  std::ostringstream out;
  NativeLogWriter w(out);
  w.session(0.0, NativeSession{v, lms::LmsUnits::kCm, 0, 500000, "/dev/pts/9"});
  for (int k = 0; k < n; ++k) {
    const LaserScan s = grid_scan(v, k);
    if (sent) sent->push_back(s);
    w.odometry(0.1 * k, Pose2(0.5 * k, 0.0, 0.01 * k));
    for (const auto& f : dev.scan_telegrams(s, interlaced)) w.telegram(0.1 * k + 0.05, f);
  }
  w.close();
  return out.str();
}

TEST_F(NativeLogReaderTest, ReplaysTheRecordedScansAndOdometry) {
  for (const bool interlaced : {false, true}) {
    const lms::LmsVariant v{180, 50};
    std::vector<LaserScan> sent;
    const auto path = file("rec.lms", recording(v, 6, interlaced, &sent));
    NativeLogReader r(path);
    for (int k = 0; k < 6; ++k) {
      const auto rec = r.next();
      ASSERT_TRUE(rec) << k;
      EXPECT_DOUBLE_EQ(rec->scan.t_s, 0.1 * k + 0.05);
      ASSERT_EQ(rec->scan.size(), 361);
      for (int i = 0; i < 361; ++i) {
        ASSERT_EQ(rec->scan.is_valid(i), sent[k].is_valid(i)) << k << " " << i;
        if (sent[k].is_valid(i)) {
          EXPECT_NEAR(rec->scan.ranges_m[i], sent[k].ranges_m[i], 1e-6);
        }
      }
      ASSERT_TRUE(rec->odometry);
      EXPECT_DOUBLE_EQ(rec->odometry->t_s, 0.1 * k);
      EXPECT_DOUBLE_EQ(rec->odometry->pose.x, 0.5 * k);
    }
    EXPECT_FALSE(r.next());
    EXPECT_EQ(r.stats().records, 6);
    EXPECT_EQ(r.stats().skipped, 0);
    EXPECT_EQ(r.session().variant, v);
    EXPECT_EQ(r.session().port, "/dev/pts/9");
  }
}

// Live recordings stamp telegrams with the time of the serial read that brought them, so the
// scans of one read share a time. That is not a log without times: the recorded times are used
// again from the next read on (before the fix, every later scan got a made-up 75 Hz time and
// drifted from its receive time: 0.1-0.7 s in the studio's live test under load).
TEST_F(NativeLogReaderTest, ScansReceivedInOneReadKeepTheLaterReceiveTimes) {
  const lms::LmsVariant v{180, 50};
  lms::LmsDevice dev;
  dev.receive(lms::encode_telegram(lms::kAddressToDevice, lms::request_variant(v)));
  std::ostringstream out;
  NativeLogWriter w(out);
  w.session(0.0, NativeSession{v, lms::LmsUnits::kCm, 0, 500000, "/dev/pts/9"});
  // Scans 2, 3 and 4 arrive in one read at 0.41 s; the others 0.2 s apart.
  const std::vector<double> received = {0.01, 0.21, 0.41, 0.41, 0.41, 1.01, 1.21, 1.41};
  for (size_t k = 0; k < received.size(); ++k)
    for (const auto& f : dev.scan_telegrams(grid_scan(v, static_cast<int>(k)), false))
      w.telegram(received[k], f);
  w.close();
  NativeLogReader r(file("batched.lms", out.str()));
  std::vector<double> t;
  while (const auto rec = r.next()) t.push_back(rec->scan.t_s);
  ASSERT_EQ(t.size(), received.size());
  const double p = NativeLogReader::kSynthesizedPeriodS;
  const std::vector<double> expected = {0.01, 0.21, 0.41, 0.41 + p, 0.41 + 2 * p, 1.01, 1.21, 1.41};
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], expected[k], 1e-9) << k;
  EXPECT_EQ(r.stats().synthesized_timestamps, 2);
}

TEST_F(NativeLogReaderTest, EntriesAreTheRecordedBytes) {
  lms::LmsDevice dev;
  const auto frames = dev.scan_telegrams(grid_scan({180, 50}, 0), false);
  std::ostringstream out;
  NativeLogWriter w(out);
  w.telegram(3.0, frames[0]);
  w.close();
  NativeLogReader r(file("one.lms", out.str()));
  const auto e = r.next_entry();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->kind, NativeEntry::Kind::kTelegram);
  EXPECT_EQ(e->bytes, frames[0]);
  EXPECT_EQ(e->line, 2);
  EXPECT_FALSE(r.next_entry());
}

TEST_F(NativeLogReaderTest, MalformedLinesAreSkippedWithFileAndLine) {
  const std::string good = recording({180, 100}, 2, false);
  // Line numbers of the inserted lines: 2..8 (after the magic line).
  const std::string text =
      "PARKMAP_LMS 1\n"
      "LMS 1.0 02800\n"                // 2: odd number of hex digits
      "LMS 1.0 0200020020253509\n"     // 3: CRC mismatch
      "LMS x 0200020020253508\n"       // 4: bad time
      "ODOM 1.0 1 2\n"                 // 5: missing theta
      "SESSION 1.0 variant=180x0.3\n"  // 6: no such variant
      "FLASER 3 1 2 3\n"               // 7: unknown record
      "LMS 1.0 02zz020020253508\n"     // 8: not hex
      + good.substr(good.find('\n') + 1);
  const auto path = file("bad.lms", text);
  NativeLogReader r(path);
  int scans = 0;
  while (r.next()) ++scans;
  EXPECT_EQ(scans, 2);
  ASSERT_EQ(r.stats().skipped, 7);
  const auto& d = r.stats().diagnostics;
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(d[i].file, path);
    EXPECT_EQ(d[i].line, i + 2);
  }
  EXPECT_NE(d[0].message.find("even number of hex digits"), std::string::npos);
  EXPECT_NE(d[1].message.find("CRC mismatch"), std::string::npos);
  EXPECT_NE(d[2].message.find("expected a time"), std::string::npos);
  EXPECT_NE(d[3].message.find("ODOM t_s x_m y_m theta_rad"), std::string::npos);
  EXPECT_NE(d[4].message.find("bad variant"), std::string::npos);
  EXPECT_NE(d[5].message.find("unknown record 'FLASER'"), std::string::npos);
}

TEST_F(NativeLogReaderTest, AScanThatDoesNotFitTheSessionVariantIsSkipped) {
  // The session says 180x0.5 but the device streams 181 values (180x1).
  lms::LmsDevice dev;
  dev.receive(lms::encode_telegram(lms::kAddressToDevice, lms::request_variant({180, 100})));
  std::ostringstream out;
  NativeLogWriter w(out);
  w.session(0.0, NativeSession{{180, 50}, lms::LmsUnits::kCm, 0, 9600, ""});
  w.telegram(0.1, dev.scan_telegrams(grid_scan({180, 100}, 1), false)[0]);
  w.close();
  NativeLogReader r(file("mismatch.lms", out.str()));
  EXPECT_FALSE(r.next());
  ASSERT_EQ(r.stats().skipped, 1);
  EXPECT_NE(r.stats().diagnostics[0].message.find("variant 180x0.5 expects 361"),
            std::string::npos);
}

TEST_F(NativeLogReaderTest, VariantReplyInTheRecordingSetsTheGeometry) {
  // No SESSION line: the recorded handshake reply 0xBB says 100 x 1 deg.
  lms::LmsDevice dev;
  const auto reply =
      dev.receive(lms::encode_telegram(lms::kAddressToDevice, lms::request_variant({100, 100})));
  std::ostringstream out;
  NativeLogWriter w(out);
  w.telegram(0.0, std::vector<uint8_t>(reply.bytes.begin() + 1, reply.bytes.end()));  // without ACK
  w.telegram(0.1, dev.scan_telegrams(grid_scan({100, 100}, 2), false)[0]);
  w.close();
  NativeLogReader r(file("bb.lms", out.str()));
  const auto rec = r.next();
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->scan.size(), 101);
  EXPECT_NEAR(rec->scan.angle_min_rad, -50.0 * kPi / 180.0, 1e-12);
}

TEST_F(NativeLogReaderTest, GzipAndOpenLog) {
  const std::string text = recording({180, 100}, 3, false);
  const auto gz = (dir_ / "rec.lms.gz").string();
  gzFile g = gzopen(gz.c_str(), "wb");
  ASSERT_NE(g, nullptr);
  gzwrite(g, text.data(), static_cast<unsigned>(text.size()));
  gzclose(g);
  EXPECT_TRUE(is_native_log(gz));
  auto src = open_log(gz);
  int n = 0;
  while (src->next()) ++n;
  EXPECT_EQ(n, 3);
  EXPECT_FALSE(is_native_log(file("carmen.log", "ODOM 0 0 0 0 0 0 1 host 1\n")));
}

TEST_F(NativeLogReaderTest, OtherFilesAreRejected) {
  const auto path = file("not.lms", "ODOM 0 0 0 0 0 0 1 host 1\n");
  try {
    NativeLogReader r(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, path);
    EXPECT_EQ(e.diagnostic.line, 1);
    EXPECT_NE(std::string(e.what()).find("PARKMAP_LMS 1"), std::string::npos);
  }
  EXPECT_THROW(NativeLogReader((dir_ / "missing.lms").string()), IoError);
}

}  // namespace
}  // namespace parkmap
