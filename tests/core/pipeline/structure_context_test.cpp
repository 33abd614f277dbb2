#include "core/pipeline/structure_context.h"

#include <gtest/gtest.h>

#include "tests/core/detection/accepted_hypothesis_helpers.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

TEST(StructureContext, KeepsScansFromOtherViewpointsInTheWorldFrame) {
  // A wall 5 m ahead of the sensor, seen from the origin and from 1 m further left.
  test::SyntheticWorld w;
  w.add_wall({5.0, -3.0}, {5.0, 3.0});
  const LaserScan scan = test::ray_cast(w, 181, -kPi / 2, kPi, 30.0, 0.0);
  StructureOptions o;
  o.context_spacing_m = 0.5;
  o.context_scan_match = 0;  // placed by the poses given: the same scan from three places
  StructureContext c(o);
  EXPECT_TRUE(c.empty());
  c.add(scan, Pose2(0.0, 0.0, 0.0));
  c.add(scan, Pose2(0.1, 0.0, 0.0));  // moved too little: not kept
  c.add(scan, Pose2(0.0, 1.0, 0.0));  // kept: the same wall, seen from y = 1, is at y in [-2, 4]
  // Seen from (2, 0) turned by 90 degrees, the wall (x = 5 from the first viewpoint, x = 5 too
  // from the second, which saw its own x = 5 at world x = 5) lies at sensor y = -3.
  const auto pts = c.points_around(Pose2(2.0, 0.0, kPi / 2));
  ASSERT_FALSE(pts.empty());
  double min_x = 1e9, max_x = -1e9;
  for (const auto& p : pts) {
    EXPECT_NEAR(p.y(), -3.0, 1e-6);
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
  }
  // World y spans [-3, 4] (both scans), i.e. sensor x in [-3, 4].
  EXPECT_NEAR(min_x, -3.0, 0.2);
  EXPECT_NEAR(max_x, 4.0, 0.2);
}

TEST(StructureContext, DropsTheOldestBeyondContextScans) {
  test::SyntheticWorld w;
  w.add_wall({5.0, -30.0}, {5.0, 30.0});
  const LaserScan scan = test::ray_cast(w, 181, -kPi / 2, kPi, 30.0, 0.0);
  StructureOptions o;
  o.context_scans = 2;
  o.context_radius_m = 100.0;
  o.context_scan_match = 0;
  StructureContext c(o);
  for (int i = 0; i < 5; ++i) c.add(scan, Pose2(0.0, 10.0 * i, 0.0));
  // Only the scans from y = 30 and y = 40 remain: no point below world y = 30 - 30.
  for (const auto& p : c.points_around(Pose2(0.0, 0.0, 0.0))) EXPECT_GT(p.y(), -0.1);
}

// A scan of world walls (world frame) from a sensor at `pose`.
LaserScan scan_from(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& walls,
                    const Pose2& pose) {
  test::SyntheticWorld w;
  for (const auto& [a, b] : walls) w.add_wall(pose.inverse_transform(a), pose.inverse_transform(b));
  return test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.0);
}

