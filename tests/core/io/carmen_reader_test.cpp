#include "core/io/carmen_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/core/io/log_test_helpers.h"

namespace parkmap {
namespace {

using test::LogTempDir;
constexpr double kDeg = std::numbers::pi / 180.0;

// "FLASER n r.. x y th ox oy oth ts host lts" with all ranges equal to r.
std::string flaser(int n, double r, double t, const std::string& pose = "1 2 0.5 1 2 0.5") {
  std::string s = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) s += " " + std::to_string(r);
  return s + " " + pose + " " + std::to_string(t) + " host " + std::to_string(t) + "\n";
}

std::vector<ScanRecord> read_all(CarmenReader& r) {
  std::vector<ScanRecord> out;
  while (auto rec = r.next()) out.push_back(std::move(*rec));
  return out;
}

TEST(CarmenReader, FlaserGeometryDefaultsTo180DegreesOverTheBeams) {
  LogTempDir dir;
  test::write_plain_file(dir.file("a.log"),
                         flaser(180, 2.0, 1.0) + flaser(181, 2.0, 2.0) + flaser(361, 2.0, 3.0));
  CarmenReader r(dir.file("a.log"));
  const auto recs = read_all(r);
  ASSERT_EQ(recs.size(), 3u);
  // 180 beams: 1 deg steps from -90 deg, last at +89 deg (the logger dropped the 181st).
  EXPECT_NEAR(recs[0].scan.angle_min_rad, -90 * kDeg, 1e-12);
  EXPECT_NEAR(recs[0].scan.angle_increment_rad, 1 * kDeg, 1e-12);
  EXPECT_NEAR(recs[0].scan.angle(179), 89 * kDeg, 1e-9);
  EXPECT_DOUBLE_EQ(recs[0].scan.max_range_m, 50.0);
  // 181 beams: -90..+90 deg at 1 deg.
  EXPECT_NEAR(recs[1].scan.angle(180), 90 * kDeg, 1e-9);
  EXPECT_DOUBLE_EQ(recs[1].scan.max_range_m, 32.75);
  // 361 beams: -90..+90 deg at 0.5 deg.
  EXPECT_NEAR(recs[2].scan.angle_increment_rad, 0.5 * kDeg, 1e-12);
  EXPECT_NEAR(recs[2].scan.angle(360), 90 * kDeg, 1e-9);
  EXPECT_DOUBLE_EQ(recs[2].scan.max_range_m, 81.83);
}

TEST(CarmenReader, ParamLinesSetFieldOfViewResolutionMaxRangeAndOffset) {
  LogTempDir dir;
  test::write_plain_file(dir.file("a.log"),
                         "PARAM laser_front_laser_fov 100 nohost 0\n"             // degrees
                         "PARAM laser_front_laser_resolution 0.5 0.0 nohost 0\n"  // degrees
                         "PARAM robot_front_laser_max 20 0.0 nohost 0\n"
                         "PARAM robot_frontlaser_offset 0.25 0.0 nohost 0\n" +
                             flaser(201, 10.0, 1.0, "1 0 0 0.75 0 0") +
                             "PARAM laser_front_laser_fov 1.5707963 nohost 0\n" +  // radians
                             flaser(91, 25.0, 2.0));
  CarmenReader r(dir.file("a.log"));
  const auto recs = read_all(r);
  ASSERT_EQ(recs.size(), 2u);
  const LaserScan& a = recs[0].scan;
  EXPECT_NEAR(a.angle_min_rad, -50 * kDeg, 1e-12);
  EXPECT_NEAR(a.angle_increment_rad, 0.5 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(a.max_range_m, 20.0);
  EXPECT_TRUE(a.is_valid(0));
  EXPECT_NEAR(a.sensor_in_robot.x, 0.25, 1e-12);
  // The laser pose (1, 0, 0) minus the 0.25 m offset is the robot's reference pose.
  ASSERT_TRUE(recs[0].reference.has_value());
  EXPECT_NEAR(recs[0].reference->x, 0.75, 1e-12);
  ASSERT_TRUE(recs[0].odometry.has_value());
  EXPECT_NEAR(recs[0].odometry->pose.x, 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(recs[0].odometry->t_s, 1.0);
  // 90 deg over 91 beams: 0.5 deg no longer spans the fov, so the beam-count rule applies.
  const LaserScan& b = recs[1].scan;
  EXPECT_NEAR(b.angle_min_rad, -45 * kDeg, 1e-6);
  EXPECT_NEAR(b.angle_increment_rad, 1 * kDeg, 1e-6);
  EXPECT_FALSE(b.is_valid(0));  // 25 m >= 20 m max range: no return
  EXPECT_EQ(r.params().at("robot_front_laser_max"), "20");
}

TEST(CarmenReader, RangesAtOrAboveMaxRangeAreInvalidBeams) {
  LogTempDir dir;
  std::string line = "FLASER 180";
  for (int i = 0; i < 180; ++i)
    line += i == 3 ? " 50" : i == 4 ? " 81.83" : i == 5 ? " 0" : " 49.99";
  test::write_plain_file(dir.file("a.log"), line + " 0 0 0 0 0 0 5 h 5\n");
  CarmenReader r(dir.file("a.log"));
  auto rec = r.next();
  ASSERT_TRUE(rec);
  EXPECT_TRUE(rec->scan.is_valid(2));
  EXPECT_FALSE(rec->scan.is_valid(3));
  EXPECT_FALSE(rec->scan.is_valid(4));
  EXPECT_FALSE(rec->scan.is_valid(5));
  EXPECT_FLOAT_EQ(rec->scan.ranges_m[2], 49.99f);
}

TEST(CarmenReader, MalformedLinesAreSkippedCountedAndReportedWithLineNumbers) {
  LogTempDir dir;
  const std::string text = "# comment\n" +                                      // 1
                           flaser(180, 1.0, 1.0) +                              // 2 ok
                           "FLASER 180 1 2 3\n"                                 // 3 too few fields
                           "ODOM 1 2 x 0 0 0 1 h 1\n"                           // 4 not a number
                           "ODOM 1 2 3 0 0 0 1.5 h 1.5\n"                       // 5 ok
                           "NEFF 29.9\n"                                        // 6 ignored type
                           "FLASER -3 1 h\n" +                                  // 7 bad count
                           flaser(180, 1.0, 2.0).replace(20, 4, "abcd") +       // 8 bad range
                           "ROBOTLASER1 0 -1.57 3.14 0.0174 30 0.01 0 3 1 2\n"  // 9 truncated
                           "PARAM\n" +                                          // 10
                           flaser(180, 1.0, 3.0);                               // 11 ok
  test::write_plain_file(dir.file("bad.log"), text);
  CarmenReader r(dir.file("bad.log"));
  const auto recs = read_all(r);
  EXPECT_EQ(recs.size(), 2u);
  const ReadStats& st = r.stats();
  EXPECT_EQ(st.lines, 11);
  EXPECT_EQ(st.records, 2);
  EXPECT_EQ(st.skipped, 6);
  EXPECT_EQ(st.ignored, 1);
  EXPECT_EQ(r.odom_lines(), 1);
  const std::vector<int64_t> lines = {3, 4, 7, 8, 9, 10};
  ASSERT_EQ(st.diagnostics.size(), lines.size());
  for (size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(st.diagnostics[i].line, lines[i]) << i;
  for (const auto& d : st.diagnostics) EXPECT_EQ(d.file, dir.file("bad.log"));
  EXPECT_NE(st.diagnostics[0].message.find("expected 191 fields"), std::string::npos)
      << st.diagnostics[0].message;
  EXPECT_NE(st.diagnostics[3].message.find("expected a number"), std::string::npos)
      << st.diagnostics[3].message;
  EXPECT_NE(st.diagnostics[0].to_string().find("bad.log:3: FLASER"), std::string::npos);
}

TEST(CarmenReader, TimesThatRepeatOrStepBackAreSynthesised) {
  LogTempDir dir;
  // 10, 11, 10.5 (steps back: this one made up), 12 (log time again), then 12, 12 (repeating:
  // made up from here on).
  test::write_plain_file(dir.file("t.log"), flaser(180, 1, 10) + flaser(180, 1, 11) +
                                                flaser(180, 1, 10.5) + flaser(180, 1, 12) +
                                                flaser(180, 1, 12) + flaser(180, 1, 12) +
                                                flaser(180, 1, 99));
  CarmenReader r(dir.file("t.log"));
  const auto recs = read_all(r);
  ASSERT_EQ(recs.size(), 7u);
  const double p = CarmenReader::kSynthesizedPeriodS;
  const std::vector<double> want = {10, 11, 11 + p, 12, 12 + p, 12 + 2 * p, 12 + 3 * p};
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(recs[i].scan.t_s, want[i], 1e-9) << i;
    EXPECT_DOUBLE_EQ(recs[i].odometry->t_s, recs[i].scan.t_s);
  }
  EXPECT_EQ(r.stats().synthesized_timestamps, 4);
}

TEST(CarmenReader, ReadsGzipLogs) {
  LogTempDir dir;
  test::write_gzip_file(dir.file("a.log.gz"),
                        "PARAM robot_front_laser_max 7 nohost 0\n" + flaser(180, 2.5, 4.0));
  CarmenReader r(dir.file("a.log.gz"));
  auto rec = r.next();
  ASSERT_TRUE(rec);
  EXPECT_DOUBLE_EQ(rec->scan.max_range_m, 7.0);
  EXPECT_FLOAT_EQ(rec->scan.ranges_m[0], 2.5f);
  EXPECT_FALSE(r.next());
}

}  // namespace
}  // namespace parkmap
