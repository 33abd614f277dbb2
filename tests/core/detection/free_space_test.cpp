#include "core/detection/free_space.h"

#include <gtest/gtest.h>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// 181 beams over [-90, 90] deg, 1 deg apart (beam 90 looks straight ahead), all at `range_m`.
LaserScan scan_at(float range_m) {
  LaserScan s;
  s.angle_min_rad = -kPi / 2;
  s.angle_increment_rad = deg2rad(1.0);
  s.max_range_m = 30.0;
  s.ranges_m.assign(181, range_m);
  s.mark_valid_by_range();
  return s;
}

// A 2 m x 2 m box 9..11 m ahead: its corners are seen at bearings within +-6.34 deg, so the
// beams at -6..6 deg (indices 84..96) enter it and those at +-7 deg pass by.
const OrientedBox kBox{Pose2(10.0, 0.0, 0.0), 2.0, 2.0};

TEST(BeamsThroughBox, BeamsEndingBehindOrInsideTheBoxCount) {
  EXPECT_EQ(beams_through_box(scan_at(20.0f), kBox).valid, 13);
  EXPECT_EQ(beams_through_box(scan_at(9.5f), kBox).valid, 13);  // ending inside
  const BeamsThroughBox in_front = beams_through_box(scan_at(5.0f), kBox);
  EXPECT_EQ(in_front.valid, 0);
  EXPECT_EQ(in_front.no_return, 0);
}

TEST(BeamsThroughBox, NoReturnBeamsWithinTheBearingsCountUnlessBesideASurfaceInFront) {
  LaserScan s = scan_at(20.0f);
  for (int i = 85; i <= 95; ++i) s.ranges_m[static_cast<size_t>(i)] = 30.0f;  // no echo
  s.mark_valid_by_range();
  BeamsThroughBox b = beams_through_box(s, kBox);
  // The tested bearings are beams 83..97 (the corners' extent rounded outwards).
  EXPECT_EQ(b.no_return, 11);
  EXPECT_EQ(b.valid, 2);  // beams 84 and 96 still enter and end behind
  // A dropout on a surface in front of the box (beam 90 among beams ending at 5 m) is no view
  // through it.
  s = scan_at(5.0f);
  s.ranges_m[90] = 30.0f;
  s.mark_valid_by_range();
  b = beams_through_box(s, kBox);
  EXPECT_EQ(b.no_return, 0);
  EXPECT_EQ(b.valid, 0);
}

TEST(BeamsThroughBox, OnlyBeamsTowardsTheBoxAreTested) {
  // Beams ending behind the box's bearings but not towards it do not count.
  LaserScan s = scan_at(5.0f);
  for (int i = 0; i < 84; ++i) s.ranges_m[static_cast<size_t>(i)] = 25.0f;
  s.mark_valid_by_range();
  EXPECT_EQ(beams_through_box(s, kBox).valid, 0);
  // A rotated box at the left: (0, 10) with its length along x, 4 m x 2 m.
  const OrientedBox left{Pose2(0.0, 10.0, 0.0), 4.0, 2.0};
  EXPECT_EQ(beams_through_box(scan_at(20.0f), left).valid, 13);  // 77.5..102.5 deg; FOV ends at 90
}

TEST(BeamsThroughBox, SensorInsideTheBoxCountsEveryValidBeam) {
  LaserScan s = scan_at(3.0f);
  s.ranges_m[0] = 30.0f;
  s.mark_valid_by_range();
  EXPECT_EQ(beams_through_box(s, OrientedBox{Pose2(0.5, 0.0, 0.3), 4.0, 2.0}).valid, 180);
}

}  // namespace
}  // namespace parkmap
