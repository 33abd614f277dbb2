#include "core/geometry/box_intersection.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

TEST(BoxIntersection, KnownAreas) {
  const OrientedBox a{Pose2(0.0, 0.0, 0.0), 4.0, 2.0};
  EXPECT_DOUBLE_EQ(box_intersection_area(a, a), 8.0);
  EXPECT_DOUBLE_EQ(box_intersection_area(a, {Pose2(2.0, 0.0, 0.0), 4.0, 2.0}), 4.0);
  EXPECT_DOUBLE_EQ(box_intersection_area(a, {Pose2(10.0, 0.0, 0.0), 4.0, 2.0}), 0.0);
  // A 2 x 2 square turned by 90 degrees inside the 4 x 2 box.
  EXPECT_NEAR(box_intersection_area(a, {Pose2(0.0, 0.0, kPi / 2), 2.0, 2.0}), 4.0, 1e-12);
}

TEST(BoxIntersection, BitForBitTheGeneralClip) {
  // The allocation-free clip must give exactly what the general convex clip gives (the
  // detection, rescue and map merge compare these areas with thresholds).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), ang(-kPi, kPi), len(0.5, 6.0);
  int overlapping = 0;
  for (int i = 0; i < 20000; ++i) {
    const OrientedBox p{Pose2(pos(rng), pos(rng), ang(rng)), len(rng), len(rng)};
    // Every fourth pair shares a pose or an axis: the degenerate cases of the clip.
    OrientedBox q{Pose2(pos(rng), pos(rng), ang(rng)), len(rng), len(rng)};
    if (i % 4 == 1) q.pose = p.pose;
    if (i % 4 == 2) q.pose = Pose2(q.pose.x, q.pose.y, p.pose.theta);
    const double expected = area(convex_intersection(p.polygon(), q.polygon()));
    ASSERT_EQ(box_intersection_area(p, q), expected) << i;
    overlapping += expected > 0.0 ? 1 : 0;
  }
  EXPECT_GT(overlapping, 5000);
}

}  // namespace
}  // namespace parkmap
