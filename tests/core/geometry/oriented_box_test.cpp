#include "core/geometry/oriented_box.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

TEST(OrientedBox, CornersContainsAndArea) {
  const OrientedBox box{Pose2(1.0, 1.0, kPi / 2), 4.0, 2.0};
  const auto c = box.corners();
  // Long axis along +y: the first corner is (+L/2, -W/2) in the box frame = (2, 3) in the world.
  EXPECT_NEAR(c[0].x(), 2.0, 1e-12);
  EXPECT_NEAR(c[0].y(), 3.0, 1e-12);
  EXPECT_TRUE(box.contains({1.0, 2.9}));
  EXPECT_FALSE(box.contains({2.1, 1.0}));
  EXPECT_NEAR(area(box.polygon()), 8.0, 1e-12);
  EXPECT_GT(signed_area(box.polygon()), 0.0);  // counter-clockwise
  EXPECT_NEAR(box.scaled(0.5).area(), 2.0, 1e-12);
}

TEST(Polygon, IntersectionOfRectangles) {
  const OrientedBox a{Pose2(0, 0, 0), 4.0, 2.0};
  const OrientedBox b{Pose2(2.0, 0, 0), 4.0, 2.0};
  EXPECT_NEAR(area(convex_intersection(a.polygon(), b.polygon())), 4.0, 1e-9);
  const OrientedBox far{Pose2(10.0, 0, 0), 4.0, 2.0};
  EXPECT_TRUE(convex_intersection(a.polygon(), far.polygon()).empty());
  // A square rotated 45 deg inside a big square: the intersection is the small square.
  const OrientedBox small{Pose2(0, 0, kPi / 4), 1.0, 1.0};
  const OrientedBox big{Pose2(0, 0, 0), 10.0, 10.0};
  EXPECT_NEAR(area(convex_intersection(small.polygon(), big.polygon())), 1.0, 1e-9);
  // Two unit squares, one rotated 45 deg about the same centre: a regular octagon.
  const OrientedBox u{Pose2(0, 0, 0), 1.0, 1.0};
  const double octagon = 2.0 * (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(area(convex_intersection(small.polygon(), u.polygon())), octagon, 1e-9);
}

}  // namespace
}  // namespace parkmap
