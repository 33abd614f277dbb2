#include "core/geometry/pose2.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

TEST(Pose2, ComposeAndInverseAreConsistent) {
  const Pose2 a(1.0, 2.0, kPi / 2);
  const Pose2 b(3.0, 0.0, kPi / 4);
  const Pose2 ab = a * b;
  // b's origin at (3, 0) in a's frame: a rotated 90 deg maps (3, 0) to (0, 3), plus (1, 2).
  EXPECT_NEAR(ab.x, 1.0, 1e-12);
  EXPECT_NEAR(ab.y, 5.0, 1e-12);
  EXPECT_NEAR(ab.theta, 3 * kPi / 4, 1e-12);
  const Pose2 id = a * a.inverse();
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
  const Pose2 back = a.between(ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
}

TEST(Pose2, TransformRoundTrips) {
  const Pose2 p(-2.0, 0.5, 2.5);
  const Eigen::Vector2d q(4.0, -1.0);
  const Eigen::Vector2d w = p.transform(q);
  const Eigen::Vector2d l = p.inverse_transform(w);
  EXPECT_NEAR(l.x(), q.x(), 1e-12);
  EXPECT_NEAR(l.y(), q.y(), 1e-12);
  EXPECT_NEAR(Pose2(0, 0, kPi / 2).transform({1.0, 0.0}).y(), 1.0, 1e-12);
}

TEST(Angle, NormalisesModuloTwoPiAndPi) {
  EXPECT_NEAR(normalize_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalize_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(normalize_angle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(normalize_axis(kPi), 0.0, 1e-12);
  EXPECT_NEAR(normalize_axis(-kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(normalize_axis(3 * kPi / 4), -kPi / 4, 1e-12);
  EXPECT_NEAR(axis_diff(deg2rad(89), deg2rad(-89)), deg2rad(-2), 1e-12);
}

}  // namespace
}  // namespace parkmap
