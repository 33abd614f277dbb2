#include "core/detection/side_continuation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/detection/vehicle_detector.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

using test::seen_part;

TEST(SideContinuation, ACarsSideEndsAtItsCorner) {
  const OrientedBox car{Pose2(8.0, 4.0, -0.6), 4.5, 1.8};
  test::SyntheticWorld w;
  w.add_box(car);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.0);
  BeamEndpoints beams;
  beams.of(scan);
  const auto c = car.corners();
  // Both seen sides: the one towards the sensor of each kind.
  for (int k = 0; k < 4; ++k) {
    const Segment s =
        seen_part(scan, c[static_cast<size_t>(k)], c[static_cast<size_t>((k + 1) % 4)]);
    if (s.first_beam < 0 || s.length() < 0.5) continue;
    EXPECT_LE(side_continuation_m(s, scan, beams, car.scaled(1.2), StructureOptions{}), 0.0) << k;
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
  BeamEndpoints beams;
  beams.of(scan);
  const Segment piece = seen_part(scan, {2.0, 6.0}, {6.0, 6.0});
  ASSERT_GE(piece.first_beam, 0);
  const OrientedBox box{Pose2(4.0, 5.1, 0.0), 4.5, 1.8};
  const double c = side_continuation_m(piece, scan, beams, box.scaled(1.2), StructureOptions{});
  // The wall runs to x = 20, the outer box ends at x = 4 + 2.7; at grazing incidence the last
  // returns thin out, so at least to x = 15.
  EXPECT_GT(c, 15.0 - 6.7);
  StructureOptions no_gaps;
  no_gaps.max_gap_m = 0.1;  // the 0.2 m gap then ends the walk (and the far end reaches -2)
  EXPECT_LT(side_continuation_m(piece, scan, beams, box.scaled(1.2), no_gaps), 12.2 - 6.7);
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

TEST(SideContinuation, InAccumulatedPointsAWallSeenInPiecesIsLongAndARowOfCarsIsNot) {
  // Recent scans saw the wall along y = 6 from x = -10 to 20 (every 5 cm); this scan only the
  // piece x 2 - 6, the "side" of a box centred at (4, 6.9).
  std::vector<Eigen::Vector2d> wall;
  for (double x = -10.0; x <= 20.0; x += 0.05) wall.emplace_back(x, 6.0 + 0.03 * std::sin(7 * x));
  Segment piece;
  piece.a = {2.0, 6.0};
  piece.b = {6.0, 6.0};
  const OrientedBox outer = OrientedBox{Pose2(4.0, 6.9, 0.0), 4.5, 1.8}.scaled(1.2);
  const StructureOptions o;
  // The wall reaches x = 20, the outer box ends at 4 + 2.7.
  EXPECT_NEAR(context_continuation_m(piece, wall, outer, o), 20.0 - 6.7, 0.06);
  // The fronts of parked cars in a row: 1.8 m fronts every 2.5 m, 0.7 m gaps between them.
  std::vector<Eigen::Vector2d> fronts;
  for (int car = -4; car <= 4; ++car)
    for (double x = 0.0; x <= 1.8; x += 0.05) fronts.emplace_back(2.5 * car + x, 6.0);
  Segment front;
  front.a = {0.0, 6.0};
  front.b = {1.8, 6.0};
  const OrientedBox car_outer = OrientedBox{Pose2(0.9, 8.25, kPi / 2), 4.5, 1.8}.scaled(1.2);
  EXPECT_EQ(context_continuation_m(front, fronts, car_outer, o), 0.0);
}

TEST(SideContinuation, InAccumulatedPointsTheChainStopsAtTheFirstGapOverMaxGap) {
  // Thousands of points along y = 0 in mixed order (30 scans of one wall), every 5 cm from the
  // side's end at x = 4 outward, with gaps after x = 9 (0.25 m) and x = 12 (0.4 m), and a stray
  // point 0.2 m off the line inside the second gap; going -x from x = 0, a 0.45 m gap after
  // x = -3.
  std::vector<Eigen::Vector2d> pts;
  for (int scan = 0; scan < 30; ++scan) {
    for (int k = 80; k <= 400; ++k) {
      const double x = 0.05 * k;
      if (!(k > 180 && k < 185) && !(k > 240 && k < 248)) pts.emplace_back(x, 0.004 * scan);
    }
    for (int k = 0; k <= 160; ++k)
      if (!(k > 60 && k < 69)) pts.emplace_back(-0.05 * k, -0.004 * scan);
  }
  pts.emplace_back(12.2, 0.2);
  std::reverse(pts.begin() + 100, pts.end());
  Segment side;
  side.a = {0.0, 0.0};
  side.b = {4.0, 0.0};
  // A box beside the line (it never enters it): the result is the farther end of the chain,
  // measured from a along the side.
  const OrientedBox box{Pose2(2.0, -1.0, 0.0), 4.0, 1.8};
  StructureOptions o;
  o.max_gap_m = 0.3;  // crosses 0.25, ends at 12 (and at -3 the other way)
  EXPECT_NEAR(context_continuation_m(side, pts, box, o), 12.0, 1e-9);
  o.max_gap_m = 0.5;  // crosses every gap: to x = 20 (and -8)
  EXPECT_NEAR(context_continuation_m(side, pts, box, o), 20.0, 1e-9);
  o.max_gap_m = 0.2;  // ends at 9 (and -3)
  EXPECT_NEAR(context_continuation_m(side, pts, box, o), 9.0, 1e-9);
  o.max_gap_m = 0.2;
  side.b = {0.5, 0.0};  // the -x end now decides: 3 beyond a
  pts.erase(
      std::remove_if(pts.begin(), pts.end(), [](const Eigen::Vector2d& p) { return p.x() > 0.0; }),
      pts.end());
  EXPECT_NEAR(context_continuation_m(side, pts, box, o), 3.0, 1e-9);
}

TEST(AttachedStructure, APorchOnAFacadeIsRejectedAndAFreeStandingBoxOfItsSizeIsNot) {
  // A facade along y = 8 with a 3.5 m x 2 m porch on it (x 6 - 9.5, y 6 - 8), seen from the
  // road at the origin; the same box standing 0.6 m off the facade is a car.
  auto scan_of = [](double gap_m) {
    test::SyntheticWorld w;
    w.add_wall({-4.0, 8.0}, {6.0, 8.0});
    w.add_wall({9.5, 8.0}, {20.0, 8.0});
    w.add_box(OrientedBox{Pose2(7.75, 7.0 - gap_m, 0.0), 3.5, 2.0});
    if (gap_m > 0.0) w.add_wall({6.0, 8.0}, {9.5, 8.0});
    return test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.005);
  };
  const VehicleDetector detector(VehicleModelOptions{}, SegmentationOptions{}, HistogramOptions{},
                                 GatingOptions{}, StructureOptions{});
  auto near_box = [](const Detection& d, RejectReason* reason) {
    int accepted = 0;
    for (const auto& h : d.hypotheses) {
      if ((h.box.pose.translation() - Eigen::Vector2d(7.75, 6.6)).norm() > 1.0) continue;
      accepted += h.accepted;
      if (h.reason == RejectReason::kAttached) *reason = h.reason;
    }
    return accepted;
  };
  RejectReason porch = RejectReason::kNone, free = RejectReason::kNone;
  VehicleDetector d1 = detector, d2 = detector;
  EXPECT_EQ(near_box(d1.detect(scan_of(0.0)), &porch), 0);
  EXPECT_EQ(porch, RejectReason::kAttached);
  EXPECT_GE(near_box(d2.detect(scan_of(0.6)), &free), 1);
  EXPECT_EQ(free, RejectReason::kNone);
}

}  // namespace
}  // namespace parkmap
