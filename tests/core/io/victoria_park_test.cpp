#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "core/io/gps.h"
#include "core/io/victoria_park_odometry.h"
#include "core/io/victoria_park_reader.h"
#include "tests/core/io/log_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

using test::LogTempDir;

TEST(AckermannOdometry, StraightDrivingAddsSpeedTimesTime) {
  AckermannOdometry odo;
  odo.add({10.0, 2.0, 0.0});
  odo.add({15.0, 2.0, 0.0});
  const Odometry o = odo.at(20.0);
  EXPECT_NEAR(o.pose.x, 20.0, 1e-12);
  EXPECT_NEAR(o.pose.y, 0.0, 1e-12);
  EXPECT_NEAR(o.pose.theta, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(o.t_s, 20.0);
}

TEST(AckermannOdometry, ConstantSteeringDrivesACircleOfRadiusLOverTanAlpha) {
  AckermannModel m;
  m.encoder_offset_m = 0.0;  // the encoder at the axle centre: v_c = v_e
  const double alpha = 0.2, v = 3.0, radius = m.wheelbase_m / std::tan(alpha);
  AckermannOdometry odo(m);
  odo.add({0.0, v, alpha});
  // A quarter circle to the left: (R, R, pi/2).
  const double t_quarter = 0.5 * std::numbers::pi * radius / v;
  Odometry o = odo.at(t_quarter);
  EXPECT_NEAR(o.pose.x, radius, 1e-9);
  EXPECT_NEAR(o.pose.y, radius, 1e-9);
  EXPECT_NEAR(o.pose.theta, std::numbers::pi / 2, 1e-9);
  // Integrating in many small steps gives the same pose as one step.
  AckermannOdometry steps(m);
  for (int i = 0; i <= 1000; ++i) steps.add({t_quarter * i / 1000.0, v, alpha});
  EXPECT_NEAR(steps.at(t_quarter).pose.x, radius, 1e-9);
  EXPECT_NEAR(steps.at(t_quarter).pose.y, radius, 1e-9);
}

TEST(AckermannOdometry, LeftRearEncoderIsScaledToTheAxleCentre) {
  const AckermannModel m;  // H = 0.76, L = 2.83
  const double alpha = 0.1, ve = 2.0;
  const double vc = ve / (1.0 - std::tan(alpha) * m.encoder_offset_m / m.wheelbase_m);
  AckermannOdometry odo(m);
  odo.add({0.0, ve, alpha});
  EXPECT_NEAR(odo.at(1.0).pose.theta, vc * std::tan(alpha) / m.wheelbase_m, 1e-12);
  EXPECT_GT(vc, ve);  // the left wheel is the inner wheel of a left turn
  EXPECT_NEAR(m.sensor_in_robot().x, 3.78, 1e-12);
  EXPECT_NEAR(m.sensor_in_robot().y, 0.5, 1e-12);
}

// Two records of 362 tab-separated numbers with no line breaks, as in the data set.
std::string laser_txt(const std::string& bad_field = "") {
  std::string s;
  for (int k = 0; k < 2; ++k) {
    s += std::to_string(1.5 + k) + "\t";
    for (int i = 0; i < 361; ++i) {
      std::string r = i == 10 ? "81.91" : std::to_string(5.0 + 0.01 * i);
      if (k == 0 && i == 20 && !bad_field.empty()) r = bad_field;
      s += r + "\t";
    }
  }
  return s;
}
const std::string kDrs = "0.5\t 1.000\t0.0000\r\n1.0\t 1.000\t0.0000\r\n3.0\t 1.000\t0.0000\r\n";

void expect_two_records(VictoriaParkReader& r) {
  auto a = r.next();
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->scan.t_s, 1.5);
  ASSERT_EQ(a->scan.size(), 361);
  EXPECT_NEAR(a->scan.angle_min_rad, -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(a->scan.angle(360), std::numbers::pi / 2, 1e-9);
  EXPECT_FLOAT_EQ(a->scan.ranges_m[0], 5.0f);
  EXPECT_FALSE(a->scan.is_valid(10));  // 81.91 = no reflection
  EXPECT_TRUE(a->scan.is_valid(11));
  EXPECT_NEAR(a->scan.sensor_in_robot.x, 3.78, 1e-12);
  ASSERT_TRUE(a->odometry);
  EXPECT_NEAR(a->odometry->pose.x, 1.0, 1e-9);  // 1 m/s since t = 0.5
  auto b = r.next();
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->odometry->pose.x, 2.0, 1e-9);
  EXPECT_FALSE(r.next());
  EXPECT_EQ(r.drs_rows(), 3);
  EXPECT_EQ(r.stats().skipped, 0);
}

