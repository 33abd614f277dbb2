#include <gtest/gtest.h>

#include "core/sensor/odometry_datagram.h"

namespace parkmap {
namespace {

TEST(OdometryDatagram, ParsesReadingsAndCountsBadLines) {
  std::string error;
  const auto o = parse_odometry_line("ODOM 12.5 1.0 -2.0 0.25", error);
  ASSERT_TRUE(o) << error;
  EXPECT_DOUBLE_EQ(o->t_s, 12.5);
  EXPECT_DOUBLE_EQ(o->pose.x, 1.0);
  EXPECT_DOUBLE_EQ(o->pose.y, -2.0);
  EXPECT_DOUBLE_EQ(o->pose.theta, 0.25);
  EXPECT_FALSE(parse_odometry_line("ODOM 1 2 3", error));
  EXPECT_EQ(error, "expected 'ODOM t_s x_m y_m theta_rad'");
  EXPECT_FALSE(parse_odometry_line("ODOM 1 2 x 4", error));
  EXPECT_EQ(error, "ODOM: field 4 is not a number");
  int bad = 0;
  const auto all = parse_odometry_datagram("ODOM 1 0 0 0\n\nPOSE 1 2 3\r\nODOM 2 1 0 0.1\r\n", bad);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(bad, 1);
  EXPECT_DOUBLE_EQ(all[1].pose.theta, 0.1);
}

}  // namespace
}  // namespace parkmap