TEST(StructureContext, TheKeptScansAreMatchedSoAnOdometryErrorDoesNotPlaceThem) {
  // A room corner, a pillar and a car-sized box; the robot truly moves 0.6 m forward, 0.12 m to
  // the left and turns 0.05 rad, its odometry says 0.6 m straight on.
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls = {
      {{8.0, -6.0}, {8.0, 6.0}},  {{-4.0, 6.0}, {8.0, 6.0}},  {{3.0, -2.0}, {3.6, -2.0}},
      {{3.6, -2.0}, {3.6, -1.4}}, {{3.0, -1.4}, {3.6, -1.4}}, {{3.0, -2.0}, {3.0, -1.4}},
      {{4.0, 2.0}, {8.0, 2.0}},   {{4.0, 2.0}, {4.0, 3.8}},   {{4.0, 3.8}, {8.0, 3.8}}};
  const Pose2 truth_a(0.0, 0.0, 0.0), truth_b(0.6, 0.12, 0.05);
  const Pose2 odometry_a(0.0, 0.0, 0.0), odometry_b(0.6, 0.0, 0.0);
  StructureContext c{StructureOptions{}};
  c.add(scan_from(walls, truth_a), odometry_a);
  c.add(scan_from(walls, truth_b), odometry_b);
  const Pose2 placed = c.placed(odometry_b);
  EXPECT_NEAR(placed.x, truth_b.x, 0.03);
  EXPECT_NEAR(placed.y, truth_b.y, 0.03);
  EXPECT_NEAR(placed.theta, truth_b.theta, 0.01);
  // Between kept scans the odometry moves it on from there.
  const Pose2 later = c.placed(Pose2(0.7, 0.0, 0.0));
  EXPECT_NEAR((later.translation() - (placed * Pose2(0.1, 0.0, 0.0)).translation()).norm(), 0.0,
              1e-9);
  // Off, the odometry places them.
  StructureOptions off;
  off.context_scan_match = 0;
  StructureContext o(off);
  o.add(scan_from(walls, truth_a), odometry_a);
  o.add(scan_from(walls, truth_b), odometry_b);
  EXPECT_NEAR(o.placed(odometry_b).y, 0.0, 1e-12);
  // A motion that is a laser odometry's already is not matched again: its poses place them.
  StructureContext m{StructureOptions{}};
  m.add(scan_from(walls, truth_a), odometry_a, true);
  m.add(scan_from(walls, truth_b), odometry_b, true);
  EXPECT_NEAR(m.placed(odometry_b).y, 0.0, 1e-12);
}

// A van along world x, its near end at x = 3 and near side at y = 1, measured from the origin;
// a scan from 1 m further sees only its near end and gives it the model's 4.5 x 1.8 m box.
TEST(StructureContext, AnEndSeenAloneTakesTheLengthOrClassMeasuredAMomentAgo) {
  const GatingOptions gating;
  const Pose2 first(0.0, 0.0, 0.0), later(1.0, 0.0, 0.0);
  const OrientedBox model{later.inverse() * Pose2(5.25, 1.9, 0.0), 4.5, 1.8};
  StructureOptions o;
  o.max_points_inside = -1;  // no accumulated points needed here
  {
    StructureContext c(o);
    c.remember(test::one_accepted({Pose2(5.75, 2.05, 0.0), 5.5, 2.1}, true, true), first, 3.6);
    Detection d = test::one_accepted(model, false, false);
    c.check(d, later, gating);
    const VehicleHypothesis& h = d.hypotheses[0];
    EXPECT_TRUE(h.recent_length);
    EXPECT_DOUBLE_EQ(h.box.length_m, 5.5);
    EXPECT_NEAR(h.box.pose.x - 0.5 * h.box.length_m, 2.0, 1e-9);  // its seen end, sensor frame
  }
  {
    // Only the width was measured, a van's: the van length from the seen end.
    StructureContext c(o);
    c.remember(test::one_accepted({Pose2(5.25, 2.05, 0.0), 4.5, 2.1}, false, true), first, 3.6);
    Detection d = test::one_accepted(model, false, false);
    c.check(d, later, gating);
    EXPECT_DOUBLE_EQ(d.hypotheses[0].box.length_m, gating.van_length_m);
    EXPECT_NEAR(d.hypotheses[0].box.pose.x - 0.5 * gating.van_length_m, 2.0, 1e-9);
  }
  {
    // A car's width measured: the model length stays; after clear() nothing is remembered.
    StructureContext c(o);
    c.remember(test::one_accepted({Pose2(5.25, 1.9, 0.0), 4.5, 1.8}, false, true), first, 3.6);
    Detection d = test::one_accepted(model, false, false);
    c.check(d, later, gating);
    EXPECT_DOUBLE_EQ(d.hypotheses[0].box.length_m, 4.5);
    EXPECT_FALSE(d.hypotheses[0].recent_length);
    c.remember(test::one_accepted({Pose2(5.75, 2.05, 0.0), 5.5, 2.1}, true, true), first, 3.6);
    c.clear();
    Detection e = test::one_accepted(model, false, false);
    c.check(e, later, gating);
    EXPECT_DOUBLE_EQ(e.hypotheses[0].box.length_m, 4.5);
  }
}

}  // namespace
}  // namespace parkmap