TEST(VictoriaParkReader, ReadsTheExtractedFolderAndTheZipAlike) {
  LogTempDir dir;
  std::filesystem::create_directories(dir.path() / "vp");
  test::write_plain_file(dir.file("vp/LASER.txt"), laser_txt());
  test::write_plain_file(dir.file("vp/DRS.txt"), kDrs);
  test::write_zip_file(
      dir.file("vp.zip"),
      {{"DRS.txt", kDrs}, {"LASER.txt", laser_txt()}, {"GPS.txt", "1.0 2.0 3.0\n"}});
  EXPECT_TRUE(is_victoria_park(dir.file("vp")));
  EXPECT_TRUE(is_victoria_park(dir.file("vp.zip")));
  EXPECT_TRUE(is_victoria_park(dir.file("vp/LASER.txt")));
  EXPECT_FALSE(is_victoria_park(dir.file("vp/DRS.txt")));
  {
    VictoriaParkReader folder(dir.file("vp"));
    expect_two_records(folder);
  }
  {
    VictoriaParkReader laser_file(dir.file("vp/LASER.txt"));
    expect_two_records(laser_file);
  }
  VictoriaParkReader zip(dir.file("vp.zip"));
  expect_two_records(zip);
  const auto gps = read_victoria_gps(dir.file("vp.zip"));
  ASSERT_EQ(gps.size(), 1u);
  EXPECT_DOUBLE_EQ(gps[0].x_m, 3.0);
  EXPECT_DOUBLE_EQ(gps[0].y_m, 2.0);
}

TEST(VictoriaParkReader, BadRecordIsSkippedWithItsByteOffsetAndTheNextOneStillRead) {
  LogTempDir dir;
  const std::string laser = laser_txt("5.x");
  test::write_zip_file(dir.file("vp.zip"),
                       {{"LASER.txt", laser}, {"DRS.txt", kDrs + "4.0 oops\r\n"}});
  VictoriaParkReader r(dir.file("vp.zip"));
  auto rec = r.next();
  ASSERT_TRUE(rec);
  EXPECT_DOUBLE_EQ(rec->scan.t_s, 2.5);  // the second record
  EXPECT_FALSE(r.next());
  ASSERT_EQ(r.stats().skipped, 2);
  const Diagnostic& d = r.stats().diagnostics[0];
  EXPECT_EQ(d.file, dir.file("vp.zip") + ":LASER.txt");
  EXPECT_EQ(d.byte_offset, 0);
  EXPECT_NE(d.message.find("range 20 is '5.x'"), std::string::npos) << d.message;
  EXPECT_EQ(r.stats().diagnostics[1].line, 4);  // DRS.txt line 4
}

TEST(VictoriaParkReader, TruncatedLastRecordIsReported) {
  LogTempDir dir;
  std::string laser = laser_txt();
  laser.resize(laser.size() - 600);
  std::filesystem::create_directories(dir.path() / "vp");
  test::write_plain_file(dir.file("vp/LASER.txt"), laser);
  test::write_plain_file(dir.file("vp/DRS.txt"), kDrs);
  VictoriaParkReader r(dir.file("vp"));
  EXPECT_TRUE(r.next());
  EXPECT_FALSE(r.next());
  ASSERT_EQ(r.stats().skipped, 1);
  EXPECT_NE(r.stats().diagnostics[0].message.find("truncated"), std::string::npos);
  EXPECT_GT(r.stats().diagnostics[0].byte_offset, 0);
}

TEST(VictoriaParkReader, MissingFolderFileIsAnIoError) {
  LogTempDir dir;
  test::write_plain_file(dir.file("LASER.txt"), laser_txt());
  EXPECT_THROW(VictoriaParkReader r(dir.path().string()), IoError);  // no DRS.txt
}

// The dead reckoning and the GPS must agree in shape: a rigid fit (rotation + translation, no
// mirror) over the first 300 s leaves 2.6 m RMS. A wrong GPS column order (a mirror image), a
// wrong steering sign or encoder side all give > 9 m.
TEST(VictoriaParkReader, DeadReckoningMatchesTheGpsShapeOverTheFirstFiveMinutes) {
  PARKMAP_REAL_DATA(zip, "victoria_park/victoria_park_ascii.zip");
  const auto gps = read_victoria_gps(zip);
  VictoriaParkReader r(zip);
  std::vector<Eigen::Vector2d> p, q;
  size_t g = 0;
  while (auto rec = r.next()) {
    const double t = rec->scan.t_s;
    if (t > 300.0) break;
    while (g < gps.size() && gps[g].t_s < t - 0.15) ++g;
    if (g < gps.size() && std::abs(gps[g].t_s - t) <= 0.15) {
      p.emplace_back(rec->odometry->pose.x, rec->odometry->pose.y);
      q.emplace_back(gps[g].x_m, gps[g].y_m);
      ++g;
    }
  }
  ASSERT_GT(p.size(), 100u);
  Eigen::Vector2d mp = Eigen::Vector2d::Zero(), mq = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    mp += p[i];
    mq += q[i];
  }
  mp /= static_cast<double>(p.size());
  mq /= static_cast<double>(q.size());
  double sxx = 0, sxy = 0;  // best rotation angle of p onto q (2D Procrustes)
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[i] - mp, b = q[i] - mq;
    sxx += a.dot(b);
    sxy += a.x() * b.y() - a.y() * b.x();
  }
  const double ang = std::atan2(sxy, sxx);
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(ang).toRotationMatrix();
  double sq = 0;
  for (size_t i = 0; i < p.size(); ++i) sq += (rot * (p[i] - mp) - (q[i] - mq)).squaredNorm();
  const double rms = std::sqrt(sq / static_cast<double>(p.size()));
  EXPECT_LT(rms, 4.0);
}

}  // namespace
}  // namespace parkmap
