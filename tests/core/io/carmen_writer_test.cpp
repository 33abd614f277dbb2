#include "core/io/carmen_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/io/carmen_reader.h"
#include "tests/core/io/log_test_helpers.h"

namespace parkmap {
namespace {

using test::LogTempDir;

ScanRecord make_record(double t, const Pose2& odo, int n) {
  ScanRecord rec;
  LaserScan& s = rec.scan;
  s.t_s = t;
  s.angle_min_rad = -std::numbers::pi / 2;
  s.angle_increment_rad = std::numbers::pi / (n - 1);
  s.max_range_m = 30.0;
  s.sensor_in_robot = Pose2(0.4, -0.1, 0.05);
  for (int i = 0; i < n; ++i) s.ranges_m.push_back(static_cast<float>(1.0 + 0.01 * i + t));
  s.mark_valid_by_range();
  rec.odometry = Odometry{t, odo};
  return rec;
}

TEST(CarmenWriter, RoundTripsThroughTheReader) {
  LogTempDir dir;
  std::vector<ScanRecord> in = {make_record(0.0, Pose2(0, 0, 0), 361),
                                make_record(0.5, Pose2(1.0, 0.0, 0.1), 361),
                                make_record(1.0, Pose2(2.0, 0.2, 0.3), 181)};
  in[1].scan.valid[7] = 0;            // an invalid beam is written as "no return"
  in[1].scan.ranges_m[8] = 30.0f;     // at max range: no return
  in[2].scan.ranges_m[3] = 29.9999f;  // valid and just below max: must stay valid
  {
    std::ofstream out(dir.file("sim.log"));
    CarmenWriter w(out);
    w.comment("parkmap simulate\npreset: test");
    w.param("robot_front_laser_max", 30.0);
    w.param("robot_name", "sim");
    for (const auto& r : in) w.write(r);
    w.check("sim.log");
  }
  CarmenReader reader(dir.file("sim.log"));
  std::vector<ScanRecord> back;
  while (auto r = reader.next()) back.push_back(*r);
  ASSERT_EQ(back.size(), in.size());
  EXPECT_EQ(reader.stats().skipped, 0);
  EXPECT_EQ(reader.odom_lines(), 3);
  EXPECT_EQ(reader.params().at("robot_name"), "sim");
  for (size_t k = 0; k < in.size(); ++k) {
    const LaserScan &a = in[k].scan, &b = back[k].scan;
    EXPECT_NEAR(b.t_s, a.t_s, 1e-6);
    EXPECT_NEAR(b.angle_min_rad, a.angle_min_rad, 1e-9);
    EXPECT_NEAR(b.angle_increment_rad, a.angle_increment_rad, 1e-9);
    EXPECT_DOUBLE_EQ(b.max_range_m, a.max_range_m);
    ASSERT_EQ(b.size(), a.size());
    for (int i = 0; i < a.size(); ++i) {
      EXPECT_EQ(b.is_valid(i), a.is_valid(i) && a.ranges_m[i] < 30.0f) << k << " beam " << i;
      if (b.is_valid(i)) {
        EXPECT_NEAR(b.ranges_m[i], a.ranges_m[i], 1e-3) << k << " beam " << i;
      }
    }
    EXPECT_NEAR(b.sensor_in_robot.x, 0.4, 2e-6);
    EXPECT_NEAR(b.sensor_in_robot.y, -0.1, 2e-6);
    EXPECT_NEAR(b.sensor_in_robot.theta, 0.05, 2e-6);
    ASSERT_TRUE(back[k].odometry);
    EXPECT_NEAR(back[k].odometry->pose.x, in[k].odometry->pose.x, 1e-6);
    EXPECT_NEAR(back[k].odometry->pose.y, in[k].odometry->pose.y, 1e-6);
    EXPECT_NEAR(back[k].odometry->pose.theta, in[k].odometry->pose.theta, 1e-6);
    EXPECT_FALSE(back[k].reference.has_value());
  }
  EXPECT_FALSE(back[1].scan.is_valid(7));
  EXPECT_TRUE(back[2].scan.is_valid(3));
}

TEST(CarmenWriter, WritesTheDocumentedLineLayout) {
  std::ostringstream out;
  CarmenWriter w(out, "sim");
  ScanRecord rec = make_record(2.0, Pose2(1, 0, 0), 3);
  rec.scan.sensor_in_robot = Pose2(0.5, 0, 0);
  w.write(rec);
  std::istringstream lines(out.str());
  std::string odom, laser;
  std::getline(lines, odom);
  std::getline(lines, laser);
  EXPECT_EQ(odom, "ODOM 1.000000 0.000000 0.000000 0.000000 0.000000 0 2.000000 sim 2.000000");
  EXPECT_EQ(laser.substr(0, 14), "ROBOTLASER1 0 ");
  std::istringstream f(laser);
  std::vector<std::string> fields;
  for (std::string x; f >> x;) fields.push_back(x);
  ASSERT_EQ(fields.size(), 3u + 24u);
  EXPECT_EQ(fields[8], "3");
  EXPECT_EQ(fields[9], "3.000");      // 1.0 + t
  EXPECT_EQ(fields[13], "1.500000");  // laser x = robot x + 0.5
  EXPECT_EQ(fields[16], "1.000000");  // robot x
}

TEST(CarmenWriter, VelocitiesAreFiniteDifferencesOfOdometry) {
  std::ostringstream out;
  CarmenWriter w(out);
  w.write(make_record(0.0, Pose2(0, 0, 0), 3));
  w.write(make_record(0.5, Pose2(1.0, 0, 0.25), 3));
  std::istringstream lines(out.str());
  std::string l;
  std::vector<std::string> odoms;
  while (std::getline(lines, l)) {
    if (l.rfind("ODOM", 0) == 0) odoms.push_back(l);
  }
  ASSERT_EQ(odoms.size(), 2u);
  EXPECT_NE(odoms[1].find(" 2.000000 0.500000 0 0.500000 "), std::string::npos) << odoms[1];
}

TEST(CarmenWriter, RejectsWhatTheFormatCannotHold) {
  std::ostringstream out;
  CarmenWriter w(out);
  EXPECT_THROW(w.param("a b", "1"), std::invalid_argument);
  EXPECT_THROW(w.param("a", ""), std::invalid_argument);
  EXPECT_THROW(w.write(ScanRecord{}), std::invalid_argument);
  w.comment("");
  EXPECT_EQ(out.str(), "#\n");
}

}  // namespace
}  // namespace parkmap
