#include "core/detection/side_continuation.h"

#include <gtest/gtest.h>

#include "core/detection/vehicle_detector.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

// The segment of `scan` whose points lie on the line from `a` to `b` (within 5 cm), built from
// the beams that hit it: what split-and-merge would give for that side.
Segment seen_part(const LaserScan& scan, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Segment s;
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i) || point_segment_distance(scan.point(i), a, b) > 0.05) continue;
    if (s.first_beam < 0) {
      s.first_beam = i;
      s.a = scan.point(i);
    }
    s.last_beam = i;
    s.b = scan.point(i);
  }
  return s;
}

TEST(SideContinuation, ACarsSideEndsAtItsCorner) {
  const OrientedBox car{Pose2(8.0, 4.0, -0.6), 4.5, 1.8};
  test::SyntheticWorld w;
  w.add_box(car);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.0);
  const auto c = car.corners();
  // Both seen sides: the one towards the sensor of each kind.
  for (int k = 0; k < 4; ++k) {
    const Segment s =
        seen_part(scan, c[static_cast<size_t>(k)], c[static_cast<size_t>((k + 1) % 4)]);
    if (s.first_beam < 0 || s.length() < 0.5) continue;
    EXPECT_LE(side_continuation_m(s, scan, car.scaled(1.2), StructureOptions{}), 0.0) << k;
  }
}

TEST(SideContinuation, AWallGoesOnBehindAnOccluderAndAcrossASmallGap) {
  // A wall along y = 6 from x = -2 to 20; a car-sized piece of it is the "side" of a box
  // centred at (4, 5.1). A pillar at (9, 3) hides part of the wall; a 0.2 m gap at x = 12.
  test::SyntheticWorld w;
  w.add_wall({-2.0, 6.0}, {12.0, 6.0});
  w.add_wall({12.2, 6.0}, {20.0, 6.0});
  w.add_box(OrientedBox{Pose2(9.0, 3.0, 0.0), 0.6, 0.6});
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 40.0, 0.0);
  const Segment piece = seen_part(scan, {2.0, 6.0}, {6.0, 6.0});
  ASSERT_GE(piece.first_beam, 0);
  const OrientedBox box{Pose2(4.0, 5.1, 0.0), 4.5, 1.8};
  const double c = side_continuation_m(piece, scan, box.scaled(1.2), StructureOptions{});
  // The wall runs to x = 20, the outer box ends at x = 4 + 2.7; at grazing incidence the last
  // returns thin out, so at least to x = 15.
  EXPECT_GT(c, 15.0 - 6.7);
  StructureOptions no_gaps;
  no_gaps.max_gap_m = 0.1;  // the 0.2 m gap then ends the walk (and the far end reaches -2)
  EXPECT_LT(side_continuation_m(piece, scan, box.scaled(1.2), no_gaps), 12.2 - 6.7);
}

TEST(SideContinuation, TheDetectorRejectsABuildingCornerAndKeepsTheCarBesideIt) {
  // A building's corner at (6, 2): walls run 15 m along +x and 12 m along +y. Two posts in
  // front of it hide the walls 5 m and 2.5 m from the corner, so what the scan shows of the
  // corner has the very shape of a car's L; a car parked away from the walls stays a car.
  test::SyntheticWorld w;
  w.add_wall({6.0, 2.0}, {21.0, 2.0});
  w.add_wall({6.0, 2.0}, {6.0, 14.0});
  w.add_box(OrientedBox{Pose2(5.5, 1.0, 0.0), 0.4, 0.4});
  w.add_box(OrientedBox{Pose2(3.0, 2.25, 0.0), 0.4, 0.4});
  const OrientedBox car{Pose2(4.0, -5.0, 0.0), 4.5, 1.8};
  w.add_box(car);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01);
  auto detector = [](double continuation_m) {
    StructureOptions s;
    s.side_continuation_m = continuation_m;
    return VehicleDetector(VehicleModelOptions{}, SegmentationOptions{}, HistogramOptions{},
                           GatingOptions{}, s);
  };
  auto accepted_near = [](const Detection& d, const Eigen::Vector2d& at, double tol) {
    int n = 0;
    for (const auto& h : d.hypotheses)
      n += h.accepted && (h.box.pose.translation() - at).norm() < tol;
    return n;
  };
  const Eigen::Vector2d corner_box_centre(6.0 + 2.25, 2.0 + 0.9);  // the L read as a car
  // The paper's gating (structure check off) takes the corner for a vehicle...
  const Detection paper = detector(0.0).detect(scan);
  EXPECT_GE(accepted_near(paper, corner_box_centre, 3.0), 1);
  // ... the structure check rejects it, naming why, and keeps the car.
  const Detection d = detector(1.0).detect(scan);
  EXPECT_EQ(accepted_near(d, corner_box_centre, 3.0), 0);
  EXPECT_EQ(accepted_near(d, car.pose.translation(), 0.3), 1);
  bool named = false;
  for (const auto& h : d.hypotheses) named = named || h.reason == RejectReason::kSideContinues;
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace parkmap
