// Every record of every log in ../shared/data is read (counts from data/README.md).
#include <gtest/gtest.h>

#include <numbers>

#include "core/io/dpslam_reader.h"
#include "core/io/gps.h"
#include "core/io/log_open.h"
#include "core/io/victoria_park_reader.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

struct LogCount {
  const char* file;
  int64_t scans;
  int beams;
  bool synthesized_times;  // the log's own times are unusable (all 0 / rounded)
};

class RealCarmenLog : public ::testing::TestWithParam<LogCount> {};

TEST_P(RealCarmenLog, EveryScanIsRead) {
  const LogCount c = GetParam();
  PARKMAP_REAL_DATA(path, std::string("carmen/") + c.file);
  auto src = open_log(path);
  int64_t n = 0;
  double prev_t = -1e300;
  while (auto rec = src->next()) {
    ++n;
    ASSERT_EQ(rec->scan.size(), c.beams) << "scan " << n;
    ASSERT_TRUE(rec->odometry.has_value());
    ASSERT_TRUE(rec->reference.has_value());
    ASSERT_GT(rec->scan.t_s, prev_t) << "times must increase, scan " << n;
    prev_t = rec->scan.t_s;
  }
  EXPECT_EQ(n, c.scans);
  EXPECT_EQ(src->stats().records, c.scans);
  EXPECT_EQ(src->stats().skipped, 0);
  EXPECT_EQ(src->stats().synthesized_timestamps > c.scans / 2, c.synthesized_times);
  EXPECT_EQ(src->suggested_landmarks(), LandmarkKind::kVehicles);
}

INSTANTIATE_TEST_SUITE_P(
    Data, RealCarmenLog,
    ::testing::Values(LogCount{"intel-corrected.log.gz", 910, 180, false},
                      LogCount{"aces-corrected.log.gz", 440, 180, false},
                      LogCount{"freiburg-079-corrected.log.gz", 4791, 360, false},
                      LogCount{"orebro-corrected.log.gz", 237, 181, true},
                      LogCount{"csail-corrected.log.gz", 406, 361, true},
                      LogCount{"seattle-corrected.log.gz", 241, 361, false},
                      LogCount{"fhw-corrected.log.gz", 488, 180, false},
                      LogCount{"freiburg-campus-corrected.log.gz", 2008, 360, true}),
    [](const auto& info) {
      std::string s = info.param.file;
      s = s.substr(0, s.find("-corrected"));
      for (char& ch : s) {
        if (ch == '-') ch = '_';
      }
      return s;
    });

TEST(RealLogs, FreiburgGeometryComesFromItsParams) {
  PARKMAP_REAL_DATA(path, "carmen/freiburg-079-corrected.log.gz");
  auto src = open_log(path);
  auto rec = src->next();
  ASSERT_TRUE(rec);
  EXPECT_DOUBLE_EQ(rec->scan.max_range_m, 80.99);  // PARAM robot_front_laser_max
  EXPECT_NEAR(rec->scan.angle_increment_rad, 0.5 * std::numbers::pi / 180, 1e-12);
  EXPECT_NEAR(rec->scan.sensor_in_robot.x, -0.04, 1e-12);  // PARAM robot_frontlaser_offset
}

TEST(RealLogs, DpslamLoop5) {
  PARKMAP_REAL_DATA(path, "dpslam/loop5.log");
  auto src = open_log(path);
  int64_t n = 0;
  while (auto rec = src->next()) {
    ++n;
    ASSERT_EQ(rec->scan.size(), 181);
    ASSERT_TRUE(rec->odometry.has_value());
    EXPECT_NEAR(rec->scan.t_s, (n - 1) * DpslamReader::kScanPeriodS, 1e-9);
  }
  EXPECT_EQ(n, 551);
  EXPECT_EQ(src->stats().skipped, 0);
  EXPECT_EQ(src->stats().synthesized_timestamps, 551);
}

TEST(RealLogs, VictoriaParkFromTheZip) {
  PARKMAP_REAL_DATA(zip, "victoria_park/victoria_park_ascii.zip");
  auto src = open_log(zip);
  EXPECT_EQ(src->suggested_landmarks(), LandmarkKind::kTrees);
  int64_t n = 0;
  double first_t = 0, last_t = 0;
  while (auto rec = src->next()) {
    if (n == 0) first_t = rec->scan.t_s;
    last_t = rec->scan.t_s;
    ++n;
    ASSERT_EQ(rec->scan.size(), 361);
    ASSERT_TRUE(rec->odometry.has_value());
  }
  EXPECT_EQ(n, 7230);
  EXPECT_EQ(src->stats().skipped, 0);
  EXPECT_EQ(src->stats().synthesized_timestamps, 0);
  // Seconds from the start of the run (Sensors_manager.txt: first laser at 0.852 s, last 1545.182
  // s).
  EXPECT_DOUBLE_EQ(first_t, 0.852);
  EXPECT_DOUBLE_EQ(last_t, 1545.182);
  auto* vp = dynamic_cast<VictoriaParkReader*>(src.get());
  ASSERT_NE(vp, nullptr);
  EXPECT_EQ(vp->drs_rows(), 61763);
}

TEST(RealLogs, VictoriaParkGps) {
  PARKMAP_REAL_DATA(zip, "victoria_park/victoria_park_ascii.zip");
  ReadStats st;
  const auto fixes = read_victoria_gps(zip, &st);
  EXPECT_EQ(fixes.size(), 948u);
  EXPECT_EQ(st.skipped, 0);
  ASSERT_FALSE(fixes.empty());
  // Last row of GPS.txt: "1545.022  -11.32  -18.53" (t, lat, lon): x = lon, y = lat.
  EXPECT_DOUBLE_EQ(fixes.back().t_s, 1545.022);
  EXPECT_DOUBLE_EQ(fixes.back().x_m, -18.53);
  EXPECT_DOUBLE_EQ(fixes.back().y_m, -11.32);
}

}  // namespace
}  // namespace parkmap
