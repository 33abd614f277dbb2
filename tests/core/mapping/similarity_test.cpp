#include "core/mapping/similarity.h"

#include <gtest/gtest.h>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

TEST(Similarity, OverlapIsTwiceTheIntersectionOverTheSumOfAreas) {
  const OrientedBox p{Pose2(0.0, 0.0, 0.0), 4.0, 2.0};
  EXPECT_NEAR(overlap_similarity(p, p), 1.0, 1e-12);
  // Shifted by half its length: the intersection is half of each box, f = 2 * 4 / (8 + 8).
  EXPECT_NEAR(overlap_similarity(p, {Pose2(2.0, 0.0, 0.0), 4.0, 2.0}), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(overlap_similarity(p, {Pose2(10.0, 0.0, 0.0), 4.0, 2.0}), 0.0);
  // A 2 x 2 square at the centre of the 4 x 2 box lies inside it: f = 2 * 4 / (8 + 4).
  EXPECT_NEAR(overlap_similarity(p, {Pose2(0.0, 0.0, 0.0), 2.0, 2.0}), 8.0 / 12.0, 1e-12);
  // The same box turned by 90 degrees: a 2 x 2 intersection, f = 2 * 4 / 16.
  EXPECT_NEAR(overlap_similarity(p, {Pose2(0.0, 0.0, kPi / 2), 4.0, 2.0}), 0.5, 1e-12);
  // A turn by pi is the same box (axes modulo pi).
  EXPECT_NEAR(overlap_similarity(p, {Pose2(0.0, 0.0, kPi), 4.0, 2.0}), 1.0, 1e-9);
}

TEST(Similarity, AngleTermIsOneMinusAbsSine) {
  EXPECT_NEAR(angle_similarity(0.3, 0.3), 1.0, 1e-12);
  EXPECT_NEAR(angle_similarity(0.0, kPi / 6), 0.5, 1e-12);
  EXPECT_NEAR(angle_similarity(0.0, kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(angle_similarity(deg2rad(89.0), deg2rad(-89.0)), 1.0 - std::sin(deg2rad(2.0)), 1e-12);
}

TEST(Similarity, IsTheMinimumOfBothTerms) {
  const OrientedBox p{Pose2(0.0, 0.0, 0.0), 4.0, 2.0};
  const OrientedBox shifted{Pose2(2.0, 0.0, 0.0), 4.0, 2.0};
  EXPECT_NEAR(similarity(p, shifted), 0.5, 1e-12);  // f = 0.5, g = 1
  const OrientedBox turned{Pose2(0.0, 0.0, deg2rad(20.0)), 4.0, 2.0};
  const double g = 1.0 - std::sin(deg2rad(20.0));
  EXPECT_LT(g, overlap_similarity(p, turned));
  EXPECT_NEAR(similarity(p, turned), g, 1e-12);
}

}  // namespace
}  // namespace parkmap
