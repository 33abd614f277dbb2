#include "core/scan/split_and_merge.h"

#include <gtest/gtest.h>

#include "core/scan/clustering.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

std::vector<Segment> segments_of(const LaserScan& scan, const SegmentationOptions& opt = {}) {
  return split_and_merge(scan, cluster_beams(scan, opt).clusters, opt);
}

TEST(SplitAndMerge, CarCornerGivesTwoSidesMeetingAtTheCorner) {
  // A 4.5 x 1.8 car, axis along x, ahead and to the left: its right (length) side y = 2 is seen
  // at bearings 10.8..18.4 deg and its rear (width) side x = 6 at 18.4..32.3 deg; corner (6, 2).
  test::SyntheticWorld w;
  w.add_box(OrientedBox{Pose2(8.25, 2.9, 0.0), 4.5, 1.8});
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01);
  const auto segs = segments_of(scan);
  ASSERT_EQ(segs.size(), 2u);
  // In beam order: the length side first (from its far end to the corner), then the rear.
  EXPECT_NEAR(std::abs(axis_diff(segs[0].angle(), 0.0)), 0.0, 0.02);
  EXPECT_NEAR(std::abs(axis_diff(segs[1].angle(), kPi / 2)), 0.0, 0.02);
  EXPECT_NEAR(segs[0].midpoint().y(), 2.0, 0.02);
  EXPECT_NEAR(segs[1].midpoint().x(), 6.0, 0.02);
  // The split point (the corner beam) ends the first and starts the second segment.
  EXPECT_EQ(segs[0].last_beam, segs[1].first_beam);
  EXPECT_LT((segs[0].b - Eigen::Vector2d(6, 2)).norm(), 0.1);
  EXPECT_LT((segs[1].a - Eigen::Vector2d(6, 2)).norm(), 0.1);
  // At grazing incidence the beams are ~0.5 m apart along the side: its far end is cut short.
  EXPECT_GT(segs[0].length(), 3.9);
  EXPECT_LT(segs[0].length(), 4.52);
  EXPECT_NEAR(segs[1].length(), 1.8, 0.1);
  EXPECT_EQ(segs[0].cluster, segs[1].cluster);
}

TEST(SplitAndMerge, StraightWallIsOneSegmentDespiteNoise) {
  test::SyntheticWorld w;
  w.add_wall({4, -6}, {4, 6});
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.02, 7);
  const auto segs = segments_of(scan);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_NEAR(segs[0].a.x(), 4.0, 0.02);
  EXPECT_NEAR(segs[0].b.x(), 4.0, 0.02);
  EXPECT_NEAR(segs[0].length(), 12.0, 0.25);  // ends cut by the 0.11 m beam spacing there
}

TEST(SplitAndMerge, DropsShortAndSparsePieces) {
  // A 0.2 m pillar face at 10 m has too few points and is too short.
  test::SyntheticWorld w;
  w.add_box(OrientedBox{Pose2(10.1, 0.0, 0.0), 0.2, 0.2});
  const LaserScan scan = test::ray_cast(w);
  EXPECT_TRUE(segments_of(scan).empty());
  SegmentationOptions loose;
  loose.min_points = 2;
  loose.min_length_m = 0.1;
  EXPECT_EQ(segments_of(scan, loose).size(), 1u);
}

TEST(SplitAndMerge, MergeJoinsCollinearPiecesSplitByAnOutlier) {
  // A bump of 10 cm in the middle of a wall splits it; with a generous merge residual the two
  // halves (and the bump) merge back; with a strict one they stay apart.
  test::SyntheticWorld w;
  w.add_wall({5, -3}, {5, -0.1});
  w.add_wall({5.1, -0.1}, {5.1, 0.1});
  w.add_wall({5, 0.1}, {5, 3});
  const LaserScan scan = test::ray_cast(w);
  SegmentationOptions strict;
  strict.split_distance_m = 0.05;
  strict.merge_distance_m = 0.02;
  EXPECT_GE(segments_of(scan, strict).size(), 2u);
  SegmentationOptions loose = strict;
  loose.merge_distance_m = 0.12;
  EXPECT_EQ(segments_of(scan, loose).size(), 1u);
}

}  // namespace
}  // namespace parkmap
