#include "core/scan/beam_endpoints.h"

#include <gtest/gtest.h>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

LaserScan scan_of(double angle_min_rad, double increment_rad, int beams, float range) {
  LaserScan s;
  s.angle_min_rad = angle_min_rad;
  s.angle_increment_rad = increment_rad;
  s.ranges_m.assign(static_cast<size_t>(beams), range);
  for (int i = 0; i < beams; ++i)
    s.ranges_m[static_cast<size_t>(i)] += 0.01f * static_cast<float>(i);
  s.mark_valid_by_range();
  return s;
}

void expect_same_as_point(BeamEndpoints& endpoints, const LaserScan& scan) {
  const auto& pts = endpoints.of(scan);
  ASSERT_EQ(pts.size(), scan.ranges_m.size());
  for (int i = 0; i < scan.size(); ++i) {
    // Bit for bit LaserScan::point: the detection's clusters and segments must not change.
    EXPECT_EQ(pts[static_cast<size_t>(i)].x(), scan.point(i).x()) << i;
    EXPECT_EQ(pts[static_cast<size_t>(i)].y(), scan.point(i).y()) << i;
  }
}

TEST(BeamEndpoints, EqualLaserScanPointAndFollowTheScannersGeometry) {
  BeamEndpoints endpoints;
  expect_same_as_point(endpoints, scan_of(-kPi / 2, deg2rad(0.5), 361, 7.0f));
  // New ranges, same geometry (the table is reused).
  expect_same_as_point(endpoints, scan_of(-kPi / 2, deg2rad(0.5), 361, 3.0f));
  // Another scanner: another first bearing, step and beam count.
  expect_same_as_point(endpoints, scan_of(-deg2rad(135.0), deg2rad(0.25), 1081, 5.0f));
  expect_same_as_point(endpoints, scan_of(-kPi / 2, deg2rad(1.0), 181, 5.0f));
  expect_same_as_point(endpoints, scan_of(-kPi / 4, deg2rad(1.0), 181, 5.0f));
}

}  // namespace
}  // namespace parkmap
