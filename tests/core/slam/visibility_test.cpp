#include "core/slam/visibility.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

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

TEST(LandmarkVisibility, ExtremeCornersGiveTheBearingsOfAllFour) {
  // angular_extent takes the bearings of the two extreme corners only (found by cross
  // products); they must be exactly the min / max over all four corners' bearings.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-20.0, 20.0), ang(-kPi, kPi);
  int outside = 0;
  for (int i = 0; i < 20000; ++i) {
    const OrientedBox box{Pose2(pos(rng), pos(rng), ang(rng)), 4.5, 1.8};
    const AngularExtent e = angular_extent(box);
    if (e.near_m <= 0.0) continue;
    ++outside;
    const double centre = std::atan2(box.pose.y, box.pose.x);
    double lo = 0.0, hi = 0.0;
    for (const auto& c : box.corners()) {
      const double d = angle_diff(std::atan2(c.y(), c.x()), centre);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    ASSERT_EQ(e.bearing_lo_rad, centre + lo) << i;
    ASSERT_EQ(e.bearing_hi_rad, centre + hi) << i;
  }
  EXPECT_GT(outside, 19000);
}

TEST(LandmarkVisibility, NearerExtentsOutsideTheBeamsDoNotChangeTheFraction) {
  // Only nearer extents overlapping the tested extent's beams can block them: many others
  // (nearer, but off to the side, or farther) leave the fraction as it is.
  const AngularExtent e = angular_extent({Pose2(10.0, 0.0, kPi / 2), 4.0, 2.0});
  std::vector<AngularExtent> nearer;
  for (int k = 0; k < 20; ++k) {
    nearer.push_back(angular_extent({Pose2(5.0, 6.0 + k, 0.0), 4.0, 2.0}));    // to the left
    nearer.push_back(angular_extent({Pose2(20.0, -1.0 + k, 0.0), 4.0, 2.0}));  // behind
  }
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(25.0f), e, nearer, 0.5), 1.0);
  // A nearer 2 x 2 box spanning bearings 4.8 to 32 deg blocks beams 5 to 12 of the 25 beams
  // (-12 to 12 deg) across the tested box.
  nearer.push_back(angular_extent({Pose2(5.0, 1.5, 0.0), 2.0, 2.0}));
  EXPECT_DOUBLE_EQ(unobstructed_fraction(flat_scan(25.0f), e, nearer, 0.5), 17.0 / 25.0);
}

}  // namespace
}  // namespace parkmap
