#include "core/slam/visibility.h"

#include <gtest/gtest.h>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// A 181-beam, 1-degree scan over [-90, 90] deg, every beam returning `range`.
LaserScan flat_scan(float range) {
  LaserScan s;
  s.angle_min_rad = -kPi / 2;
  s.angle_increment_rad = deg2rad(1.0);
  s.max_range_m = 30.0;
  s.ranges_m.assign(181, range);
  s.mark_valid_by_range();
  return s;
}

TEST(LandmarkVisibility, ExtentOfABoxAhead) {
  // A 4 x 2 box centred 10 m ahead, long axis across the view: corners at (9, +-2), (11, +-2).
  const OrientedBox box{Pose2(10.0, 0.0, kPi / 2), 4.0, 2.0};
  const AngularExtent e = angular_extent(box);
  EXPECT_NEAR(e.near_m, 9.0, 1e-12);
  EXPECT_NEAR(e.centre_range_m, 10.0, 1e-12);
  EXPECT_NEAR(e.bearing_hi_rad, std::atan2(2.0, 9.0), 1e-12);
  EXPECT_NEAR(e.bearing_lo_rad, -std::atan2(2.0, 9.0), 1e-12);
}

TEST(LandmarkVisibility, ClearViewOccludedViewAndOutsideTheFieldOfView) {
  const OrientedBox box{Pose2(10.0, 0.0, kPi / 2), 4.0, 2.0};
  const AngularExtent e = angular_extent(box);
  // The beams reach the car (or beyond): fully open.
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(9.0f), e, {}, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(30.0f), e, {}, 0.5), 1.0);  // no return
  // Something at 5 m across the whole view hides it.
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(5.0f), e, {}, 0.5), 0.0);
  // A wall hiding the left half only (bearings > 0).
  LaserScan half = flat_scan(9.0f);
  for (int i = 91; i < 181; ++i) half.ranges_m[static_cast<size_t>(i)] = 4.0f;
  const double f = unobstructed_fraction(half, e, {}, 0.5);
  EXPECT_GT(f, 0.4);
  EXPECT_LT(f, 0.6);
  // A nearer landmark covering the same bearings hides it even when the scan does not.
  const AngularExtent front = angular_extent({Pose2(5.0, 0.0, kPi / 2), 4.0, 2.0});
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(9.0f), e, {front}, 0.5), 0.0);
  // ... but a farther one does not.
  const AngularExtent behind = angular_extent({Pose2(20.0, 0.0, kPi / 2), 4.0, 2.0});
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(9.0f), e, {behind}, 0.5), 1.0);
  // Behind the scanner or straddling the edge of its field of view: not expected in view.
  const AngularExtent back = angular_extent({Pose2(-10.0, 0.0, 0.0), 4.0, 2.0});
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(9.0f), back, {}, 0.5), 0.0);
  const AngularExtent edge = angular_extent({Pose2(0.5, 6.0, 0.0), 4.0, 2.0});
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(9.0f), edge, {}, 0.5), 0.0);
}

}  // namespace
}  // namespace parkmap
