#include "core/detection/hidden_end.h"

#include <gtest/gtest.h>

#include "core/detection/vehicle_detector.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

// A facade along y = -7.5 (sensor at the origin, facing +x) with a door recess 1.6 m wide and
// 0.6 m deep at x = recess_x .. recess_x + 1.6, from x = -14.5 to the building's side wall at
// x = 19.5.
void add_facade(test::SyntheticWorld& w, double recess_x) {
  w.add_wall({-14.5, -7.5}, {recess_x, -7.5});
  w.add_wall({recess_x, -7.5}, {recess_x, -8.1});
  w.add_wall({recess_x, -8.1}, {recess_x + 1.6, -8.1});
  w.add_wall({recess_x + 1.6, -8.1}, {recess_x + 1.6, -7.5});
  w.add_wall({recess_x + 1.6, -7.5}, {19.5, -7.5});
  w.add_wall({19.5, -7.5}, {19.5, -19.5});
}

VehicleDetector detector(double hidden_gap_m) {
  StructureOptions s;
  s.hidden_gap_m = hidden_gap_m;
  return VehicleDetector(VehicleModelOptions{}, SegmentationOptions{}, HistogramOptions{},
                         GatingOptions{}, s);
}

// Hypotheses of `d` within 0.3 m of `at`: how many were accepted, and whether one was rejected
// with `reason`.
std::pair<int, bool> near(const Detection& d, const Eigen::Vector2d& at, RejectReason reason) {
  int accepted = 0;
  bool named = false;
  for (const auto& h : d.hypotheses) {
    if ((h.box.pose.translation() - at).norm() > 0.3) continue;
    accepted += h.accepted;
    named = named || h.reason == reason;
  }
  return {accepted, named};
}

TEST(HiddenEnd, TheBoxBehindAFacadeAtADoorRecessIsRejected) {
  // The straight-street preset's south side from the eastbound lane 2.5 m after its start (the
  // layout's x less 2.5 m), as in its seed-1 log: two parked cars hide the facade beyond
  // x = 13, so the recess's east wall (0.6 m) and the facade after it (4.2 m) are a car's L.
  test::SyntheticWorld w;
  add_facade(w, 7.2);
  w.add_box(OrientedBox{Pose2(9.5, -3.2, -0.02), 4.7, 1.8});
  w.add_box(OrientedBox{Pose2(15.5, -3.4, 0.04), 4.2, 1.78});
  const LaserScan scan = test::ray_cast(w, 181, -kPi / 2, kPi, 30.0, 0.005);
  // The box read from that L lies inside the building: its near end on the recess's east wall,
  // its near side on the facade.
  const Eigen::Vector2d in_building(8.8 + 2.25, -7.5 - 0.9);
  // Without the check the paper's gating and the other structure checks accept it...
  EXPECT_EQ(near(detector(0.0).detect(scan), in_building, RejectReason::kNone).first, 1);
  // ... with it the end wall's hidden rest (1.2 m behind the recess's back wall, which touches
  // the end wall's corner) rejects it, naming why.
  const auto [accepted, named] = near(detector(StructureOptions{}.hidden_gap_m).detect(scan),
                                      in_building, RejectReason::kHiddenEnd);
  EXPECT_EQ(accepted, 0);
  EXPECT_TRUE(named);
  EXPECT_TRUE(is_structure(RejectReason::kHiddenEnd));
}

using test::seen_part;

TEST(HiddenEnd, TheRecessesEndWallIsHiddenByItsBackWallOnlyWhereTheBoxGoesOnBehindIt) {
  test::SyntheticWorld w;
  add_facade(w, 7.2);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.0);
  BeamEndpoints beams;
  beams.of(scan);
  // The recess's east wall, x = 8.8 from y = -7.5 to -8.1, as the end of a box behind it.
  const Segment end_wall = seen_part(scan, {8.8, -7.5}, {8.8, -8.1});
  ASSERT_GE(end_wall.last_beam - end_wall.first_beam, 2);
  const OrientedBox box{Pose2(8.8 + 2.25, -7.5 - 0.9, 0.0), 4.5, 1.8};
  const StructureOptions o;
  EXPECT_TRUE(end_hidden_by_structure(end_wall, box, scan, beams, o));
  // The beams are 0.1 m apart there (0.5 degrees at 11.5 m): a gap of 5 cm misses the back
  // wall's first return.
  StructureOptions tight = o;
  tight.hidden_gap_m = 0.05;
  EXPECT_FALSE(end_hidden_by_structure(end_wall, box, scan, beams, tight));
  // A box 0.9 m wide ends 0.3 m past the end wall's last return: seen to its corner.
  const OrientedBox narrow{Pose2(8.8 + 2.25, -7.5 - 0.45, 0.0), 4.5, 0.9};
  EXPECT_FALSE(end_hidden_by_structure(end_wall, narrow, scan, beams, o));
  // The facade after the recess along the box's length is a long side: not tested.
  const Segment facade = seen_part(scan, {8.8, -7.5}, {13.3, -7.5});
  EXPECT_FALSE(end_hidden_by_structure(facade, box, scan, beams, o));
}

TEST(HiddenEnd, ACarHalfAMetreInFrontOfAFacadeIsKept) {
  // A car parked along the facade, its far side 0.5 m from it, with a door recess just beyond
  // its near end: the beams past its end hit the facade and the recess behind it, not a surface
  // touching it in front.
  for (double recess_x : {4.2, 6.0, 8.0}) {
    test::SyntheticWorld w;
    add_facade(w, recess_x);
    const OrientedBox car{Pose2(9.0, -6.1, 0.0), 4.5, 1.8};
    w.add_box(car);
    const LaserScan scan = test::ray_cast(w, 181, -kPi / 2, kPi, 30.0, 0.005);
    const auto [accepted, named] = near(detector(StructureOptions{}.hidden_gap_m).detect(scan),
                                        car.pose.translation(), RejectReason::kHiddenEnd);
    EXPECT_EQ(accepted, 1) << recess_x;
    EXPECT_FALSE(named) << recess_x;
  }
}

}  // namespace
}  // namespace parkmap
