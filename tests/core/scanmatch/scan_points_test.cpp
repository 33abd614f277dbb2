#include "core/scanmatch/scan_points.h"

#include <gtest/gtest.h>

#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

TEST(ScanPoints, AWallIsOneSimplifiedLineAndADepthJumpBreaksIt) {
  test::World w;
  w.wall(4.0, -3.0, 4.0, 8.0);  // a wall ahead
  w.wall(2.0, 0.5, 2.0, 1.5);   // a board 2 m in front of it, left of centre
  const LaserScan scan = test::cast(w, Pose2(), 361);
  const ScanPoints p = extract_scan_points(scan, ScanMatchOptions{});
  // Wall (right part), board, wall (left part): three surfaces, each simplified to 2 vertices.
  ASSERT_EQ(p.outline.size(), 3u);
  for (const SurfacePolyline& l : p.outline) EXPECT_EQ(l.size(), 2u);
  EXPECT_NEAR(p.outline[1][0].x(), 2.0, 1e-3);
}

TEST(ScanPoints, RangeLimitsDecimationAndMounting) {
  const test::World w = test::room();
  LaserScan scan = test::cast(w, Pose2(1.0, 0.5, 0.2), 721);
  ScanMatchOptions o;
  o.point_spacing_m = 0.3;
  o.max_range_m = 5.0;
  const ScanPoints p = extract_scan_points(scan, o);
  ASSERT_GT(p.matched.size(), 10u);
  for (const Eigen::Vector2d& q : p.returns) EXPECT_LT(q.norm(), 5.0);
  for (size_t i = 1; i < p.matched.size(); ++i)
    EXPECT_GE((p.matched[i] - p.matched[i - 1]).norm(), 0.3 - 1e-9);
  o.max_points = 7;
  EXPECT_EQ(extract_scan_points(scan, o).matched.size(), 7u);
  // A sensor mounted 0.5 m ahead of the robot origin moves every return by 0.5 m in x.
  const ScanPoints before = extract_scan_points(scan, ScanMatchOptions{});
  scan.sensor_in_robot = Pose2(0.5, 0.0, 0.0);
  const ScanPoints after = extract_scan_points(scan, ScanMatchOptions{});
  ASSERT_EQ(before.returns.size(), after.returns.size());
  EXPECT_NEAR(after.returns[10].x() - before.returns[10].x(), 0.5, 1e-9);
}

TEST(ScanPoints, GrazingCorridorWallsStayOneLineEach) {
  const LaserScan scan = test::cast(test::corridor(), Pose2(0.0, 0.1, 0.2), 361);
  const ScanPoints p = extract_scan_points(scan, ScanMatchOptions{});
  EXPECT_EQ(p.outline.size(), 2u);
}

TEST(ScanPoints, SimplifyKeepsEndsAndTolerance) {
  const SurfacePolyline l = {{0, 0}, {1, 0.01}, {2, 0}, {3, 1}, {4, 2}};
  const SurfacePolyline s = simplify_polyline(l, 0.02);
  EXPECT_EQ(s, (SurfacePolyline{{0, 0}, {2, 0}, {4, 2}}));
  EXPECT_EQ(simplify_polyline(l, 0.005).size(), 4u);
}

}  // namespace
}  // namespace parkmap
